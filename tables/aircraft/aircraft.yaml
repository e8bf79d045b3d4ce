concern: aircraft
doc: >-
  Mass, inertia and geometry (report Tables 1 and 2). Table 3 lists the initial conditions a run
  must give: landing gear position, flap position, speed-brake position, altitude, velocity, p, q,
  r, alpha, beta, phi, theta, psi, thrust and mass; the scenario schema takes exactly these.
entries:
  - id: gross_weight
    kind: constant
    doc: Gross weight (constant through a run).
    source: {document: b720b-model-report, table: "1"}
    provenance: report
    value: 185000.0
    unit: lbf

  - id: mass
    kind: constant
    doc: Aircraft mass m.
    source: {document: b720b-model-report, table: "1"}
    provenance: report
    basis: "185,000 lb / 32.17 ft/s^2 = 5751 slug."
    value: 5751.0
    unit: slug

  - id: cg_position
    kind: constant
    doc: >-
      Centre-of-gravity position as a fraction of the mean aerodynamic chord (0.25 is the quarter
      chord, where the data are referred: a = 0).
    source: {document: b720b-model-report, table: "1"}
    provenance: erratum
    erratum:
      readings: ["Table 1: .25 % MAC", "25 % MAC (fraction .25)"]
      chosen: fraction .25 of MAC
      why: >-
        The pitching-moment data are referred to .25 MAC and the cg-shift terms use a = distance from
        .25 MAC to cg; .25 percent would put the cg 0.05 ft from the leading edge of the MAC, far
        outside any loading. The percent sign is a unit slip.
    value: 0.25
    unit: "1"

  - id: ixx
    kind: constant
    doc: "Roll moment of inertia I_x, body axes."
    source: {document: b720b-model-report, table: "1", text: Data not available}
    provenance: estimated
    basis: >-
      DC-8 (Teper 1969: W 190,000 lb, b 142.3 ft, Ixx 3.09e6) radius of gyration kx/b = .1607 rescaled
      to the 720B's mass and span: Ix = m (.1607 b)^2.
    reference: "public-facts.md section 2 (DERIVED, DC-8 row preferred)"
    value: 2540000.0
    unit: slugft2

  - id: iyy
    kind: constant
    doc: "Pitch moment of inertia I_y, body axes."
    source: {document: b720b-model-report, table: "1", text: Data not available}
    provenance: estimated
    basis: >-
      DC-8 ky/b = .1568 rescaled: Iy = m (.1568 b)^2. Span scaling may understate pitch inertia (the
      720B is 136 ft long); the FlightGear 707-320 (2.89e6 for a longer, heavier airplane) brackets
      it.
    reference: public-facts.md section 2 (DERIVED)
    value: 2420000.0
    unit: slugft2

  - id: izz
    kind: constant
    doc: "Yaw moment of inertia I_z, body axes."
    source: {document: b720b-model-report, table: "1", text: Data not available}
    provenance: estimated
    basis: "DC-8 kz/b = .2160 rescaled: Iz = m (.2160 b)^2."
    reference: public-facts.md section 2 (DERIVED)
    value: 4590000.0
    unit: slugft2

  - id: ixz
    kind: constant
    doc: "Product of inertia I_xz, body axes."
    source: {document: b720b-model-report, table: "1", text: Data not available}
    provenance: estimated
    basis: >-
      DC-8 ratio Ixz/Ix = .009 applied to Ix 2.54e6 (axis system of Teper's value not confirmed as
      body axes).
    reference: "public-facts.md sections 1a, 2"
    value: 23000.0
    unit: slugft2

  - id: wing_area
    kind: constant
    doc: Wing reference area S.
    source: {document: b720b-model-report, table: 2}
    provenance: report
    value: 2433.0
    unit: ft2

  - id: wing_span
    kind: constant
    doc: Wing span b.
    source: {document: b720b-model-report, table: 2}
    provenance: report
    value: 130.83
    unit: ft

  - id: mean_chord
    kind: constant
    doc: Wing mean aerodynamic chord c.
    source: {document: b720b-model-report, table: 2}
    provenance: report
    value: 20.16
    unit: ft

  - id: elevator_area
    kind: constant
    doc: Elevator area S_e (both sides).
    source: {document: b720b-model-report, table: 2}
    provenance: report
    value: 118.0
    unit: ft2

  - id: elevator_chord
    kind: constant
    doc: Elevator chord c_e.
    source: {document: b720b-model-report, table: 2}
    provenance: report
    value: 2.72
    unit: ft

  - id: rudder_area
    kind: constant
    doc: Rudder area S_r.
    source: {document: b720b-model-report, table: 2}
    provenance: report
    value: 102.0
    unit: ft2

  - id: rudder_chord
    kind: constant
    doc: Rudder chord c_r.
    source: {document: b720b-model-report, table: 2, text: Data not available}
    provenance: estimated
    basis: >-
      Rudder area 102 ft^2 over a rudder span of about 22 ft (720B fin about 27 ft tall above the
      fuselage) gives 4.6 ft.
    reference: report Table 2 (area); public-facts.md section 0
    value: 4.6
    unit: ft

  - id: aileron_area_outboard
    kind: constant
    doc: "Outboard aileron area, one side (Table 2: 2 x 19.4)."
    source: {document: b720b-model-report, table: 2}
    provenance: report
    value: 19.4
    unit: ft2

  - id: aileron_area_inboard
    kind: constant
    doc: "Inboard aileron area, one side (Table 2: 2 x 39.8)."
    source: {document: b720b-model-report, table: 2}
    provenance: report
    value: 39.8
    unit: ft2

  - id: aileron_chord_outboard
    kind: constant
    doc: Outboard aileron chord.
    source: {document: b720b-model-report, table: 2}
    provenance: report
    value: 2.09
    unit: ft

  - id: aileron_chord_inboard
    kind: constant
    doc: Inboard aileron chord.
    source: {document: b720b-model-report, table: 2}
    provenance: report
    value: 2.9
    unit: ft

  - id: elevator_inertia
    kind: constant
    doc: "Elevator moment of inertia about its hinge, I_e (both sides)."
    source: {document: b720b-model-report, table: 2, text: Data not available}
    provenance: estimated
    basis: >-
      Mass about 2 lb/ft^2 x 118 ft^2 = 7.3 slug, mass-balanced so the radius of gyration about the
      hinge is about c_e/2.6: I = 7.3 (2.72/2.6)^2 x 1.1 = 8.8, rounded to 8. With the estimated hinge
      derivatives this gives a surface mode near 20-30 rad/s, well below the 100 Hz integration limit.
    reference: >-
      report Table 2 (area, chord); generic light-alloy control-surface weights
    value: 8.0
    unit: slugft2

  - id: rudder_inertia
    kind: constant
    doc: "Rudder moment of inertia about its hinge, I_r."
    source: {document: b720b-model-report, table: 2, text: Data not available}
    provenance: estimated
    basis: >-
      Mass 2 lb/ft^2 x 102 ft^2 = 6.3 slug, radius of gyration about c_r/2.3 = 2.0 ft: 25 slug ft^2.
    reference: report Table 2; rudder_chord estimate
    value: 25.0
    unit: slugft2

  - id: aileron_inertia
    kind: constant
    doc: "Inboard aileron moment of inertia about its hinge, I_a (one side)."
    source: {document: b720b-model-report, table: 2, text: Data not available}
    provenance: estimated
    basis: >-
      Mass 2 lb/ft^2 x 39.8 ft^2 = 2.5 slug, mass-balanced radius of gyration about c_a/2.5 = 1.16 ft:
      3.4, rounded to 3.5.
    reference: report Table 2
    value: 3.5
    unit: slugft2

  - id: thrust_line_below_cg
    kind: constant
    doc: >-
      Mean distance of the engine thrust axis below the cg, l_E (already inside dC_mT: do not apply
      twice).
    source: {document: b720b-model-report, table: 2}
    provenance: report
    value: 2.28
    unit: ft

  - id: thrust_incidence
    kind: constant
    doc: >-
      Incidence of the engine thrust axis to the fuselage reference line, i_pr.
    source: {document: b720b-model-report, table: 2}
    provenance: report
    value: 0.0
    unit: deg

  - id: gravity
    kind: constant
    doc: Acceleration of gravity as the report uses it.
    source: {document: b720b-model-report, section: LIST OF ABBREVIATIONS AND SYMBOLS, text: g Acceleration of gravity (32.2)}
    provenance: report
    value: 32.2
    unit: fps2

  - id: radian
    kind: constant
    doc: >-
      One radian in degrees as the report's formulas write it (57.3); the runtime uses the exact
      value.
    source: {document: b720b-model-report, section: ACCELERATION EQUATIONS, text: /57.3}
    provenance: report
    value: 57.3
    unit: deg/rad

  - id: qbar_from_ve_divisor
    kind: constant
    doc: >-
      Dynamic pressure from equivalent airspeed: q = Ve^2 / 295 psf with Ve in knots.
    source: {document: b720b-model-report, section: LONGITUDINAL CONTROL SYSTEM, text: q = Ve^2/295 (PSF)}
    provenance: report
    value: 295.0
    unit: "1"

  - id: accelerometer_station
    kind: constant
    doc: "Distance of the normal accelerometer ahead of the cg, x_accel."
    source: {document: b720b-model-report, section: ACCELERATION EQUATIONS, text: x_accel distance from center of gravity to accelerometer station}
    provenance: estimated
    basis: >-
      Not given. 0 places the accelerometer at the cg, so a_n is the cg normal acceleration until the
      real station is known.
    reference: report notation list
    value: 0.0
    unit: ft

  - id: main_gear_below_cg
    kind: constant
    doc: >-
      Height of the main-gear contact point below the cg (body z), for touchdown detection.
    source: {document: b720b-model-report, figure: 5}
    provenance: estimated
    basis: >-
      720B on its gear: cg about 12 ft above the ground line with the wing 12 ft up
      (ground_effect.yaml) and the cg near the wing plane; the main gear contact point therefore 12 ft
      below the cg along body z at zero pitch.
    reference: report Figure 5 caption (three-view lost); 707 family layout
    value: 12.0
    unit: ft

  - id: main_gear_aft_of_cg
    kind: constant
    doc: >-
      Distance of the main-gear contact point aft of the cg (body x), for touchdown detection with the
      nose up.
    source: {document: b720b-model-report, figure: 5}
    provenance: estimated
    basis: >-
      Main gear of 707-family airplanes sits about 15 percent MAC aft of the quarter chord: 0.15 x
      20.16 = 3 ft.
    reference: 707 family layout
    value: 3.0
    unit: ft
