initial:
  trim: {altitude_ft: 3000, keas: 180, flaps_deg: 30}
simulation: {controls: cockpit, duration_s: 60}
pilot: {engine_out_rudder: maybe}
