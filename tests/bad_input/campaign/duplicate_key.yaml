scenario: base/approach.yaml
runs: 100
seed: 720
runs: 200
