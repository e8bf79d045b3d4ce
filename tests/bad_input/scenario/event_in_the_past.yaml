initial:
  trim: {altitude_ft: 20000, mach: 0.4}
simulation: {duration_s: 10}
events:
  - when: {t_s: -2}
    do: [{flaps_deg: 30}]
