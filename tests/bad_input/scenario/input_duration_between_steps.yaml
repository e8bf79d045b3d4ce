initial:
  trim: {altitude_ft: 20000, mach: 0.4}
simulation: {duration_s: 10}
inputs:
  - {channel: elevator_deg, shape: doublet, start_s: 1, duration_s: 0.333, amplitude: 1}
