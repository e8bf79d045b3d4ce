name: altitude_hold
description: MANUAL + ALT HOLD at 3,000 ft / 180 KEAS / flaps 30; a 5 deg nose-up pitch disturbance right after engagement.
initial:
  trim: {altitude_ft: 3000, keas: 180, flaps_deg: 30, gear: up}
  disturbance: {theta_deg: 5}
simulation: {duration_s: 120, rate_hz: 100, output_rate_hz: 10, controls: cockpit}
pilot: {speed_hold_keas: 180}
events:
  - when: {t_s: 0}
    do: [{engage: [pitch, roll, yaw]}, {select: manual}, {select: alt_hold}]
