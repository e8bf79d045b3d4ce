initial:
  trim: {altitude_ft: 1000, keas: 140, flaps_deg: 50, gear: down, gamma_deg: -3}
sensors:
  ils_receiver: {localizer_noise_ua: 3, noise_correlation_s: 0.001}
