initial:
  trim: {altitude_ft: 3000, keas: 180, flaps_deg: 30}
simulation: {duration_s: 60}
inputs:
  - {channel: elevator_deg, shape: step, start_s: 1, to: 30}
