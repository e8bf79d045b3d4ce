initial:
  trim: {altitude_m: 6000, mach: 0.4}
