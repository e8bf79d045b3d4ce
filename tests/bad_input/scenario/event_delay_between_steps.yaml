initial:
  trim: {altitude_ft: 20000, mach: 0.4}
simulation: {duration_s: 10}
events:
  - name: first
    when: {t_s: 2}
    do: [{flaps_deg: 10}]
  - after: {event: first, delay_s: 0.125}
    do: [{flaps_deg: 30}]
