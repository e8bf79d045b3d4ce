initial:
  trim: {altitude_ft: 20000, mach: 0.4}
simulation: {controls: cockpit}
events:
  - when: {t_s: 1, altitude_below_ft: 100}
    do: [{flaps_deg: 30}]
