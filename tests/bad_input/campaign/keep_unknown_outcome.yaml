scenario: base/approach.yaml
seed: 720
runs: 2
keep: {outcomes: [crashd], max: 5}
