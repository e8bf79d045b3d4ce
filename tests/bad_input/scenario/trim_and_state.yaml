initial:
  trim: {altitude_ft: 20000, mach: 0.4}
  state: {altitude_ft: 20000, airspeed_kt: 250, alpha_deg: 5, theta_deg: 5, thrust_lbf: 3000}
