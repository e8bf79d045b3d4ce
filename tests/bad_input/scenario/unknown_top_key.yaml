initial:
  trim: {altitude_ft: 20000, mach: 0.4}
simulaton: {duration_s: 10}
