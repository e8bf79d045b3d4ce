name: certification
description: >-
  A certification-style autoland campaign with the error models (docs/campaigns.md, "Error
  models and the wind model"): 1,000 approaches from 13 nmi final (certification_approach.yaml)
  dispersed as autoland.yaml is over the loading, the temperature, the ILS installation's
  alignment and the start, with the wind from the MIL-F-8785C model (W20 0-25 kt: the
  turbulence and the shear follow it), the radio altimeter's bias and scale error, the ILS
  receiver's biases, the threshold crossing height and the airport elevation. The default
  campaigns (autoland.yaml) are not changed by any of it.
scenario: certification_approach.yaml
runs: 1000
seed: 720
dispersions:
  initial.trim.weight_lbf: {uniform: [130000, 175000]}
  initial.trim.cg_mac: {uniform: [0.12, 0.32]}
  # The wind at 20 ft up to 25 kt (AC 120-28D demonstration range, public-facts.md section 8),
  # from any direction; its log shear and its Dryden turbulence (sigma_w = 0.1 W20) follow it.
  environment.wind_model.w20_kt: {uniform: [0, 25]}
  environment.wind_from_deg: {uniform: [0, 360]}
  environment.isa_deviation_degC: {uniform: [-20, 20]}
  # The airport up to 1,000 ft: the trim stays at 3,000 ft above sea level, so the approach
  # starts lower over the runway and captures the glide slope later; the air is thinner.
  environment.runway.elevation_ft: {uniform: [0, 1000]}
  # The ILS installation as in autoland.yaml (a Category III facility: ICAO Annex 10 alignment, 2-sigma bounds).
  environment.ils.localizer_offset_ft: {normal: {mean: 0, sd: 4.92, min: -9.84, max: 9.84}}
  environment.ils.glideslope_angle_error_deg: {normal: {mean: 0, sd: 0.1125, min: -0.225, max: 0.225}}
  # Threshold crossing height 55 +- 5 ft (the FAA ILS figure, public-facts.md section 5), uniform.
  environment.ils.threshold_crossing_height_ft: {uniform: [50, 60]}
  # Radio altimeter: +-1.5 ft bias and 2 % scale error as 2-sigma bounds (the ARINC 707 class
  # accuracy as remembered, not verified).
  sensors.radio_altimeter.bias_ft: {normal: {mean: 0, sd: 0.75, min: -1.5, max: 1.5}}
  sensors.radio_altimeter.scale_error: {normal: {mean: 0, sd: 0.01, min: -0.02, max: 0.02}}
  # ILS receiver centring: +-5 uA localizer, +-10 uA glide slope as 2-sigma bounds (engineering
  # estimates, a few per cent of full scale; not verified against a receiver specification).
  sensors.ils_receiver.localizer_bias_ua: {normal: {mean: 0, sd: 2.5, min: -5, max: 5}}
  sensors.ils_receiver.glideslope_bias_ua: {normal: {mean: 0, sd: 5, min: -10, max: 10}}
  initial.east_ft: {normal: {mean: 0, sd: 300, min: -900, max: 900}}
