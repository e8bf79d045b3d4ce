scenario: base/approach.yaml
seed: 720
runs: 2
runs_per_point: 2
