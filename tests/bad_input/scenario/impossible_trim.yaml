initial:
  trim: {altitude_ft: 20000, mach: 0.12}
