initial:
  trim: {altitude_ft: 1000, keas: 140, flaps_deg: 50, gear: down, gamma_deg: -3}
simulation: {controls: cockpit}
events:
  - when: {height_below_ft: low}
    do: [{flaps_deg: 30}]
