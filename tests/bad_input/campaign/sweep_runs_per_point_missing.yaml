scenario: base/approach.yaml
seed: 720
sweep:
  - path: environment.wind_speed_kt
    values: [0, 10]
