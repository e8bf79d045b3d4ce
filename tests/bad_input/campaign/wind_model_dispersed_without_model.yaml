scenario: base/approach.yaml
runs: 100
seed: 720
dispersions:
  environment.wind_model.w20_kt: {uniform: [0, 25]}
