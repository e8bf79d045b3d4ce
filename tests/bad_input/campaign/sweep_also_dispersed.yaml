scenario: base/approach.yaml
seed: 720
sweep:
  - path: environment.wind_speed_kt
    values: [0, 10]
runs_per_point: 2
dispersions:
  environment.wind_from_deg: {uniform: [0, 360]}
  environment.wind_speed_kt: {uniform: [0, 25]}
