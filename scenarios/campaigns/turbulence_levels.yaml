name: turbulence_levels
description: >-
  The autoland in light, moderate and severe low-altitude Dryden turbulence (MIL-F-8785C W20 15,
  30 and 45 kt, tables/environment/turbulence.yaml), 20 turbulence seeds each, on the final
  approach of the default campaign (final_approach.yaml) in calm mean wind at its nominal loading,
  nothing else dispersed: each run differs from its neighbours at a level by its turbulence seed
  (and its sensors' seed) alone. Issue 24's measure of the autoland in turbulence: light 20/20,
  moderate at least 19/20 inside the criteria; severe: no stall, no left_model, every run landing
  inside or going around with its reason. Results: docs/autoland.md.
scenario: final_approach.yaml
seed: 24
runs_per_point: 20
sweep:
  - path: environment.turbulence.w20_kt
    values: [15, 30, 45]
