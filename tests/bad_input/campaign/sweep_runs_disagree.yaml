scenario: base/approach.yaml
seed: 720
runs: 5
sweep:
  - path: environment.wind_speed_kt
    values: [0, 10]
runs_per_point: 2
