initial:
  trim: {altitude_ft: 3000, keas: 180, flaps_deg: 30}
simulation: {controls: cockpit, duration_s: 60}
events:
  - name: a
    when: {t_s: 0}
    do: [{engage: pitch}]
  - name: a
    when: {t_s: 1}
    do: [{flaps_deg: 30}]
