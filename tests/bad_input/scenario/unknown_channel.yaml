initial:
  trim: {altitude_ft: 20000, mach: 0.4}
inputs:
  - {channel: flaperon_deg, shape: step, start_s: 1, amplitude: 1}
