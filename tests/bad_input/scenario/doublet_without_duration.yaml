initial:
  trim: {altitude_ft: 20000, mach: 0.4}
inputs:
  - {channel: elevator_deg, shape: doublet, start_s: 1, amplitude: 1}
