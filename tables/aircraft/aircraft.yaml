concern: aircraft
doc: >-
  Geometry (report Table 2) and the constants of the equations of motion. Weight, cg and
  inertias, which a run may set, are in mass.yaml.
entries:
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
    documentation_only: true
    documentation_only_reason: >-
      Rudder geometry of Table 2, the basis of the rudder hinge-moment and inertia estimates; the
      runtime's rudder is powered (PCU) and reads no geometry.
    doc: Rudder area S_r.
    source: {document: b720b-model-report, table: 2}
    provenance: report
    value: 102.0
    unit: ft2

  - id: rudder_chord
    kind: constant
    documentation_only: true
    documentation_only_reason: >-
      Rudder geometry (basis of rudder_inertia); the runtime's powered rudder reads no geometry.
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
    documentation_only: true
    documentation_only_reason: >-
      Outboard aileron geometry of Table 2; the runtime's outboard aileron follows the inboard one
      through the data and reads no geometry.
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
    documentation_only: true
    documentation_only_reason: >-
      Outboard aileron geometry of Table 2; no runtime code reads surface geometry.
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
    documentation_only: true
    documentation_only_reason: >-
      The rudder's inertia about its hinge, for a free (boost-off) rudder; the runtime's rudder is
      driven by its PCU (rudder_pcu_time_constant) and never free.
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
    documentation_only: true
    documentation_only_reason: >-
      The report's thrust arm l_E, already inside dC_mT (installation.yaml); applying it again would
      count the thrust moment twice, so the runtime must not read it.
    doc: >-
      Mean distance of the engine thrust axis below the cg, l_E (already inside dC_mT: do not apply
      twice).
    source: {document: b720b-model-report, table: 2}
    provenance: report
    value: 2.28
    unit: ft

  - id: thrust_incidence
    kind: constant
    documentation_only: true
    documentation_only_reason: >-
      The report's thrust incidence i_pr, zero: the thrust acts along the body x-axis, which the
      runtime assumes without reading it.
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
      One radian in degrees as the report's formulas write it (57.3). The runtime's conversions use
      the exact value (runtime/core/include/b720/core/units.h); this one serves only trim's Newton scaling
      (runtime/analysis/src/trim.cc), where the unknowns in degrees are scaled by 1/57.3 so that their
      finite-difference steps match those of the unknowns in radians.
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
