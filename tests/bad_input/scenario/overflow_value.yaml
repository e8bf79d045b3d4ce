initial:
  trim: {altitude_ft: 1e400, mach: 0.4}
