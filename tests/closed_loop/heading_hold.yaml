name: heading_hold
description: MANUAL heading hold at cruise; the airplane is turned 20 deg off the engaged heading.
initial:
  trim: {altitude_ft: 20000, mach: 0.4, flaps_deg: 0, gear: up}
  disturbance: {psi_deg: 20}
simulation: {duration_s: 150, rate_hz: 100, output_rate_hz: 10, controls: cockpit}
pilot: {speed_hold_keas: 179}
events:
  - when: {t_s: 0}
    do: [{engage: [pitch, roll, yaw]}, {select: manual}, {select: alt_hold}]
