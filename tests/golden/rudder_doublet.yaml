name: rudder_doublet
description: Cruise trim, then a 4 deg rudder doublet (1.5 s each way) at t = 1 s; Dutch roll.
initial:
  trim: {altitude_ft: 20000, mach: 0.4, flaps_deg: 0, gear: up}
simulation: {duration_s: 30, rate_hz: 100, output_rate_hz: 4}
inputs:
  - {channel: rudder_deg, shape: doublet, start_s: 1.0, duration_s: 3.0, amplitude: 4.0}
golden:
  default: {abs: 1.0e-6, rel: 1.0e-6}
