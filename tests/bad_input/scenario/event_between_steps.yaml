initial:
  trim: {altitude_ft: 20000, mach: 0.4}
simulation: {duration_s: 10, rate_hz: 50}
events:
  - when: {t_s: 2.01}
    do: [{flaps_deg: 30}]
