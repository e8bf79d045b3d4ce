name: approach_shear
description: >-
  Issue 24 item 7 as a campaign: a microburst (NASA TM-100632 model, R 3,000 ft, maximum outflow
  at 250 ft) centred 4, 2 and 1 nmi before the threshold on the final, with 20, 30 and 40 kt of
  maximum outflow, each point flown 10 times with the default campaign's dispersions
  (autoland.yaml). Every run must land inside the criteria or escape with its alert. Results:
  docs/autoland.md "Captures, alerts and shear".
scenario: ../captures/microburst_2nmi.yaml
seed: 9001
runs_per_point: 10
sweep:
  - path: environment.microburst.center_north_ft
    values: [-24304.5, -12152.2, -6076.1]
  - path: environment.microburst.max_outflow_kt
    values: [20, 30, 40]
dispersions:
  initial.trim.weight_lbf: {uniform: [130000, 175000]}
  initial.trim.cg_mac: {uniform: [0.12, 0.32]}
  environment.wind_speed_kt: {uniform: [0, 25]}
  environment.wind_from_deg: {uniform: [0, 360]}
  environment.turbulence.w20_kt: {uniform: [15, 30]}
  environment.isa_deviation_degC: {uniform: [-20, 20]}
  environment.ils.localizer_offset_ft: {normal: {mean: 0, sd: 4.92, min: -9.84, max: 9.84}}
  environment.ils.glideslope_angle_error_deg: {normal: {mean: 0, sd: 0.1125, min: -0.225, max: 0.225}}
keep: {outcomes: [crashed, landed_outside_criteria], max: 20}
