scenario: base/approach.yaml
runs: 100
seed: 720
dispersions:
  environment.turbulence.intensity: {choice: [light, moderate], weights: [1e308, 1e308]}
