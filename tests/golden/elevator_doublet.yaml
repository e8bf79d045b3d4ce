name: elevator_doublet
description: Cruise trim, then a 2 deg elevator doublet (1 s each way) at t = 2 s; short period and phugoid onset.
initial:
  trim: {altitude_ft: 20000, mach: 0.4, flaps_deg: 0, gear: up}
simulation: {duration_s: 30, rate_hz: 100, output_rate_hz: 4}
inputs:
  - {channel: elevator_deg, shape: doublet, start_s: 2.0, duration_s: 2.0, amplitude: 2.0}
golden:
  default: {abs: 1.0e-6, rel: 1.0e-6}
