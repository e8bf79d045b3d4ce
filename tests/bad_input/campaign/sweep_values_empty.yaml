scenario: base/approach.yaml
seed: 720
sweep:
  - path: environment.wind_speed_kt
    values: []
runs_per_point: 2
