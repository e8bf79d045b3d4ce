name: limit_conditions
description: >-
  The autoland's limit winds (the demonstration limits of AC 120-28D practice, public-facts.md
  section 8): a 25 kt crosswind from either side, a 10 kt tailwind and a 25 kt headwind, each
  flown 100 times with the other dispersions of the default campaign (autoland.yaml: the
  loading, the turbulence, the temperature, the ILS beam errors and the lateral start). The
  runway heads north (final_approach.yaml), so a wind from 270 is a crosswind from the left,
  from 180 a tailwind, from 0 a headwind. The wind is the surface wind at the log profile's 20 ft
  reference height. Results: docs/campaigns.md (sweeps and kept runs).
scenario: final_approach.yaml
seed: 720
runs_per_point: 100
sweep:
  # Speed and direction swept together: one point per limit case, not their product.
  - paths: [environment.wind_speed_kt, environment.wind_from_deg]
    values: [[25, 270], [25, 90], [10, 180], [25, 0]]
keep: {outcomes: [crashed], max: 20}
dispersions:
  initial.trim.weight_lbf: {uniform: [130000, 175000]}
  initial.trim.cg_mac: {uniform: [0.12, 0.32]}
  environment.turbulence.w20_kt: {uniform: [15, 30]}
  environment.isa_deviation_degC: {uniform: [-20, 20]}
  environment.ils.localizer_offset_ft: {normal: {mean: 0, sd: 4.92, min: -9.84, max: 9.84}}
  environment.ils.glideslope_angle_error_deg: {normal: {mean: 0, sd: 0.1125, min: -0.225, max: 0.225}}
  initial.east_ft: {normal: {mean: 0, sd: 300, min: -900, max: 900}}
