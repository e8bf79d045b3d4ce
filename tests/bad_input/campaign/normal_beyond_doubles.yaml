scenario: base/approach.yaml
runs: 100
seed: 720
dispersions:
  environment.wind_speed_kt: {normal: {mean: 0, sd: 1e308}}
