initial:
  trim: {altitude_ft: 20000, mach: 0.4}
inputs:
  - {channel: aileron_deg, engine: 2, shape: step, start_s: 1, amplitude: 1}
