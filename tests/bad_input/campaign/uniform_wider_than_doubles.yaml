scenario: base/approach.yaml
runs: 100
seed: 720
dispersions:
  environment.turbulence.intensity: {uniform: [-1.7e308, 1.7e308]}
