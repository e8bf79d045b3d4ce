initial:
  state: {altitude_ft: 20000, airspeed_kt: 250, alpha_deg: 5, theta_deg: 5}
