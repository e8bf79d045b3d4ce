concern: thrust_pitch
doc: >-
  The flare's thrust-pitch compensation (issue 24), an addition beyond the report, whose FLARE MODE
  has no thrust term: the engines sit below the cg (tables/aero/pitch.yaml dcm_thrust, 5.3 and 7.7
  ft), so the retard in the flare takes away a nose-up moment just as the flare asks for nose-up.
  The autopilot feeds the elevator the moment of the thrust change since the flare engaged, at the
  model's own dcm_thrust and elevator power (dcm_elevator), through the servo gearing (tables/controls/elevator.yaml elevator_per_servo)
  (runtime/autopilot/src/thrust_pitch.cc).
entries:
  - id: thrust_pitch_compensation_scale
    kind: constant
    doc: Fraction of the thrust change's pitching moment (since FLARE engaged) the elevator feed-forward cancels (0 off).
    source: {document: b720b-model-report, section: "FLARE MODE"}
    provenance: estimated
    basis: >-
      Addition beyond the report: autolands with an autothrottle retard carry an elevator term
      proportional to the thrust change (a standard autoland compensation; no source read for its
      gain). 1 cancels the moment the model's dcm_thrust gives for the thrust change (about 2,800
      lbf an engine from the approach to idle, 0.024 of C_m at 136 KEAS, 1.8 deg of elevator, 7 deg
      of servo, 1.2 deg of attitude error at the 6 deg/deg attitude gain). Chosen by measurement
      (docs/energy_tuning.md; landed inside / outside / crashed, seed 720 and 9001, 1,000 runs each):
      0 (off) 960 / 36 / 1 and 949 / 46 / 2, 0.5 952 / 45 / 0 and 956 / 39 / 2, 1.0 942 / 55 / 0 and
      946 / 49 / 2; at 1.0 the softer contacts (sink failures 26 -> 13, pitch 15 -> 0) cost more in
      the float (distance 23 -> 54, speed 17 -> 29); severe turbulence's crash goes at 0.5 and 1.0.
    reference: issue 24; design value
    value: 0.5
    min: 0.0
    max: 2.0
    unit: "1"

  - id: thrust_pitch_speed_min
    kind: constant
    doc: Least equivalent airspeed the compensation's moment coefficients are figured at.
    source: {document: b720b-model-report, table: 6, section: PITCHING MOMENT CHARACTERISTICS}
    provenance: estimated
    basis: >-
      The low end of dcm_thrust's and dcm_elevator's speed range (tables/aero/pitch.yaml, 60 KEAS);
      the coefficients grow as 1 / Ve^2 below it and the feed-forward would too. Its least value
      (30 kt, the domain's min) keeps the 1 / Ve^2 away from 0 kt, where it divides by zero: the
      generator refuses a smaller floor.
    reference: tables/aero/pitch.yaml dcm_thrust
    value: 60.0
    min: 30.0
    max: 200.0
    unit: kt

  - id: thrust_pitch_fade
    kind: constant
    doc: Time over which the compensation, on leaving FLARE with the pitch channel on (a go-around), ramps from its last value to 0.
    source: {document: b720b-model-report, section: "FLARE MODE"}
    provenance: estimated
    basis: >-
      Addition beyond the report (as the compensation itself): dropping it at once stepped the
      servo 2.5 deg in one output sample as the go-around from 30 ft started
      (scenarios/captures/go_around_30ft.yaml); a ramp over 2 s hands its nose-up to the go-around's
      own pitch loop, which rotates at 1 deg/s (autopilot.yaml go_around_pitch_rate). Not tuned;
      measured (tools/approach_captures.py --only go_around): height loss from 30 ft 9.39 -> 9.15
      ft, from 50 ft 13.00 -> 12.98 ft; the default campaign (seed 720, 1,000 runs) unchanged byte
      for byte (none of its runs leaves FLARE airborne; the rollout turns the autopilot off).
    reference: issue 24; design value
    value: 2.0
    min: 0.1
    max: 10.0
    unit: s
