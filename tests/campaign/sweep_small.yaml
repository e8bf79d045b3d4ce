name: sweep_small
description: >-
  The sweep and keep campaign of tests/campaign/test_campaign_sweep.py: a 2 x 2 grid of wind
  speed and direction, 3 runs per point, with dispersions of the default campaign's kinds, and
  the first landed runs kept whole.
scenario: ../../scenarios/campaigns/final_approach.yaml
seed: 23
runs_per_point: 3
sweep:
  - path: environment.wind_speed_kt
    values: [0, 20]
  - path: environment.wind_from_deg
    values: [270, 90]
keep: {outcomes: [landed, landed_outside_criteria], max: 3}
dispersions:
  initial.trim.weight_lbf: {uniform: [130000, 175000]}
  environment.turbulence.w20_kt: {uniform: [15, 30]}
  pilot.decrab.height_ft: {choice: [15, 20, 30]}
