initial:
  trim: {altitude_ft: 20000, mach: 0.4}
simulation: {duration_s: 10}
inputs:
  - {channel: elevator_deg, shape: step, start_s: 0.125, amplitude: 1}
