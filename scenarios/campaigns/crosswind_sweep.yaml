name: crosswind_sweep
description: >-
  The example sweep: a pure crosswind of 0 to 35 kt by 5 kt, from the left (270) and from the
  right (90) of the north-heading runway (final_approach.yaml), 16 points each flown 20 times
  with the other dispersions of the default campaign (autoland.yaml). 35 kt is beyond the
  25 kt demonstrated limit on purpose: the sweep shows where the touchdown leaves its criteria.
  Results: docs/campaigns.md (sweeps and kept runs).
scenario: final_approach.yaml
seed: 720
runs_per_point: 20
sweep:
  - path: environment.wind_speed_kt
    values: [0, 5, 10, 15, 20, 25, 30, 35]
  - path: environment.wind_from_deg
    values: [270, 90]
dispersions:
  initial.trim.weight_lbf: {uniform: [130000, 175000]}
  initial.trim.cg_mac: {uniform: [0.12, 0.32]}
  environment.turbulence.w20_kt: {uniform: [15, 30]}
  environment.isa_deviation_degC: {uniform: [-20, 20]}
  environment.ils.localizer_offset_ft: {normal: {mean: 0, sd: 4.92, min: -9.84, max: 9.84}}
  environment.ils.glideslope_angle_error_deg: {normal: {mean: 0, sd: 0.1125, min: -0.225, max: 0.225}}
  initial.east_ft: {normal: {mean: 0, sd: 300, min: -900, max: 900}}
