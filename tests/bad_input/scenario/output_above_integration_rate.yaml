initial:
  trim: {altitude_ft: 20000, mach: 0.4}
simulation: {rate_hz: 50, output_rate_hz: 100}
