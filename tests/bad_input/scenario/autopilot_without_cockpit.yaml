initial:
  trim: {altitude_ft: 20000, mach: 0.4}
events:
  - when: {t_s: 1}
    do: [{engage: [pitch]}]
