simulation: {duration_s: 10}
