scenario: base/approach.yaml
runs: 100
seed: 720
dispersions:
  sensors.radio_altimeter.noise_ft: {normal: {mean: 1, sd: 0.5}}
