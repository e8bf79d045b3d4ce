initial:
  trim: {altitude_ft: 20000, mach: 0.4}
# 7200 s logged at 10 kHz: about 79 GB of CSV, refused before the first step.
simulation: {duration_s: 7200, rate_hz: 10000, output_rate_hz: 10000}
