name: cruise_trim
description: Trimmed cruise at 20,000 ft, Mach 0.4, flaps up, gear up, hands off for 60 s.
initial:
  trim: {altitude_ft: 20000, mach: 0.4, flaps_deg: 0, gear: up}
simulation: {duration_s: 60, rate_hz: 100, output_rate_hz: 2}
golden:
  default: {abs: 1.0e-6, rel: 1.0e-7}
