initial:
  trim: {altitude_ft: 20000, mach: 0.4}
simulation: {duration_s: 10.005}
