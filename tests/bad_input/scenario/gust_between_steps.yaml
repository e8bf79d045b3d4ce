initial:
  trim: {altitude_ft: 1500, keas: 140}
simulation: {duration_s: 10, rate_hz: 40, output_rate_hz: 10}
environment:
  gusts:
    - {t_s: 3.01, axis: w, amplitude_kt: 10, length_ft: 300}
