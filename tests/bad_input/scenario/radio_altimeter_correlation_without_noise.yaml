initial:
  trim: {altitude_ft: 1000, keas: 140, flaps_deg: 50, gear: down, gamma_deg: -3}
sensors:
  radio_altimeter: {bias_ft: 2, noise_correlation_s: 0.2}
