initial:
  trim: {altitude_ft: 3000, keas: 180, flaps_deg: 30}
simulation: {duration_s: 60, controls: cockpit}
autopilot: {flare: {trigger: glide_slope}}
