name: localizer_track
description: >-
  LOCALIZER + ALT HOLD at 3,000 ft, 10 nmi out, 180 KEAS flaps 30, starting one dot right of the
  centreline (1,141 ft at 71,760 ft from the localizer: 0.911 deg of a 1.82 deg full scale).
initial:
  trim: {altitude_ft: 3000, keas: 180, flaps_deg: 30, gear: up}
  north_ft: -60760
  disturbance: {east_ft: 1141}
environment:
  runway: {threshold_north_ft: 0, threshold_east_ft: 0, heading_deg: 0, length_ft: 10000, elevation_ft: 0}
simulation: {duration_s: 200, rate_hz: 100, output_rate_hz: 10, controls: cockpit}
pilot: {speed_hold_keas: 180}
events:
  - when: {t_s: 0}
    do: [{engage: [pitch, roll, yaw]}, {select: localizer}, {select: alt_hold}]
