concern: domain
doc: >-
  Where the model stops making physical sense for this aircraft, far outside the data's validity
  (envelope.yaml, which only warns): a run whose airborne state leaves these bounds ends with
  outcome left_model, naming the variable and the time. None is the report's; each is a bound no
  flyable 720B state reaches, so that a runaway input (a 10,000 deg elevator step) or a loop ends
  the run instead of flying on to meaningless numbers.
entries:
  - id: domain_alpha_min
    kind: constant
    doc: Least angle of attack the model may reach in flight.
    source: {document: b720b-model-report, section: DEFINITION OF FLIGHT REGIME, text: "item c (alpha 0 to 10 deg)"}
    provenance: estimated
    basis: -20 deg, twice the negative-stall angle of a swept transport wing (about -10 deg); the lift data end at -4 deg.
    reference: tables/aero/lift.yaml (alpha axis); design bound
    value: -20.0
    unit: deg
  - id: domain_alpha_max
    kind: constant
    doc: Largest angle of attack the model may reach in flight.
    source: {document: b720b-model-report, section: DEFINITION OF FLIGHT REGIME, text: "item c (alpha 0 to 10 deg)"}
    provenance: estimated
    basis: 30 deg, about twice the 720B's stalling angle (lift data end at 16 deg); beyond it the aircraft is in a deep stall no model term describes.
    reference: tables/aero/lift.yaml (alpha axis); design bound
    value: 30.0
    unit: deg
  - id: domain_beta_max
    kind: constant
    doc: Largest sideslip (either side) the model may reach in flight.
    source: {document: b720b-model-report, section: DEFINITION OF FLIGHT REGIME, text: "item d (beta -15 to +15 deg)"}
    provenance: estimated
    basis: 30 deg, twice the report's +-15 deg sideslip range; the fin stalls well before.
    reference: tables/aircraft/envelope.yaml envelope_beta_max; design bound
    value: 30.0
    unit: deg
  - id: domain_airspeed_min
    kind: constant
    doc: Least true airspeed the model may reach in flight (the ground roll has its own floor, rollout.yaml).
    source: {document: b720b-model-report, section: DEFINITION OF FLIGHT REGIME, text: "item b (Mach .1 to .4)"}
    provenance: estimated
    basis: "40 kt, under 0.4 of the flaps-50 stall speed: an airborne 720B this slow is falling, not flying, and the air-relative states head for their singularity at zero airspeed. Not higher: a drop test of the gear starts at 60 kt (tests/runtime/sim/rollout_test.cc)."
    reference: tables/aircraft/envelope.yaml envelope_mach_min (Mach 0.1 is 66 kt at sea level); design bound
    value: 40.0
    unit: kt
  - id: domain_airspeed_max
    kind: constant
    doc: Largest true airspeed the model may reach in flight.
    source: {document: b720b-model-report, section: DEFINITION OF FLIGHT REGIME, text: "item b (Mach .1 to .4)"}
    provenance: estimated
    basis: 500 kt, above the 720B's dive speed (about Mach 0.95 at altitude, 420 KEAS); nothing in the data is valid near it.
    reference: design bound
    value: 500.0
    unit: kt
  - id: domain_load_factor_min
    kind: constant
    doc: Least normal load factor the model may reach in flight (no gear in contact).
    source: {document: b720b-model-report, section: DEFINITION OF FLIGHT REGIME}
    provenance: estimated
    basis: -2, beyond the transport category's -1 g limit manoeuvring load (14 CFR 25.337(c)) with the 1.5 ultimate factor (-1.5).
    reference: 14 CFR 25.337(c), 25.303
    value: -2.0
    unit: "1"
  - id: domain_load_factor_max
    kind: constant
    doc: Largest normal load factor the model may reach in flight (no gear in contact).
    source: {document: b720b-model-report, section: DEFINITION OF FLIGHT REGIME}
    provenance: estimated
    basis: "4, beyond the 2.5 g limit manoeuvring load (14 CFR 25.337(b)) times the 1.5 ultimate factor (3.75): the airframe would have failed."
    reference: 14 CFR 25.337(b), 25.303
    value: 4.0
    unit: "1"
  - id: domain_bank_max
    kind: constant
    doc: Largest bank (either side) the model may reach in flight.
    source: {document: b720b-model-report, section: DEFINITION OF FLIGHT REGIME}
    provenance: estimated
    basis: 90 deg; a transport on its side is out of every regime the report models (the autopilot limits bank to 35 deg).
    reference: tables/autopilot/autopilot.yaml bank_limit_attitude; design bound
    value: 90.0
    unit: deg
  - id: domain_pitch_max
    kind: constant
    doc: Largest pitch attitude (either sign) the model may reach in flight.
    source: {document: b720b-model-report, section: DEFINITION OF FLIGHT REGIME}
    provenance: estimated
    basis: 60 deg; the autopilot limits pitch to 17 deg and the go-around uses 7 deg. Past it the Euler angles head for their singularity at 90 deg.
    reference: tables/autopilot/autopilot.yaml pitch_limit; design bound
    value: 60.0
    unit: deg
  - id: domain_load_check_interval
    kind: constant
    doc: How often the load factor is checked against its bounds when nothing else has computed it (the check needs a full evaluation of the model).
    source: {document: b720b-model-report, section: DEFINITION OF FLIGHT REGIME}
    provenance: estimated
    basis: "0.5 s: a runaway that breaks the load-factor bound does it over seconds (a 10,000 deg elevator step reaches n_z = -2 at 5.4 s), and the attitude and angle-of-attack bounds are checked every step. At 0.1 s the extra evaluation cost 2.4 % of a calm approach's instructions per step."
    reference: docs/performance.md; design value
    value: 0.5
    unit: s
