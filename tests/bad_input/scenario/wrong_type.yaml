initial:
  trim: {altitude_ft: 20000, mach: "fast"}
