name: keep_many
description: >-
  Twenty runs, every one kept (tests/campaign/test_campaign_sweep.py): the kept runs' second
  flight lasts long enough for the test to interrupt it.
scenario: ../../scenarios/campaigns/final_approach.yaml
runs: 20
seed: 3
keep: {outcomes: [landed, landed_outside_criteria, crashed, left_model, no_touchdown, diverged], max: 20}
