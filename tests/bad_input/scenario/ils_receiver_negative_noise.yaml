initial:
  trim: {altitude_ft: 1000, keas: 140, flaps_deg: 50, gear: down, gamma_deg: -3}
sensors:
  ils_receiver: {glideslope_noise_ua: -1}
