name: approach_above_gs_man
description: >-
  Issue 24 item 6 as a campaign: the glide slope from 1, 2 and 3 dots above, 10 nmi out on the
  localizer in the landing configuration, with GS MAN (scenarios/captures/above_*_gs_man.yaml,
  whose start altitudes the sweep sets), each flown 20 times with the default campaign's
  dispersions (autoland.yaml) less the lateral start offset. Results: docs/autoland.md
  "Captures, alerts and shear".
scenario: ../captures/above_1dot_gs_man.yaml
seed: 9001
runs_per_point: 20
sweep:
  - path: initial.trim.altitude_ft
    values: [3615, 3994, 4373]
dispersions:
  initial.trim.weight_lbf: {uniform: [130000, 175000]}
  initial.trim.cg_mac: {uniform: [0.12, 0.32]}
  environment.wind_speed_kt: {uniform: [0, 25]}
  environment.wind_from_deg: {uniform: [0, 360]}
  environment.turbulence.w20_kt: {uniform: [15, 30]}
  environment.isa_deviation_degC: {uniform: [-20, 20]}
  environment.ils.localizer_offset_ft: {normal: {mean: 0, sd: 4.92, min: -9.84, max: 9.84}}
  environment.ils.glideslope_angle_error_deg: {normal: {mean: 0, sd: 0.1125, min: -0.225, max: 0.225}}
keep: {outcomes: [crashed, landed_outside_criteria, no_touchdown], max: 20}
