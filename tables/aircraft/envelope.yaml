concern: envelope
doc: >-
  Flight regime and configuration limits (report DEFINITION OF FLIGHT REGIME items a-n): where the
  data are valid. Leaving them is reported, not prevented. Thrust limits are in engine.yaml; gross
  weight and cg are fixed at the initial condition.
entries:
  - id: envelope_altitude_min
    kind: constant
    doc: "Model validity: altitude (lower limit)."
    source: {document: b720b-model-report, section: DEFINITION OF FLIGHT REGIME, text: item a}
    provenance: report
    value: 0.0
    unit: ft

  - id: envelope_altitude_max
    kind: constant
    doc: "Model validity: altitude (upper limit)."
    source: {document: b720b-model-report, section: DEFINITION OF FLIGHT REGIME, text: item a}
    provenance: report
    value: 20000.0
    unit: ft

  - id: envelope_mach_min
    kind: constant
    doc: "Model validity: Mach number (lower limit)."
    source: {document: b720b-model-report, section: DEFINITION OF FLIGHT REGIME, text: item b}
    provenance: report
    value: .1
    unit: "1"

  - id: envelope_mach_max
    kind: constant
    doc: "Model validity: Mach number (upper limit)."
    source: {document: b720b-model-report, section: DEFINITION OF FLIGHT REGIME, text: item b}
    provenance: report
    value: .4
    unit: "1"

  - id: envelope_alpha_min
    kind: constant
    doc: "Model validity: angle of attack (lower limit)."
    source: {document: b720b-model-report, section: DEFINITION OF FLIGHT REGIME, text: item d}
    provenance: report
    value: 0.0
    unit: deg

  - id: envelope_alpha_max
    kind: constant
    doc: "Model validity: angle of attack (upper limit)."
    source: {document: b720b-model-report, section: DEFINITION OF FLIGHT REGIME, text: item d}
    provenance: report
    value: 10.0
    unit: deg

  - id: envelope_beta_min
    kind: constant
    doc: "Model validity: sideslip (lower limit)."
    source: {document: b720b-model-report, section: DEFINITION OF FLIGHT REGIME, text: item e}
    provenance: report
    value: -15.0
    unit: deg
    basis: >-
      The extracted text prints '+10' where the typescript had a plus-minus sign: the range is
      symmetric.

  - id: envelope_beta_max
    kind: constant
    doc: "Model validity: sideslip (upper limit)."
    source: {document: b720b-model-report, section: DEFINITION OF FLIGHT REGIME, text: item e}
    provenance: report
    value: 15.0
    unit: deg
    basis: >-
      The extracted text prints '+10' where the typescript had a plus-minus sign: the range is
      symmetric.

  - id: envelope_aileron_min
    kind: constant
    doc: "Model validity: aileron (lower limit)."
    source: {document: b720b-model-report, section: DEFINITION OF FLIGHT REGIME, text: item f}
    provenance: report
    value: -10.0
    unit: deg
    basis: >-
      The extracted text prints '+10' where the typescript had a plus-minus sign: the range is
      symmetric.

  - id: envelope_aileron_max
    kind: constant
    doc: "Model validity: aileron (upper limit)."
    source: {document: b720b-model-report, section: DEFINITION OF FLIGHT REGIME, text: item f}
    provenance: report
    value: 10.0
    unit: deg
    basis: >-
      The extracted text prints '+10' where the typescript had a plus-minus sign: the range is
      symmetric.

  - id: envelope_speed_brake_min
    kind: constant
    doc: >-
      Model validity: speed brakes (also used as spoilers, limited per Figure 3) (lower limit).
    source: {document: b720b-model-report, section: DEFINITION OF FLIGHT REGIME, text: item g}
    provenance: report
    value: 0.0
    unit: deg

  - id: envelope_speed_brake_max
    kind: constant
    doc: >-
      Model validity: speed brakes (also used as spoilers, limited per Figure 3) (upper limit).
    source: {document: b720b-model-report, section: DEFINITION OF FLIGHT REGIME, text: item g}
    provenance: report
    value: 60.0
    unit: deg

  - id: envelope_rudder_min
    kind: constant
    doc: "Model validity: rudder (lower limit)."
    source: {document: b720b-model-report, section: DEFINITION OF FLIGHT REGIME, text: item h}
    provenance: report
    value: -10.0
    unit: deg
    basis: >-
      The extracted text prints '+10' where the typescript had a plus-minus sign: the range is
      symmetric.

  - id: envelope_rudder_max
    kind: constant
    doc: "Model validity: rudder (upper limit)."
    source: {document: b720b-model-report, section: DEFINITION OF FLIGHT REGIME, text: item h}
    provenance: report
    value: 10.0
    unit: deg
    basis: >-
      The extracted text prints '+10' where the typescript had a plus-minus sign: the range is
      symmetric.

  - id: envelope_elevator_min
    kind: constant
    doc: "Model validity: elevator (lower limit)."
    source: {document: b720b-model-report, section: DEFINITION OF FLIGHT REGIME, text: item i}
    provenance: report
    value: -10.0
    unit: deg
    basis: >-
      The extracted text prints '+10' where the typescript had a plus-minus sign: the range is
      symmetric.

  - id: envelope_elevator_max
    kind: constant
    doc: "Model validity: elevator (upper limit)."
    source: {document: b720b-model-report, section: DEFINITION OF FLIGHT REGIME, text: item i}
    provenance: report
    value: 10.0
    unit: deg
    basis: >-
      The extracted text prints '+10' where the typescript had a plus-minus sign: the range is
      symmetric.

  - id: envelope_stabilizer_min
    kind: constant
    doc: "Model validity: stabilizer (lower limit, most nose-up trim)."
    source: {document: b720b-model-report, section: DEFINITION OF FLIGHT REGIME, text: item j}
    provenance: erratum
    erratum:
      readings: ["flight-regime list: -1.5 to -13 deg", "control-system text: -13 to +1.5 deg travel"]
      chosen: envelope -13 to -1.5 deg; travel -13 to +1.5 deg (controls/elevator.yaml)
      why: >-
        The two statements describe different things: the list gives the range the aerodynamic data
        cover, the control text the mechanical travel. Both are kept; the envelope monitor warns beyond
        -1.5 deg while the stabilizer may still travel to +1.5 deg.
    value: -13.0
    unit: deg

  - id: envelope_stabilizer_max
    kind: constant
    doc: "Model validity: stabilizer (upper limit)."
    source: {document: b720b-model-report, section: DEFINITION OF FLIGHT REGIME, text: item j}
    provenance: report
    value: -1.5
    unit: deg

  - id: envelope_roll_min
    kind: constant
    doc: "Model validity: roll angle (lower limit)."
    source: {document: b720b-model-report, section: DEFINITION OF FLIGHT REGIME, text: item k}
    provenance: report
    value: -90.0
    unit: deg
    basis: >-
      The extracted text prints '+10' where the typescript had a plus-minus sign: the range is
      symmetric.

  - id: envelope_roll_max
    kind: constant
    doc: "Model validity: roll angle (upper limit)."
    source: {document: b720b-model-report, section: DEFINITION OF FLIGHT REGIME, text: item k}
    provenance: report
    value: 90.0
    unit: deg
    basis: >-
      The extracted text prints '+10' where the typescript had a plus-minus sign: the range is
      symmetric.

  - id: envelope_pitch_min
    kind: constant
    doc: "Model validity: pitch angle (lower limit)."
    source: {document: b720b-model-report, section: DEFINITION OF FLIGHT REGIME, text: item l}
    provenance: report
    value: -10.0
    unit: deg
    basis: >-
      The extracted text prints '+10' where the typescript had a plus-minus sign: the range is
      symmetric.

  - id: envelope_pitch_max
    kind: constant
    doc: "Model validity: pitch angle (upper limit)."
    source: {document: b720b-model-report, section: DEFINITION OF FLIGHT REGIME, text: item l}
    provenance: report
    value: 10.0
    unit: deg
    basis: >-
      The extracted text prints '+10' where the typescript had a plus-minus sign: the range is
      symmetric.

  - id: envelope_flap_min
    kind: constant
    doc: "Configuration: trailing-edge flaps (lower limit)."
    source: {document: b720b-model-report, section: DEFINITION OF FLIGHT REGIME, text: item T.E. flaps}
    provenance: report
    value: 0.0
    unit: deg

  - id: envelope_flap_max
    kind: constant
    doc: "Configuration: trailing-edge flaps (upper limit)."
    source: {document: b720b-model-report, section: DEFINITION OF FLIGHT REGIME, text: item T.E. flaps}
    provenance: report
    value: 50.0
    unit: deg

  - id: flap_rate
    kind: constant
    doc: Trailing-edge flap extension/retraction rate.
    source: {document: b720b-model-report, section: DEFINITION OF FLIGHT REGIME, text: Information on the rate of change from one configuration to another ... is currently not available}
    provenance: estimated
    basis: "707-family flaps take about 40 s from 0 to 50 deg: 1.25 deg/s."
    reference: typical first-generation jet transport flap times
    value: 1.25
    unit: deg/s

  - id: gear_transit_time
    kind: constant
    doc: >-
      Landing-gear extension/retraction time (drag and moment increments ramp over it).
    source: {document: b720b-model-report, section: DEFINITION OF FLIGHT REGIME, text: rate of change ... not available}
    provenance: estimated
    basis: About 10 s for a 707-family main gear cycle.
    reference: typical first-generation jet transport
    value: 10.0
    unit: s

  - id: airbrake_rate
    kind: constant
    doc: Speed-brake (symmetric spoiler) deflection rate.
    source: {document: b720b-model-report, section: DEFINITION OF FLIGHT REGIME, text: rate of change ... not available}
    provenance: estimated
    basis: "Hydraulic spoiler actuators: full 60 deg in about 2 s."
    reference: typical hydraulic spoiler actuator rates
    value: 30.0
    unit: deg/s

  - id: le_flap_transit_time
    kind: constant
    doc: Leading-edge flap extension/retraction time.
    source: {document: b720b-model-report, section: DEFINITION OF FLIGHT REGIME, text: "L.E. flaps: retracted or fully extended"}
    provenance: estimated
    basis: "Krueger flaps extend in a few seconds: 4 s."
    reference: typical hydraulic Krueger flap
    value: 4.0
    unit: s

  - id: actuator_time_constant
    kind: constant
    doc: >-
      Time constant of the proportional band with which flaps, gear, airbrakes and stabilizer approach
      their commands (they move at their rate limits otherwise).
    source: {document: b720b-model-report, section: DEFINITION OF FLIGHT REGIME, text: rate of change ... not available}
    provenance: estimated
    basis: >-
      0.1 s: short against every rate-limited transit, long against the 0.01 s step, so the actuator
      derivative stays continuous for RK4.
    reference: numerical choice
    value: 0.1
    unit: s

  - id: surface_stop_stiffness
    kind: constant
    doc: Stiffness of the mechanical stops of the free-floating elevator and aileron (surface acceleration per degree beyond the stop).
    source: {document: b720b-model-report, section: "LONGITUDINAL CONTROL SYSTEM", text: "elevator deflection limits are 23.5 deg up and 15 deg down"}
    provenance: estimated
    basis: 2,000 1/s^2 (a 45 rad/s stop mode) holds the surface within a few hundredths of a degree of its stop and stays well inside the RK4 stability limit at 100 Hz.
    reference: numerical choice
    value: 2000.0
    unit: 1/s2
  - id: surface_stop_damping
    kind: constant
    doc: Damping of the surface stops (per second).
    source: {document: b720b-model-report, section: "LONGITUDINAL CONTROL SYSTEM"}
    provenance: estimated
    basis: 60 1/s, about 0.7 of critical for the stop stiffness.
    reference: numerical choice
    value: 60.0
    unit: 1/s
