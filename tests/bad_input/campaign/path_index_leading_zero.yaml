scenario: base/approach.yaml
runs: 100
seed: 720
dispersions:
  events[1].when.t_s: {choice: [4, 5]}
  events[01].when.t_s: {choice: [5, 6]}
