concern: drag
doc: >-
  Drag in stability axes (report Table 5). The sum is the drag_coefficient build-up at the end of
  this file.
entries:
  - id: cd_basic
    kind: table
    doc: >-
      Basic drag coefficient C_D0 versus lift coefficient, trailing-edge flap angle and leading-edge
      flap (0 retracted, 1 extended).
    source: {document: b720b-model-report, figure: 10}
    provenance: estimated
    basis: >-
      Parabolic polar CD = CD0 + k (CL - CLmin)^2 + 0.2 max(0, CL - CLbreak)^2. Clean: the 707-320B's
      BADA cruise polar, CD0 .0142, k .0627, CLmin 0 (on its own wing area; the 720B has the 707's wing
      section and sweep on a shorter span), CLbreak 1.0: the formula's L/D is 15.9 at the 175,000 lb
      cruise CL .66 and 16.8 at its best CL .48; tabulated every .2 in CL and interpolated, 15.7 and
      16.5 (CL .4), and b720 validate's trimmed cruise 15.74. Flaps 20/30/40/50: CD0
      .040/.062/.084/.105, k .064/.065/.0655/.066, CLmin .25/.33/.40/.45, CLbreak
      1.35/1.45/1.5/1.55; flaps 50 with the gear (.0221) gives the bare polar's L/D 7.0-7.2 at CL
      1.08-1.14 and 7.1 at CL 1.76, and the trimmed 140 KEAS approach 6.83 (validate: the tail's trim
      and the sideslip and elevator terms add drag), against BADA's 46-type landing median 7.4 and
      the 747's power approach 6.7 (CL 1.76, CD .263). The flaps-down values assume the leading-edge flaps out (their normal
      schedule): retracting them takes .003 off CD0 and .25 off CLbreak; extending them flaps-up adds
      .005 and .2. Changed in issue 22 from clean CD0 .0165 / k .0566 / CLmin .15 (L/D 20.5 in
      cruise, 21.5 max) and flaps 20-50 CD0 .036/.055/.072/.090, CLmin .45/.55/.65/.75 (approach L/D
      9.0, thrust 10,757 lbf): every public polar of the class has 25-35 percent more drag. Roskam's
      landing-flap increment with e .70 (L/D about 5.7) brackets the choice from the other side; the
      choice sits at the two transport data points.
    reference: >-
      public-facts.md section 11 (Eurocontrol BADA 3 B703: CD0,CR .0142, CD2,CR .0627; BADA landing
      polars of 46 jet types, median L/D 7.4; 747 power approach, Heffley & Jewell NASA CR-2144, CL
      1.76, CD .263); section 4 (Roskam Part I Table 3.6); report Table 5
    output: {name: c_d0, unit: "1"}
    axes:
      - {ref: cl_drag, extrapolation: linear}
      - {ref: flap_five, extrapolation: clamp}
      - {ref: le_flap_position, extrapolation: clamp}
    data:
      - 
        - [0.0142, 0.0192]
        - [0.041, 0.044]
        - [0.066078, 0.069079]
        - [0.09148, 0.09448]
        - [0.115365, 0.118365]
      - 
        - [0.016708, 0.021708]
        - [0.03716, 0.04016]
        - [0.060098, 0.063099]
        - [0.08362, 0.08662]
        - [0.106125, 0.109125]
      - 
        - [0.024232, 0.029232]
        - [0.03844, 0.04144]
        - [0.059318, 0.062318]
        - [0.081, 0.084]
        - [0.102165, 0.105165]
      - 
        - [0.036772, 0.041772]
        - [0.04484, 0.04784]
        - [0.063739, 0.066739]
        - [0.08362, 0.08662]
        - [0.103485, 0.106485]
      - 
        - [0.054328, 0.059328]
        - [0.05636, 0.05936]
        - [0.073358, 0.076358]
        - [0.09148, 0.09448]
        - [0.110085, 0.113085]
      - 
        - [0.0769, 0.0819]
        - [0.073, 0.076]
        - [0.088178, 0.091178]
        - [0.10458, 0.10758]
        - [0.121965, 0.124965]
      - 
        - [0.112488, 0.109488]
        - [0.09676, 0.09776]
        - [0.108199, 0.111199]
        - [0.12292, 0.12592]
        - [0.139125, 0.142125]
      - 
        - [0.169092, 0.150092]
        - [0.13964, 0.12514]
        - [0.141419, 0.136418]
        - [0.151, 0.1495]
        - [0.163565, 0.164565]
      - 
        - [0.246712, 0.211712]
        - [0.20364, 0.16914]
        - [0.195839, 0.171339]
        - [0.19982, 0.18032]
        - [0.207285, 0.192785]
      - 
        - [0.345348, 0.294348]
        - [0.28876, 0.23426]
        - [0.271458, 0.226959]
        - [0.26988, 0.23038]
        - [0.272285, 0.237785]

  - id: dcd_mach
    kind: constant
    doc: >-
      Drag increment due to Mach number, dC_DM: negligible over the flight regime.
    source: {document: b720b-model-report, table: 5, text: This effect is negligible over the flight regime of interest}
    provenance: report
    value: 0.0
    unit: "1"

  - id: dcd_ground_effect_bar
    kind: table
    doc: >-
      Drag increment in ground effect at K = 1, dC_DGE-bar (the model multiplies it by K).
    source: {document: b720b-model-report, figure: 11}
    provenance: estimated
    basis: >-
      dCD_GE-bar = -0.1105 k(dF) CL^2, k the polar factor of cd_basic: 11 percent of the induced drag
      k CL^2 (28 percent of the flaps-50 polar's lift-dependent part k (CL - CLmin)^2 at CL 1.2), the
      fraction that reproduces the 747-100's -.0105 at K = 1, CL 1.2 (flaps 50: -.0105). Changed in issue 22 from the Wetmore-Turner estimate at the wing's 12 ft
      (1 - sigma = .317, -.030 at CL 1.2, more than the whole flaps-50 induced drag): the 747-100
      simulator data (-.010 to -.011) are measured on a transport with the same kind of flaps, and
      Wetmore-Turner's lifting line overstates the reduction for a flapped, swept wing.
    reference: >-
      public-facts.md section 11 (747-100 simulation data, Hanke & Nordwall 1970: drag change in
      ground effect about -.010 to -.011 at K = 1, CL 1.2); section 4 (Wetmore-Turner); report
      Figure 11 caption
    output: {name: dc_d_ge_bar, unit: "1"}
    axes:
      - {ref: cl_drag, extrapolation: linear}
      - {ref: flap_three, extrapolation: clamp}
    data:
      - [-0.0, -0.0, -0.0]
      - [-0.000277, -0.000287, -0.000292]
      - [-0.001108, -0.001149, -0.001167]
      - [-0.002494, -0.002585, -0.002625]
      - [-0.004433, -0.004596, -0.004667]
      - [-0.006927, -0.007181, -0.007292]
      - [-0.009975, -0.010341, -0.0105]
      - [-0.013577, -0.014075, -0.014292]
      - [-0.017733, -0.018384, -0.018667]
      - [-0.022444, -0.023267, -0.023625]

  - id: dcd_airbrake_flaps_up
    kind: table
    doc: >-
      Drag increment of either airbrake, flaps up (double for inboard and outboard at the same angle).
    source: {document: b720b-model-report, table: 13}
    provenance: report
    basis: >-
      Table 13 verbatim for 20, 40 and 60 deg. The 0 deg row (all zero) is added: a closed airbrake
      adds no drag, and without it the table would give .005 at 0 deg. The 40 deg / CL .8 value .0300
      breaks the column's trend (.0165 at CL .6, .0415 at 60 deg); it is kept as printed.
    output: {name: dc_d_ab, unit: "1"}
    axes:
      - {ref: airbrake_four, extrapolation: clamp}
      - {name: c_l, unit: "1", breakpoints: [0.0, 0.2, 0.4, 0.6, 0.8], extrapolation: clamp}
    data:
      - [0, 0, 0, 0, 0]
      - [.0050, .0055, .0060, .0070, .0082]
      - [.0116, .0131, .0144, .0165, .0300]
      - [.0200, .0220, .0245, .0310, .0415]

  - id: dcd_airbrake_flaps_down
    kind: table
    doc: >-
      Drag increment of either airbrake with flaps down (double for both at the same angle).
    source: {document: b720b-model-report, figure: 12}
    provenance: estimated
    basis: >-
      Table 13 at its highest lift coefficient (CL .8: .0082/.0300/.0415 at 20/40/60 deg) scaled to
      flaps 30 as .010/.024/.040, growing .5 percent per flap degree: the flaps-down wing carries more
      lift ahead of the spoilers.
    reference: report Table 13; public-facts.md section 4
    output: {name: dc_d_ab, unit: "1"}
    axes:
      - {ref: airbrake_four, extrapolation: clamp}
      - {ref: flap_down_three, extrapolation: clamp}
    data:
      - [0.0, 0.0, 0.0]
      - [0.01, 0.0105, 0.011]
      - [0.024, 0.0252, 0.0264]
      - [0.04, 0.042, 0.044]

  - id: dcd_gear
    kind: constant
    doc: "Drag increment of the extended landing gear, dC_DG."
    source: {document: b720b-model-report, table: 5, text: dC_DG = .0221 for the flight regime of interest}
    provenance: report
    value: .0221
    unit: "1"

  - id: dcd_sideslip
    kind: table
    doc: "Drag increment due to sideslip and rudder, dC_D_beta."
    source: {document: b720b-model-report, table: 14}
    provenance: report
    output: {name: dc_d_beta, unit: "1"}
    axes:
      - {ref: beta_nine, extrapolation: clamp}
      - {name: rudder, unit: deg, breakpoints: [0.0, 15.0, 25.0], extrapolation: clamp}
    data:
      - [.076, .09, .099]
      - [.041, .054, .0625]
      - [.017, .027, .036]
      - [.004, .011, .02]
      - [0, .004, .0125]
      - [.004, .008, .014]
      - [.018, .02, .023]
      - [.042, .04, .039]
      - [.076, .068, .062]

  - id: dcd_airbrake_flaps_up_both
    kind: buildup
    doc: Drag increment of the airbrakes on the flaps-up data (Table 13), each brake looked up only when it is out.
    source: {document: b720b-model-report, table: "5, 13"}
    provenance: report
    output: {name: dc_d_ab_up, unit: "1"}
    inputs: aero_condition
    terms:
      - factors: [{dcd_airbrake_flaps_up: {airbrake: airbrake_in4}}]
        when: ["airbrake_inboard > 0"]
      - factors: [{dcd_airbrake_flaps_up: {airbrake: airbrake_out4}}]
        when: ["airbrake_outboard > 0"]

  - id: dcd_airbrake_flaps_down_both
    kind: buildup
    doc: Drag increment of the airbrakes on the flaps-down data, each brake looked up only when it is out.
    source: {document: b720b-model-report, table: 5, figure: 12}
    provenance: report
    output: {name: dc_d_ab_down, unit: "1"}
    inputs: aero_condition
    terms:
      - factors: [{dcd_airbrake_flaps_down: {airbrake: airbrake_in4}}]
        when: ["airbrake_inboard > 0"]
      - factors: [{dcd_airbrake_flaps_down: {airbrake: airbrake_out4}}]
        when: ["airbrake_outboard > 0"]

  - id: drag_coefficient
    kind: buildup
    doc: >-
      Drag coefficient in stability axes, report Table 5: CD = CD_basic + dCD_M + K dCD_GE + dCD_AB
      + dCD_G G + dCD_beta, the airbrake data blended between flaps up and flaps down.
    source: {document: b720b-model-report, table: 5}
    provenance: report
    output: {name: c_d, unit: "1"}
    inputs: aero_condition
    terms:
      - [cd_basic]
      - [dcd_mach]
      - [k_ge, dcd_ground_effect_bar]
      - factors: [airbrake_flaps_up_weight, dcd_airbrake_flaps_up_both]
        when: ["w_down < 1"]
        when_any: ["airbrake_inboard > 0", "airbrake_outboard > 0"]
      - factors: [w_down, dcd_airbrake_flaps_down_both]
        when: ["w_down > 0"]
        when_any: ["airbrake_inboard > 0", "airbrake_outboard > 0"]
      - [gear, dcd_gear]
      - [{dcd_sideslip: {beta: beta_drag9, rudder: rudder_magnitude}}]
      # Zero at and below the lift data's end (16 deg, stall.yaml; StallTablesTest), so looked up only
      # past it: the same +0.0 there without the search (issue 27).
      - factors: [dcd_stall]
        when: ["alpha > 16"]
