initial:
  trim: {altitude_ft: 20000, mach: 0.4, gamma_deg: 9}
