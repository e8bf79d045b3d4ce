initial:
  state: {altitude_ft: 19000, airspeed_kt: 250, alpha_deg: 25, theta_deg: 25, thrust_lbf: 3000}
simulation: {duration_s: 1, envelope: error}
