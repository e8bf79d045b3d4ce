initial:
  trim: {altitude_ft: 1000, keas: 140, flaps_deg: 50, gear: down, gamma_deg: -3}
environment:
  wind_model: {model: mil_f_8785c, w20_kt: 15}
  turbulence: {model: dryden, intensity: moderate}
