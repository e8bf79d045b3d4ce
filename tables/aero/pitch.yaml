concern: pitch
doc: >-
  Pitching moment about the quarter-chord in stability axes (report Table 6). The sum is the
  pitching_moment_coefficient build-up at the end of this file, the cg-shift terms the
  dcm_cg_transfer build-up.
entries:
  - id: cm_basic
    kind: table
    doc: >-
      Basic pitching-moment coefficient about the quarter-chord, rigid airplane, stabilizer at -4 deg,
      C_m0, versus alpha, flap angle and leading-edge flap (0 retracted, 1 extended).
    source: {document: b720b-model-report, figure: 13}
    provenance: estimated
    basis: >-
      Cm0 = c0(dF) + m(alpha) + LE term. m(alpha): -.016/deg to 10 deg (static margin about 0.18
      against CL_alpha .089/deg), -.010/deg from 10 to 12 deg, -.004/deg beyond (swept-wing pitch-up).
      c0 = .10/.040/.008/-.020/-.046 at flaps 0/20/30/40/50, set so that the report's own build-up
      (dCm0, dCm_alpha, Cm_S, dCm_T, dCm_G) trims with the stabilizer near -3 deg in cruise (20,000
      ft, M .4), -3.4 deg at flaps 30 / 180 KEAS and -7 deg at flaps 50 / 140 KEAS with the elevator
      near zero, inside the report's -13 to +1.5 deg travel; the flap increment (-0.146 for flaps 50)
      is -0.23 per unit of flap lift, typical of double-slotted flaps on a swept wing. Leading-edge
      flaps off their schedule shift Cm by +/-0.008.
    reference: >-
      report Tables 4, 6, 10 (trim balance worked from them); public-facts.md section 1 (747 Cm_alpha
      -1.45/rad at CL 1.76 for spread)
    output: {name: c_m0, unit: "1"}
    axes:
      - {name: alpha, unit: deg, breakpoints: [-4.0, 0.0, 4.0, 8.0, 10.0, 12.0, 14.0, 16.0], extrapolation: linear}
      - {ref: flap_five, extrapolation: clamp}
      - {ref: le_flap_position, extrapolation: clamp}
    data:
      - 
        - [0.164, 0.156]
        - [0.112, 0.104]
        - [0.08, 0.072]
        - [0.052, 0.044]
        - [0.026, 0.018]
      - 
        - [0.1, 0.092]
        - [0.048, 0.04]
        - [0.016, 0.008]
        - [-0.012, -0.02]
        - [-0.038, -0.046]
      - 
        - [0.036, 0.028]
        - [-0.016, -0.024]
        - [-0.048, -0.056]
        - [-0.076, -0.084]
        - [-0.102, -0.11]
      - 
        - [-0.028, -0.036]
        - [-0.08, -0.088]
        - [-0.112, -0.12]
        - [-0.14, -0.148]
        - [-0.166, -0.174]
      - 
        - [-0.06, -0.068]
        - [-0.112, -0.12]
        - [-0.144, -0.152]
        - [-0.172, -0.18]
        - [-0.198, -0.206]
      - 
        - [-0.08, -0.088]
        - [-0.132, -0.14]
        - [-0.164, -0.172]
        - [-0.192, -0.2]
        - [-0.218, -0.226]
      - 
        - [-0.088, -0.096]
        - [-0.14, -0.148]
        - [-0.172, -0.18]
        - [-0.2, -0.208]
        - [-0.226, -0.234]
      - 
        - [-0.096, -0.104]
        - [-0.148, -0.156]
        - [-0.18, -0.188]
        - [-0.208, -0.216]
        - [-0.234, -0.242]

  - id: dcm0_mach_altitude
    kind: formula
    doc: >-
      Deviation of the basic moment coefficient due to Mach and altitude, dC_m0 = .015 ((20,000 -
      h)/20,000) M.
    source: {document: b720b-model-report, table: 6, section: PITCHING MOMENT CHARACTERISTICS}
    provenance: report
    output: {name: dc_m0, unit: "1"}
    inputs:
      - {name: mach, unit: "1", range: [0.0, 0.5]}
      - {name: h, unit: ft, range: [0.0, 20000.0]}
    expr: "0.015 * ((20000.0 - h) / 20000.0) * mach"

  - id: dcm_alpha
    kind: formula
    doc: >-
      Deviation of the moment-curve slope, dC_m_alpha (multiplies alpha in deg) = (.022M - .0018) -
      (h/20,000)(.01M - .0005).
    source: {document: b720b-model-report, table: 6, section: PITCHING MOMENT CHARACTERISTICS}
    provenance: erratum
    erratum:
      readings: ["Table 6: (.022M-.0018) - h/20,000 (.01M-.005)", "text: (.022M-.0018) - h/20,000 (.01M-.0005)"]
      chosen: "text: .0005"
      why: >-
        With .0005 the deviation shrinks with altitude at a given Mach (0.007 at sea level, 0.0035 at
        20,000 ft for M .4) and nearly vanishes as M goes to 0, as the lift-slope deviation of Table 12
        does (an aeroelastic effect that scales with dynamic pressure). With .005 it would grow with
        altitude and change sign at M 0, which no dynamic-pressure effect does.
    output: {name: dc_m_alpha, unit: 1/deg}
    inputs:
      - {name: mach, unit: "1", range: [0.0, 0.5]}
      - {name: h, unit: ft, range: [0.0, 20000.0]}
    expr: "(0.022 * mach - 0.0018) - (h / 20000.0) * (0.01 * mach - 0.0005)"

  - id: cm_stabilizer
    kind: formula
    doc: >-
      Moment due to stabilizer angle from -4 deg, C_m_SFRL (multiplies S_FRL + 4) = .01M - .03065 per
      deg.
    source: {document: b720b-model-report, table: 6, section: PITCHING MOMENT CHARACTERISTICS}
    provenance: erratum
    erratum:
      readings: ["Table 6 and text: .01M - .3065", "corrected: .01M - .03065"]
      chosen: .01M - .03065
      why: >-
        Off by a factor of ten. The elevator's moment-to-lift ratio is Cm_de/CL_de = -.01352/.0042 =
        -3.2 chords (a 65 ft tail arm). The stabilizer's lift derivative is .01/deg, so its moment
        derivative must be about -3.2 x .01 = -.032/deg, and -.03065 matches that (the stabilizer is
        then 2.3 times as powerful as the elevator, close to its 2.4 times the lift). -.3065 would need
        a 620 ft tail arm, and a 1 deg trim change would move Cm by ten times the whole elevator's 1 deg
        effect. The .01M term keeps its printed value (a 13 percent aeroelastic loss at M .4, like the
        elevator's).
    output: {name: c_m_stab, unit: 1/deg}
    inputs:
      - {name: mach, unit: "1", range: [0.0, 0.5]}
    expr: "0.01 * mach - 0.03065"

  - id: dcm_elevator
    kind: formula
    doc: >-
      Moment increment due to elevator, with static aeroelastic effects, dC_m_de = [-.01352 de +
      .000003167 de^3][.98 - .000667 (Ve - 100)].
    source: {document: b720b-model-report, table: 6, section: PITCHING MOMENT CHARACTERISTICS, text: restricted to -23.5 < de < 15}
    provenance: report
    output: {name: dc_m_de, unit: "1"}
    inputs:
      - {name: elevator, unit: deg, range: [-23.5, 15.0]}
      - {name: ve, unit: kt, range: [60.0, 400.0]}
    expr: "(-0.01352 * elevator + 0.000003167 * elevator ** 3) * (0.98 - 0.000667 * (ve - 100.0))"

  - id: dcm_cg_shift
    kind: formula
    doc: >-
      Moment change per unit cg shift a/c, dC_m(a/c) = [(.068M - .13) - (h/20,000)(.048M - .007)][1 +
      .156 dF - .00104 dF^2].
    source: {document: b720b-model-report, table: 6, section: PITCHING MOMENT CHARACTERISTICS}
    provenance: report
    output: {name: dc_m_cg, unit: "1"}
    inputs:
      - {name: mach, unit: "1", range: [0.0, 0.5]}
      - {name: h, unit: ft, range: [0.0, 20000.0]}
      - {name: flap, unit: deg, range: [0.0, 50.0]}
    expr: "((0.068 * mach - 0.13) - (h / 20000.0) * (0.048 * mach - 0.007)) * (1.0 + 0.156 * flap - 0.00104 * flap ** 2)"

  - id: dcm_alpha_cg_shift
    kind: table
    doc: >-
      Change of the moment slope with alpha per unit cg shift, dC_m_alpha(a/c) (multiplies (a/c) alpha
      in deg).
    source: {document: b720b-model-report, table: 15}
    provenance: report
    output: {name: dc_m_alpha_cg, unit: 1/deg}
    axes:
      - {name: mach, unit: "1", breakpoints: [0.15, 0.2, 0.3, 0.4], extrapolation: clamp}
      - {ref: altitude_table11, extrapolation: clamp}
    data:
      - [-.0862, -.0877, -.0885]
      - [-.085, -.0866, -.088]
      - [-.0805, -.0835, -.086]
      - [-.0756, -.08, -.084]

  - id: dcm_ground_effect
    kind: formula
    doc: >-
      Moment increment in ground effect (flaps down), dC_m_GE = K (.0208 - .14604 CL + .04476 CL^2).
    source: {document: b720b-model-report, table: 6, section: PITCHING MOMENT CHARACTERISTICS}
    provenance: erratum
    erratum:
      readings: ["Table 6: .14604", "text: .14606"]
      chosen: "Table 6: .14604"
      why: >-
        The readings differ by 2e-5 CL (under 0.003 percent of the term): no physical test separates
        them. The summary tables are the report's programming reference ('Variables Required for
        Programming'), so Table 6 is used.
    output: {name: dc_m_ge, unit: "1"}
    inputs:
      - {name: k_ge, unit: "1", range: [0.0, 1.0]}
      - {name: c_l, unit: "1", range: [0.0, 2.0]}
    expr: "k_ge * (0.0208 - 0.14604 * c_l + 0.04476 * c_l ** 2)"

  - id: dcm_airbrake_inboard_flaps_up
    kind: table
    doc: >-
      Pitching-moment increment of the inboard airbrake, flaps up (either airbrake; double for both).
    source: {document: b720b-model-report, figure: 14}
    provenance: estimated
    basis: >-
      Shape S(d) = 0, .12, .35, .58, .77, .91, 1.0 at d = 0..60 deg (spoiler dead zone then
      saturation, as for upper-surface spoilers on swept wings) times an aeroelastic factor 1 - .0012
      q with q = 0.7 p(h) M^2 psf (US 1976 pressure), times the peak increment given below; peak -0.03
      at 60 deg: the inboard spoilers sit ahead of the cg on the swept wing and reduce the downwash at
      the tail, both nose-down.
    reference: >-
      public-facts.md section 4 (Roskam Part I drag increments, generic swept-wing transport); report
      Figures 7-9, 14-16 captions
    output: {name: dc_m_ab, unit: "1"}
    axes:
      - {ref: airbrake_seven, extrapolation: clamp}
      - {ref: mach_airbrake, extrapolation: clamp}
      - {ref: altitude_table11, extrapolation: clamp}
    data:
      - 
        - [-0.0, -0.0, -0.0]
        - [-0.0, -0.0, -0.0]
        - [-0.0, -0.0, -0.0]
      - 
        - [-0.003344, -0.003424, -0.003482]
        - [-0.003024, -0.003204, -0.003335]
        - [-0.002576, -0.002896, -0.003129]
      - 
        - [-0.009753, -0.009987, -0.010157]
        - [-0.00882, -0.009345, -0.009728]
        - [-0.007514, -0.008446, -0.009128]
      - 
        - [-0.016163, -0.016549, -0.016831]
        - [-0.014616, -0.015486, -0.016121]
        - [-0.012451, -0.013997, -0.015126]
      - 
        - [-0.021458, -0.02197, -0.022345]
        - [-0.019404, -0.020559, -0.021402]
        - [-0.01653, -0.018582, -0.020081]
      - 
        - [-0.025359, -0.025965, -0.026408]
        - [-0.022932, -0.024296, -0.025293]
        - [-0.019535, -0.02196, -0.023732]
      - 
        - [-0.027867, -0.028533, -0.02902]
        - [-0.0252, -0.026699, -0.027794]
        - [-0.021467, -0.024132, -0.026079]

  - id: dcm_airbrake_outboard_flaps_up
    kind: table
    doc: >-
      Pitching-moment increment of the outboard airbrake, flaps up (either airbrake; double for both).
    source: {document: b720b-model-report, figure: 15}
    provenance: estimated
    basis: >-
      Shape S(d) = 0, .12, .35, .58, .77, .91, 1.0 at d = 0..60 deg (spoiler dead zone then
      saturation, as for upper-surface spoilers on swept wings) times an aeroelastic factor 1 - .0012
      q with q = 0.7 p(h) M^2 psf (US 1976 pressure), times the peak increment given below; peak 0.012
      at 60 deg: the outboard spoilers sit aft of the cg on the swept wing: losing lift there pitches
      nose-up, partly offset by the tail.
    reference: >-
      public-facts.md section 4 (Roskam Part I drag increments, generic swept-wing transport); report
      Figures 7-9, 14-16 captions
    output: {name: dc_m_ab, unit: "1"}
    axes:
      - {ref: airbrake_seven, extrapolation: clamp}
      - {ref: mach_airbrake, extrapolation: clamp}
      - {ref: altitude_table11, extrapolation: clamp}
    data:
      - 
        - [0.0, 0.0, 0.0]
        - [0.0, 0.0, 0.0]
        - [0.0, 0.0, 0.0]
      - 
        - [0.001338, 0.00137, 0.001393]
        - [0.00121, 0.001282, 0.001334]
        - [0.00103, 0.001158, 0.001252]
      - 
        - [0.003901, 0.003995, 0.004063]
        - [0.003528, 0.003738, 0.003891]
        - [0.003005, 0.003378, 0.003651]
      - 
        - [0.006465, 0.00662, 0.006733]
        - [0.005847, 0.006194, 0.006448]
        - [0.00498, 0.005599, 0.00605]
      - 
        - [0.008583, 0.008788, 0.008938]
        - [0.007762, 0.008223, 0.008561]
        - [0.006612, 0.007433, 0.008032]
      - 
        - [0.010143, 0.010386, 0.010563]
        - [0.009173, 0.009719, 0.010117]
        - [0.007814, 0.008784, 0.009493]
      - 
        - [0.011147, 0.011413, 0.011608]
        - [0.01008, 0.01068, 0.011118]
        - [0.008587, 0.009653, 0.010432]

  - id: dcm_airbrake_flaps_down
    kind: table
    doc: >-
      Pitching-moment increment of the airbrakes, flaps down, versus airbrake angle (linear
      interpolation to the flaps-up data is allowed by the report).
    source: {document: b720b-model-report, figure: 16}
    provenance: estimated
    basis: >-
      S(d) as for Figures 14-15 with peak -0.020 at 60 deg: with flaps down the spoilers also reduce
      the flap's aft load, a smaller net nose-down moment than flaps up inboard.
    reference: >-
      public-facts.md section 4 (Roskam Part I drag increments, generic swept-wing transport); report
      Figures 7-9, 14-16 captions
    output: {name: dc_m_ab, unit: "1"}
    axes:
      - {ref: airbrake_seven, extrapolation: clamp}
    data: [-0.0, -0.0024, -0.007, -0.0116, -0.0154, -0.0182, -0.02]

  - id: dcm_gear
    kind: formula
    doc: "Moment increment due to landing gear, dC_mG = .014 - .0003 dF."
    source: {document: b720b-model-report, table: 6, section: PITCHING MOMENT CHARACTERISTICS}
    provenance: report
    output: {name: dc_m_g, unit: "1"}
    inputs:
      - {name: flap, unit: deg, range: [0.0, 50.0]}
    expr: "0.014 - 0.0003 * flap"

  - id: cm_alpha_dot
    kind: formula
    doc: >-
      Moment due to alpha-dot, C_m_alpha-dot = -.096 + .04 ((20,000 - h)/20,000) M, per deg (used as
      (c/2V) C_m_alpha-dot alpha-dot).
    source: {document: b720b-model-report, table: 6, section: PITCHING MOMENT CHARACTERISTICS}
    provenance: report
    output: {name: c_m_alpha_dot, unit: 1/deg}
    inputs:
      - {name: mach, unit: "1", range: [0.0, 0.5]}
      - {name: h, unit: ft, range: [0.0, 20000.0]}
    expr: "-0.096 + 0.04 * ((20000.0 - h) / 20000.0) * mach"

  - id: cm_theta_dot
    kind: formula
    doc: >-
      Moment due to theta-dot (pitch damping), C_m_theta-dot = -.25 + [.04 + ((20,000 -
      h)/20,000)(.064)] M, per deg.
    source: {document: b720b-model-report, table: 6, section: PITCHING MOMENT CHARACTERISTICS}
    provenance: report
    output: {name: c_m_theta_dot, unit: 1/deg}
    inputs:
      - {name: mach, unit: "1", range: [0.0, 0.5]}
      - {name: h, unit: ft, range: [0.0, 20000.0]}
    expr: "-0.25 + (0.04 + ((20000.0 - h) / 20000.0) * 0.064) * mach"

  - id: dcm_thrust
    kind: formula
    doc: >-
      Moment increment due to engine thrust, dC_mT = .0321 (T1 + T4)/Ve^2 + .0462 (T2 + T3)/Ve^2 (it
      already holds the thrust-line moment: do not add T l_E again).
    source: {document: b720b-model-report, table: 6, section: PITCHING MOMENT CHARACTERISTICS}
    provenance: report
    basis: >-
      The coefficients carry units of kt^2/lbf. As a check, .0321 and .0462 equal z 295/(S c) with z =
      5.3 and 7.7 ft: outboard and inboard thrust lines below the cg (wing dihedral lifts the outboard
      pods).
    output: {name: dc_m_t, unit: "1"}
    inputs:
      - {name: t1, unit: lbf, range: [0.0, 20000.0]}
      - {name: t2, unit: lbf, range: [0.0, 20000.0]}
      - {name: t3, unit: lbf, range: [0.0, 20000.0]}
      - {name: t4, unit: lbf, range: [0.0, 20000.0]}
      - {name: ve, unit: kt, range: [60.0, 400.0]}
    expr: "0.0321 * (t1 + t4) / ve ** 2 + 0.0462 * (t2 + t3) / ve ** 2"

  - id: dcm_airbrake_flaps_up_both
    kind: buildup
    doc: Pitching-moment increment of the airbrakes on the flaps-up data, each brake looked up only when it is out.
    source: {document: b720b-model-report, table: 6, figure: "14, 15"}
    provenance: report
    output: {name: dc_m_ab_up, unit: "1"}
    inputs: aero_condition
    terms:
      - factors: [{dcm_airbrake_inboard_flaps_up: {airbrake: airbrake_in7}}]
        when: ["airbrake_inboard > 0"]
      - factors: [{dcm_airbrake_outboard_flaps_up: {airbrake: airbrake_out7}}]
        when: ["airbrake_outboard > 0"]

  - id: dcm_airbrake_flaps_down_both
    kind: buildup
    doc: Pitching-moment increment of the airbrakes on the flaps-down data (Figure 16 serves either brake).
    source: {document: b720b-model-report, table: 6, figure: 16}
    provenance: report
    output: {name: dc_m_ab_down, unit: "1"}
    inputs: aero_condition
    terms:
      - factors: [{dcm_airbrake_flaps_down: {airbrake: airbrake_in7}}]
        when: ["airbrake_inboard > 0"]
      - factors: [{dcm_airbrake_flaps_down: {airbrake: airbrake_out7}}]
        when: ["airbrake_outboard > 0"]

  - id: pitching_moment_coefficient
    kind: buildup
    doc: >-
      Pitching-moment coefficient about .25 MAC, report Table 6, without the cg-shift terms
      (dcm_cg_transfer: a run at the reference cg pays nothing for them). dCm_GE is given for the
      flaps-down condition only, so it carries the flaps-down weight; dCm_T holds the thrust-line
      moment (the force equations add no T l_E moment).
    source: {document: b720b-model-report, table: 6}
    provenance: report
    output: {name: c_m, unit: "1"}
    inputs: aero_condition
    terms:
      - [cm_basic]
      - [dcm0_mach_altitude]
      - [dcm_alpha, alpha]
      - [cm_stabilizer, stabilizer_from_reference]
      - [dcm_elevator]
      - [w_down, dcm_ground_effect]
      - factors: [airbrake_flaps_up_weight, dcm_airbrake_flaps_up_both]
        when: ["w_down < 1"]
        when_any: ["airbrake_inboard > 0", "airbrake_outboard > 0"]
      - factors: [w_down, dcm_airbrake_flaps_down_both]
        when: ["w_down > 0"]
        when_any: ["airbrake_inboard > 0", "airbrake_outboard > 0"]
      - [gear, dcm_gear]
      - [c_over_2v, cm_alpha_dot, alpha_dot]
      - [c_over_2v, cm_theta_dot, q]
      - [dcm_thrust]
      # Zero at and below the lift data's end (16 deg, stall.yaml; StallTablesTest), so looked up only
      # past it: the same +0.0 there without the search (issue 27).
      - factors: [dcm_stall]
        when: ["alpha > 16"]

  - id: dcm_cg_transfer
    kind: buildup
    doc: >-
      The cg-shift terms of Table 6 (Table 15 and the dCm(a/c) formula): zero at the data's .25 MAC
      reference, added by the runtime only when the cg is elsewhere.
    source: {document: b720b-model-report, table: "6, 15"}
    provenance: report
    output: {name: dc_m_cg, unit: "1"}
    inputs: aero_condition
    terms:
      - [dcm_cg_shift, a_over_c]
      - [dcm_alpha_cg_shift, a_over_c, alpha]
