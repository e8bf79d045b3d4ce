initial:
  trim: {altitude_ft: 1000, keas: 140, flaps_deg: 50, gear: down, gamma_deg: -3}
environment:
  ils: {beam_bends: {localiser_ua: 5}}
