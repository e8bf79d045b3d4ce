initial:
  trim: {altitude_ft: 3000, keas: 180, flaps_deg: 30}
simulation: {controls: cockpit}
events:
  - when: {t_s: 0}
    do: [{disengage: heading}]
