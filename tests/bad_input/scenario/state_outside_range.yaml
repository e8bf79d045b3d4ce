initial:
  state: {altitude_ft: 90000, airspeed_kt: 250, alpha_deg: 5, theta_deg: 5, thrust_lbf: 3000}
