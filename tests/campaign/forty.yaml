name: forty
description: >-
  The determinism campaign of tests/campaign/test_campaign_cli.py: 40 runs of the default
  campaign's base, dispersed over every kind of distribution and an event's parameter, flown at
  -j 1, -j 2 and on two MPI ranks, which must give the same bytes. Its tailwind limit redraws
  some runs' winds (a tailwind over 10 kt), so the redraw is carried through every transport too.
scenario: ../../scenarios/campaigns/final_approach.yaml
runs: 40
seed: 12
dispersions:
  initial.trim.weight_lbf: {normal: {mean: 160000, sd: 12000, min: 130000, max: 175000}}
  initial.trim.cg_mac: {uniform: [0.15, 0.3]}
  environment.wind_speed_kt: {uniform: [0, 20]}
  environment.wind_from_deg: {uniform: [0, 360]}
  environment.turbulence.w20_kt: {uniform: [5, 15]}
  environment.isa_deviation_degC: {normal: {mean: 0, sd: 8}}
  environment.ils.glideslope_angle_error_deg: {fixed: 0.1}
  events[1].when.range_to_threshold_below_ft: {uniform: [70000, 74000]}   # where the gear comes down
  pilot.decrab.height_ft: {choice: [15, 20, 30], weights: [1, 2, 1]}
wind_limits: {tailwind_max_kt: 10}
