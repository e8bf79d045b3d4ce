initial:
  trim: {altitude_ft: 3000, keas: 180, flaps_deg: 30}
simulation: {controls: cockpit, duration_s: 60}
events:
  - when: {t_s: 0}
    do: [{engage: [pitch, roll]}]
  - after: nowhere
    do: [{go_around: true}]
