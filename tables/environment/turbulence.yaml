concern: turbulence
doc: >-
  Dryden continuous random turbulence after MIL-F-8785C (5 November 1980), section 3.7: the
  intensity and scale-length laws for low altitude (below 1000 ft, from the wind speed W20 at 20 ft
  and the height), the probability-of-exceedance intensities of medium and high altitudes (above
  2000 ft, all scale lengths 1750 ft), the boundaries between them and the constants of the
  rotational (gust-gradient) spectra. None of this is in the 720B report; every entry is estimated
  from the military specification. The runtime (runtime/environment/src/turbulence.cc) does the
  filtering; these are its only numbers.
entries:
  - id: turbulence_w20_light
    kind: constant
    doc: Wind speed at 20 ft above ground for light low-altitude turbulence.
    source: {document: MIL-F-8785C, section: "3.7.3.1", figure: "10 (W20 for light / moderate / severe)"}
    provenance: estimated
    basis: The specification's low-altitude W20 for light turbulence, 15 kt.
    reference: >-
      MIL-F-8785C low-altitude disturbance model; public-facts.md section 8 (moderate 30 kt
      confirmed by the Modelica Standard Library DrydenContinuousTurbulence example; the light and
      severe values were not verified against a primary copy of the standard)
    value: 15.0
    unit: kt
    min: 0.0
    max: 100.0

  - id: turbulence_w20_moderate
    kind: constant
    doc: Wind speed at 20 ft above ground for moderate low-altitude turbulence.
    source: {document: MIL-F-8785C, section: "3.7.3.1", figure: "10 (W20 for light / moderate / severe)"}
    provenance: estimated
    basis: The specification's low-altitude W20 for moderate turbulence, 30 kt.
    reference: >-
      MIL-F-8785C; public-facts.md section 8 (Modelica Standard Library example: sigma = 0.1 x 30 kt
      for medium turbulence)
    value: 30.0
    unit: kt
    min: 0.0
    max: 100.0

  - id: turbulence_w20_severe
    kind: constant
    doc: Wind speed at 20 ft above ground for severe low-altitude turbulence.
    source: {document: MIL-F-8785C, section: "3.7.3.1", figure: "10 (W20 for light / moderate / severe)"}
    provenance: estimated
    basis: The specification's low-altitude W20 for severe turbulence, 45 kt.
    reference: >-
      MIL-F-8785C; public-facts.md section 8 (value not verified against a primary copy)
    value: 45.0
    unit: kt
    min: 0.0
    max: 100.0

  - id: turbulence_sigma_w_per_w20
    kind: constant
    doc: "Low-altitude vertical intensity per unit W20: sigma_w = 0.1 W20."
    source: {document: MIL-F-8785C, section: "3.7.3.1"}
    provenance: estimated
    basis: The specification's sigma_w = 0.1 W20 (same units on both sides).
    reference: public-facts.md section 8 (several independent public implementations agree)
    value: 0.1
    unit: "1"

  - id: turbulence_law_offset
    kind: constant
    doc: "Constant term of the low-altitude law's base (0.177 + 0.000823 h)."
    source: {document: MIL-F-8785C, section: "3.7.3.1", text: "L_u = L_v = h / (0.177 + 0.000823 h)^1.2"}
    provenance: estimated
    basis: Transcribed from the specification's low-altitude scale-length and intensity laws.
    reference: public-facts.md section 8 (donfung/wind-estimation getTurbulentLengthScales.m, a MATLAB DrydenTurbulence.m)
    value: 0.177
    unit: "1"

  - id: turbulence_law_slope
    kind: constant
    doc: "Height coefficient of the low-altitude law's base (0.177 + 0.000823 h), h in ft."
    source: {document: MIL-F-8785C, section: "3.7.3.1", text: "L_u = L_v = h / (0.177 + 0.000823 h)^1.2"}
    provenance: estimated
    basis: Transcribed from the specification; h in ft (the base is 1 at h = 1000 ft).
    reference: public-facts.md section 8
    value: 0.000823
    unit: 1/ft

  - id: turbulence_scale_exponent
    kind: constant
    doc: Exponent of the low-altitude horizontal scale-length law.
    source: {document: MIL-F-8785C, section: "3.7.3.1", text: "L_u = L_v = h / (0.177 + 0.000823 h)^1.2"}
    provenance: estimated
    basis: Transcribed from the specification.
    reference: public-facts.md section 8
    value: 1.2
    unit: "1"

  - id: turbulence_intensity_exponent
    kind: constant
    doc: Exponent of the low-altitude horizontal intensity law.
    source: {document: MIL-F-8785C, section: "3.7.3.1", text: "sigma_u / sigma_w = sigma_v / sigma_w = 1 / (0.177 + 0.000823 h)^0.4"}
    provenance: estimated
    basis: Transcribed from the specification.
    reference: public-facts.md section 8 (N. Lawrance's generate_turbulence_dryden and a Gazebo plugin both use 0.4)
    value: 0.4
    unit: "1"

  - id: turbulence_low_altitude_ceiling
    kind: constant
    doc: Upper limit of the low-altitude model; below it the W20 laws hold.
    source: {document: MIL-F-8785C, section: "3.7.3"}
    provenance: estimated
    basis: The specification's low-altitude model applies below 1000 ft.
    reference: public-facts.md section 8
    value: 1000.0
    unit: ft

  - id: turbulence_medium_altitude_floor
    kind: constant
    doc: >-
      Lower limit of the medium/high-altitude model; between the ceiling of the low-altitude model
      and this height the intensities and scale lengths are interpolated linearly.
    source: {document: MIL-F-8785C, section: "3.7.2.1"}
    provenance: estimated
    basis: The specification's medium/high-altitude model applies above 2000 ft; linear interpolation between 1000 and 2000 ft as in the MathWorks and JSBSim implementations.
    reference: public-facts.md section 8 (donfung/wind-estimation; JSBSim FGWinds.cpp)
    value: 2000.0
    unit: ft

  - id: turbulence_minimum_height
    kind: constant
    doc: >-
      Height below which the low-altitude laws are evaluated at this height instead (L_w = h
      vanishes at the ground; the laws are stated for the boundary layer above 20 ft or so).
    source: {document: MIL-F-8785C, section: "3.7.3.1", text: "L_w = h"}
    provenance: estimated
    basis: A numerical floor chosen here (10 ft, half the W20 reference height), not a value of the standard.
    reference: MIL-F-8785C low-altitude laws (L_w = h)
    value: 10.0
    unit: ft

  - id: turbulence_minimum_airspeed
    kind: constant
    doc: >-
      Airspeed below which the filters run at this airspeed (the Dryden time constants L/V and
      4b/(pi V) grow without bound as V goes to zero; the frozen-field model needs V >> sigma).
    source: {document: MIL-F-8785C, section: "3.7.1", text: "frozen turbulence field"}
    provenance: estimated
    basis: A numerical floor chosen here, far below any flying speed of the 720B.
    reference: MIL-F-8785C 3.7.1 (Taylor's frozen-field hypothesis relates spatial and temporal frequency by V)
    value: 10.0
    unit: fps

  - id: turbulence_low_scale_length_uv
    kind: formula
    doc: Low-altitude longitudinal and lateral scale length L_u = L_v at height h above ground.
    source: {document: MIL-F-8785C, section: "3.7.3.1", text: "L_u = L_v = h / (0.177 + 0.000823 h)^1.2"}
    provenance: estimated
    basis: The specification's law; L_w = h is the height itself.
    reference: public-facts.md section 8
    output: {name: scale_length, unit: ft}
    inputs:
      - {name: h, unit: ft, range: [10.0, 1000.0]}
    expr: "h * (turbulence_law_offset + turbulence_law_slope * h) ** (-turbulence_scale_exponent)"

  - id: turbulence_low_intensity_ratio_uv
    kind: formula
    doc: Low-altitude intensity ratio sigma_u / sigma_w = sigma_v / sigma_w at height h above ground.
    source: {document: MIL-F-8785C, section: "3.7.3.1", text: "sigma_u / sigma_w = 1 / (0.177 + 0.000823 h)^0.4"}
    provenance: estimated
    basis: The specification's law.
    reference: public-facts.md section 8
    output: {name: intensity_ratio, unit: "1"}
    inputs:
      - {name: h, unit: ft, range: [10.0, 1000.0]}
    expr: "(turbulence_law_offset + turbulence_law_slope * h) ** (-turbulence_intensity_exponent)"

  - id: turbulence_high_scale_length
    kind: constant
    doc: Dryden scale length of all three components at medium/high altitude (above 2000 ft).
    source: {document: MIL-F-8785C, section: "3.7.2.1", text: "Dryden form, L_u = 2 L_v = 2 L_w = 1750 ft in the spectra as written"}
    provenance: estimated
    basis: >-
      1750 ft for u, v and w, with the spectra written as Phi_u = sigma^2 (2 L/pi) / (1 + (L Omega)^2)
      and Phi_v,w = sigma^2 (L/pi) (1 + 3 (L Omega)^2) / (1 + (L Omega)^2)^2 (the MIL-F-8785C
      convention; MIL-HDBK-1797 writes the lateral and vertical forms with 2L and halves L).
    reference: public-facts.md section 8 (donfung/wind-estimation)
    value: 1750.0
    unit: ft

  - id: turbulence_poe_exponent_light
    kind: constant
    doc: "Probability of exceedance of light turbulence at medium/high altitude, as -log10(P): 1e-2."
    source: {document: MIL-F-8785C, section: "3.7.2.1", figure: "7 (light)"}
    provenance: estimated
    basis: Light turbulence is the 10^-2 curve of the specification's intensity chart.
    reference: JSBSim FGWinds (severity 3 = 1e-2, light); public-facts.md section 8
    value: 2.0
    unit: "1"

  - id: turbulence_poe_exponent_moderate
    kind: constant
    doc: "Probability of exceedance of moderate turbulence at medium/high altitude, as -log10(P): 1e-3."
    source: {document: MIL-F-8785C, section: "3.7.2.1", figure: "7 (moderate)"}
    provenance: estimated
    basis: Moderate turbulence is the 10^-3 curve.
    reference: JSBSim FGWinds (severity 4 = 1e-3, moderate); public-facts.md section 8
    value: 3.0
    unit: "1"

  - id: turbulence_poe_exponent_severe
    kind: constant
    doc: "Probability of exceedance of severe turbulence at medium/high altitude, as -log10(P): 1e-5."
    source: {document: MIL-F-8785C, section: "3.7.2.1", figure: "7 (severe)"}
    provenance: estimated
    basis: Severe turbulence is the 10^-5 curve.
    reference: JSBSim FGWinds (severity 6 = 1e-5, severe); public-facts.md section 8
    value: 5.0
    unit: "1"

  - id: turbulence_sigma_poe
    kind: table
    doc: >-
      Medium/high-altitude rms turbulence intensity sigma_u = sigma_v = sigma_w versus the
      probability of exceedance (as -log10 P: 0.699 = 2e-1, 1 = 1e-1, 2, 3, 4, 5, 6 = 1e-6) and
      altitude. Interpolating between exceedance curves (linear in log10 P) is this table's reading,
      not the specification's.
    source: {document: MIL-F-8785C, section: "3.7.2.1", figure: "7"}
    provenance: estimated
    basis: >-
      JSBSim's transcription of the specification's chart, rows 1 to 7 in its order (POE 2e-1, 1e-1,
      1e-2, 1e-3, 1e-4, 1e-5, 1e-6), columns 500 ... 80,000 ft; ft/s as JSBSim gives them. The first
      axis breakpoint 0.69897 is -log10(0.2).
    reference: >-
      JSBSim FGWinds.cpp (jsbsim.sourceforge.net doxygen source, lines 101-108);
      public-facts.md section 8
    output: {name: sigma, unit: fps}
    axes:
      - {name: poe_exponent, unit: "1", breakpoints: [0.69897, 1.0, 2.0, 3.0, 4.0, 5.0, 6.0], extrapolation: clamp}
      - {name: altitude, unit: ft, breakpoints: [500.0, 1750.0, 3750.0, 7500.0, 15000.0, 25000.0, 35000.0, 45000.0, 55000.0, 65000.0, 75000.0, 80000.0], extrapolation: clamp}
    data:
      - [3.2, 2.2, 1.5, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      - [4.2, 3.6, 3.3, 1.6, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      - [6.6, 6.9, 7.4, 6.7, 4.6, 2.7, 0.4, 0.0, 0.0, 0.0, 0.0, 0.0]
      - [8.6, 9.6, 10.6, 10.1, 8.0, 6.6, 5.0, 4.2, 2.7, 0.0, 0.0, 0.0]
      - [11.8, 13.0, 16.0, 15.1, 11.6, 9.7, 8.1, 8.2, 7.9, 4.9, 3.2, 2.1]
      - [15.6, 17.6, 23.0, 23.6, 22.1, 20.0, 16.0, 15.1, 12.1, 7.9, 6.2, 5.1]
      - [18.7, 21.5, 28.4, 30.2, 30.7, 31.0, 25.2, 23.1, 17.5, 10.7, 8.4, 7.2]

  - id: turbulence_roll_spectrum_factor
    kind: constant
    doc: >-
      Factor of the rolling-gust spectrum Phi_p(omega) = sigma_w^2 / (V L_w) * 0.8 (pi L_w / (4 b))^(1/3)
      / (1 + (4 b omega / (pi V))^2).
    source: {document: MIL-F-8785C, section: "3.7.1.1", text: "Dryden form, rotational turbulence p_g"}
    provenance: estimated
    basis: Transcribed from the specification's rotational spectra (Dryden form).
    reference: MathWorks Aerospace Blockset, Dryden Wind Turbulence Model (Continuous), which implements MIL-F-8785C
    value: 0.8
    unit: "1"

  - id: turbulence_roll_spectrum_exponent
    kind: constant
    doc: Exponent of (pi L_w / (4 b)) in the rolling-gust spectrum.
    source: {document: MIL-F-8785C, section: "3.7.1.1", text: "(pi L_w / 4 b)^(1/3)"}
    provenance: estimated
    basis: "1/3, written to double precision."
    reference: MathWorks Aerospace Blockset, Dryden Wind Turbulence Model (Continuous)
    value: 0.3333333333333333
    unit: "1"

  - id: turbulence_pitch_lag_span_factor
    kind: constant
    doc: >-
      Span factor k of the roll and pitch gust lag 1 / (1 + (k b / (pi V)) s): k = 4, in the spectra
      of p_g and of q_g = (s / V) / (1 + (4 b / (pi V)) s) w_g.
    source: {document: MIL-F-8785C, section: "3.7.1.1", text: "(4 b omega / (pi V))^2"}
    provenance: estimated
    basis: Transcribed from the specification's rotational spectra.
    reference: MathWorks Aerospace Blockset, Dryden Wind Turbulence Model (Continuous)
    value: 4.0
    unit: "1"

  - id: turbulence_yaw_lag_span_factor
    kind: constant
    doc: >-
      Span factor k of the yawing gust lag: r_g = -(s / V) / (1 + (3 b / (pi V)) s) v_g, k = 3.
    source: {document: MIL-F-8785C, section: "3.7.1.1", text: "(3 b omega / (pi V))^2"}
    provenance: estimated
    basis: Transcribed from the specification's rotational spectra.
    reference: MathWorks Aerospace Blockset, Dryden Wind Turbulence Model (Continuous)
    value: 3.0
    unit: "1"

  - id: turbulence_coefficient_tolerance
    kind: constant
    doc: >-
      Relative change of the airspeed or of the height above ground within which a step keeps the
      filters' coefficients and the intensities and scale lengths of the step that worked them out
      (issue 27: the exponentials, the moment series and the height laws' powers, not redone every step).
    source: {document: MIL-F-8785C, section: "3.7", text: "Dryden form"}
    provenance: estimated
    basis: >-
      An addition beyond the report and the specification (a numerical tolerance, not a model
      value). The held coefficients are the exact discretisation at a V and h within this fraction
      of the step's, so every filter state keeps unit variance; the correlation times and the
      intensities are off by at most about this fraction (far inside the laws' own uncertainty).
    reference: runtime/environment/src/turbulence.cc (discretisation)
    value: 0.001
    min: 0.0
    max: 0.01
    unit: "1"
