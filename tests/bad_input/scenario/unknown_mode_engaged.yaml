initial:
  trim: {altitude_ft: 3000, keas: 180, flaps_deg: 30}
simulation: {controls: cockpit}
events:
  - when: {mode_engaged: heading_hold}
    do: [{flaps_deg: 40}]
