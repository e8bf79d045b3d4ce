name: flare
description: On the glide slope 3 nmi out (1,000 ft), flaps 50, gear down, 140 KEAS, GS MAN with LOCALIZER; flare at the inner marker to touchdown.
initial:
  trim: {altitude_ft: 1008, keas: 140, flaps_deg: 50, gear: down, gamma_deg: -3}
  north_ft: -18228
environment:
  runway: {threshold_north_ft: 0, threshold_east_ft: 0, heading_deg: 0, length_ft: 10000, elevation_ft: 0}
simulation: {duration_s: 150, rate_hz: 100, output_rate_hz: 10, controls: cockpit}
pilot: {speed_hold_keas: 140}
events:
  - when: {t_s: 0}
    do: [{engage: [pitch, roll, yaw]}, {select: localizer}, {select: gs_man}]
  - when: {mode_engaged: flare}
    do: [{throttle: 0.0}]
