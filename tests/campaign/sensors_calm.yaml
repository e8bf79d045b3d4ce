name: sensors_calm
description: >-
  Sensor noise in calm air (tests/campaign/test_campaign_sweep.py): no turbulence, so only the
  campaign's per-run sensors.seed can make the runs' noises differ.
scenario: ../../scenarios/approach.yaml
runs: 3
seed: 5
dispersions:
  sensors.radio_altimeter.noise_ft: {fixed: 2}
  sensors.ils_receiver.localizer_noise_ua: {fixed: 5}
  sensors.ils_receiver.glideslope_noise_ua: {fixed: 5}
