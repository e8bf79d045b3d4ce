initial:
  trim: {altitude_ft: 20000, mach: 0.4}
environment: {wind_speed_kt: 300}
