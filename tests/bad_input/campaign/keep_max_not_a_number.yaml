scenario: base/approach.yaml
seed: 720
runs: 2
keep: {outcomes: [crashed], max: many}
