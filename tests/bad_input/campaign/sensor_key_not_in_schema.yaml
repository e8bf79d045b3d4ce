scenario: base/approach.yaml
runs: 100
seed: 720
dispersions:
  sensors.ils_receiver.localizer_bias_dots: {uniform: [-0.1, 0.1]}
