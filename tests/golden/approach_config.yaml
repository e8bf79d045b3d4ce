name: approach_config
description: Flaps 50, gear down, 140 KEAS on a 3 deg descent from 1,500 ft, with a 0.2 throttle reduction at 10 s.
initial:
  trim: {altitude_ft: 1500, keas: 140, flaps_deg: 50, gear: down, gamma_deg: -3}
simulation: {duration_s: 30, rate_hz: 100, output_rate_hz: 4}
inputs:
  - {channel: throttle, shape: ramp, start_s: 10.0, duration_s: 2.0, amplitude: -0.1}
golden:
  default: {abs: 1.0e-6, rel: 1.0e-6}
