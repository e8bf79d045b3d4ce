scenario: base/approach.yaml
seed: 720
sweep:
  - paths: [environment.wind_speed_kt, environment.wind_from_deg]
    values: [[25, 270], [10]]
runs_per_point: 2
