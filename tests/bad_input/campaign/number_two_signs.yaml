scenario: base/approach.yaml
runs: 100
seed: 720
dispersions:
  environment.wind_speed_kt: {uniform: [+-5, 10]}
