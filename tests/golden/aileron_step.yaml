name: aileron_step
description: Cruise trim, then a 3 deg right inboard-aileron step held for 3 s; roll subsidence and adverse yaw.
initial:
  trim: {altitude_ft: 20000, mach: 0.4, flaps_deg: 0, gear: up}
simulation: {duration_s: 20, rate_hz: 100, output_rate_hz: 4}
inputs:
  - {channel: aileron_deg, shape: step, start_s: 1.0, amplitude: 3.0}
  - {channel: aileron_deg, shape: step, start_s: 4.0, amplitude: -3.0}
golden:
  default: {abs: 1.0e-6, rel: 1.0e-6}
