scenario: base/approach.yaml
seed: 720
sweep:
  - path: environment.wind_speed_kt
    values: [5, 10, 5.0]
runs_per_point: 2
