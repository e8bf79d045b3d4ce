concern: wind
doc: >-
  Mean wind field: the wind-shear profiles of the steady wind with height (MIL-F-8785C 3.7.3 log
  profile, and a power law), the Oseguera-Bowles axisymmetric downburst (NASA TM-100632) and the
  defaults of a scenario's microburst. None of it is in the 720B report; every entry is estimated
  from the public standard or paper it names. docs/environment.md gives the equations.
entries:
  - id: shear_reference_height
    kind: constant
    doc: Height of the measured wind the shear profile is scaled from (W20, the wind at 20 ft).
    source: {document: MIL-F-8785C, section: "3.7.3"}
    provenance: estimated
    basis: >-
      The standard's mean-wind profile is written in terms of the wind at 20 ft; the MathWorks Wind
      Shear Model (which implements MIL-F-8785C) takes the measured wind at 6 m (20 ft). Default
      of WindShear::reference_height_ft.
    reference: MathWorks Aerospace Blockset, Wind Shear Model block doc; public-facts.md section 8
    value: 20.0
    unit: ft
    min: 3.0
    max: 1000.0

  - id: shear_z0_category_c
    kind: constant
    doc: Surface roughness length z0 of the log profile for Category C (terminal) flight phases.
    source: {document: MIL-F-8785C, section: "3.7.3", text: "z0 = 0.15 ft for Category C flight phases"}
    provenance: estimated
    basis: >-
      The MathWorks Wind Shear Model doc confirms the Category C / other selection; the value
      0.15 ft is the standard's as quoted by public implementations (e.g. repo nikovert/AWE_Simulation
      wind_shear.m), not read from the standard itself (public-facts.md section 8: not verified).
    reference: public-facts.md section 8 (wind-shear row)
    value: 0.15
    unit: ft
    min: 0.0
    max: 3.0

  - id: shear_z0_other
    kind: constant
    doc: Surface roughness length z0 of the log profile for all other flight phases.
    source: {document: MIL-F-8785C, section: "3.7.3", text: "z0 = 2.0 ft for all other flight phases"}
    provenance: estimated
    basis: As shear_z0_category_c; the 2.0 ft value is not verified against the standard's text.
    reference: public-facts.md section 8 (wind-shear row)
    value: 2.0
    unit: ft
    min: 0.0
    max: 3.0

  - id: shear_min_height
    kind: constant
    doc: >-
      Lowest height at which the shear profile is evaluated. Below it the profile holds its value
      at this height (and its gradient is zero), so ln(h/z0) never reaches zero or goes negative.
    source: {document: MIL-F-8785C, section: "3.7.3"}
    provenance: estimated
    basis: >-
      The log profile is zero at h = z0 and negative below; an airplane's centre of gravity on the
      runway is above 3 ft. 3 ft is the lower limit quoted for the MIL-F-8785C profile by the
      MathWorks Wind Shear Model doc (not verified against the standard's text). Holding, not
      extrapolating, keeps the wind finite and its gradient bounded at touchdown.
    reference: MathWorks Aerospace Blockset, Wind Shear Model block doc (limits not verified)
    value: 3.0
    unit: ft
    min: 0.0

  - id: shear_max_height
    kind: constant
    doc: >-
      Highest height at which the shear profile is evaluated. Above it the profile holds its value
      at this height (and its gradient is zero).
    source: {document: MIL-F-8785C, section: "3.7.3"}
    provenance: estimated
    basis: >-
      The MIL-F-8785C low-altitude region ends at 1000 ft (the same boundary as its low-altitude
      turbulence, public-facts.md section 8); above it the wind is taken as constant with height.
      Limit not verified against the standard's text.
    reference: "public-facts.md section 8 (Dryden low-altitude row, h < 1000 ft)"
    value: 1000.0
    unit: ft
    min: 0.0

  - id: shear_power_law_exponent
    kind: constant
    doc: Default exponent n of the power-law profile u(h) = W_ref (h/h_ref)^n.
    source: {document: "power-law wind profile", text: "one-seventh power law"}
    provenance: estimated
    basis: >-
      The classical 1/7 power law of a neutral turbulent boundary layer; the docs.rs crate
      ballistics-engine (WindShearModel::PowerLaw) uses the same default. Not from MIL-F-8785C,
      which specifies the log profile.
    reference: "ballistics-engine docs (WindShearModelV1::PowerLaw: 1/7 power-law boundary-layer profile)"
    value: 0.14285714285714285
    unit: "1"
    min: 0.0
    max: 1.0

  - id: microburst_zstar_reference
    kind: constant
    doc: >-
      Oseguera-Bowles characteristic height z* "out of the boundary layer" (outflow depth scale),
      at the reference shape. The runtime scales z* and epsilon together so that the altitude of
      maximum outflow equals the scenario's; their ratio (6.67) sets the shape.
    source: {document: NASA TM-100632, section: "model equations", text: "z* characteristic height out of boundary layer"}
    provenance: estimated
    basis: >-
      200 m (656.17 ft), the value a public implementation of the model uses (an open-source
      flight simulator's world::microburst_outflow_depth_m); with epsilon 30 m it puts the
      maximum outflow at 67 m (220 ft), inside the 50-100 m band of observed microbursts. The
      paper's own example values were not found in a readable public copy.
    reference: Oseguera & Bowles, NASA TM-100632 (1988); public implementation noted in docs/environment.md
    value: 656.1679790026246
    unit: ft
    min: 0.0

  - id: microburst_epsilon_reference
    kind: constant
    doc: >-
      Oseguera-Bowles characteristic height epsilon "into the boundary layer" (ground-layer scale),
      at the reference shape; scaled with microburst_zstar_reference.
    source: {document: NASA TM-100632, section: "model equations", text: "epsilon characteristic height into boundary layer"}
    provenance: estimated
    basis: 30 m (98.43 ft), from the same public implementation as microburst_zstar_reference.
    reference: Oseguera & Bowles, NASA TM-100632 (1988)
    value: 98.42519685039369
    unit: ft
    min: 0.0

  - id: microburst_radial_peak
    kind: constant
    doc: >-
      Radius of maximum outflow over the downdraft radius R, x = r/R where the radial shaping
      function (1 - exp(-x^2))/x peaks: x^2 is the positive root of exp(s) = 1 + 2 s.
    source: {document: NASA TM-100632, section: "model equations", text: "u proportional to (R^2/2r)(1 - exp(-(r/R)^2))"}
    provenance: estimated
    basis: >-
      Derived, not printed: d/dx[(1 - exp(-x^2))/x] = 0 gives exp(x^2) = 1 + 2 x^2; Newton's
      method on s = x^2 gives s = 1.2564312086261697, x = 1.1209064227785341 (wind_field_test
      checks the root). The shaping function's peak value there is 0.63817.
    reference: Oseguera & Bowles, NASA TM-100632 (1988), radial outflow equation
    value: 1.1209064227785341
    unit: "1"
    min: 1.0
    max: 1.2

  - id: microburst_default_radius
    kind: constant
    doc: Default downdraft radius R of a scenario's microburst (Microburst::radius_ft).
    source: {document: NASA TM-100632, text: "radius of the downburst shaft"}
    provenance: estimated
    basis: >-
      3000 ft (0.9 km): a microburst is a downburst under 4 km across (Fujita); the maximum
      outflow then lies 1.12 R = 3360 ft from the centre.
    reference: Fujita's microburst definition (diameter < 4 km)
    value: 3000.0
    unit: ft
    min: 0.0

  - id: microburst_default_max_outflow
    kind: constant
    doc: Default maximum radial outflow of a scenario's microburst (Microburst::max_outflow_kt).
    source: {document: NASA TM-100632, text: "maximum outflow"}
    provenance: estimated
    basis: 30 kt each way, a 60 kt headwind-to-tailwind change across the burst (a severe case).
    reference: Oseguera & Bowles, NASA TM-100632 (1988)
    value: 30.0
    unit: kt
    min: 0.0

  - id: microburst_default_altitude_of_max
    kind: constant
    doc: Default altitude of maximum outflow of a scenario's microburst (Microburst::altitude_of_max_ft).
    source: {document: NASA TM-100632, text: "altitude of maximum outflow"}
    provenance: estimated
    basis: 250 ft, near the 220 ft of the reference shape (z* 200 m, epsilon 30 m).
    reference: Oseguera & Bowles, NASA TM-100632 (1988)
    value: 250.0
    unit: ft
    min: 0.0
