initial:
  trim: {altitude_ft: 3000, keas: 180, flaps_deg: 30}
simulation: {controls: cockpit, duration_s: 60}
pilot: {decision_height: {localizer_dots: 0.5}}
