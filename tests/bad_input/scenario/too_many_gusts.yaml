initial:
  trim: {altitude_ft: 1500, keas: 140}
environment:
  gusts:
    - {t_s: 1, axis: w, amplitude_kt: 1, length_ft: 300}
    - {t_s: 2, axis: w, amplitude_kt: 1, length_ft: 300}
    - {t_s: 3, axis: w, amplitude_kt: 1, length_ft: 300}
    - {t_s: 4, axis: w, amplitude_kt: 1, length_ft: 300}
    - {t_s: 5, axis: w, amplitude_kt: 1, length_ft: 300}
    - {t_s: 6, axis: w, amplitude_kt: 1, length_ft: 300}
    - {t_s: 7, axis: w, amplitude_kt: 1, length_ft: 300}
    - {t_s: 8, axis: w, amplitude_kt: 1, length_ft: 300}
    - {t_s: 9, axis: w, amplitude_kt: 1, length_ft: 300}
    - {t_s: 10, axis: w, amplitude_kt: 1, length_ft: 300}
    - {t_s: 11, axis: w, amplitude_kt: 1, length_ft: 300}
    - {t_s: 12, axis: w, amplitude_kt: 1, length_ft: 300}
    - {t_s: 13, axis: w, amplitude_kt: 1, length_ft: 300}
    - {t_s: 14, axis: w, amplitude_kt: 1, length_ft: 300}
    - {t_s: 15, axis: w, amplitude_kt: 1, length_ft: 300}
    - {t_s: 16, axis: w, amplitude_kt: 1, length_ft: 300}
    - {t_s: 17, axis: w, amplitude_kt: 1, length_ft: 300}
