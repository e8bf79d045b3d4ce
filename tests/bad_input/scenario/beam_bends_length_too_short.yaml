initial:
  trim: {altitude_ft: 1000, keas: 140, flaps_deg: 50, gear: down, gamma_deg: -3}
environment:
  ils: {beam_bends: {localizer_ua: 5, correlation_length_ft: 10}}
