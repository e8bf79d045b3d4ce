concern: glideslope_damper
doc: >-
  Glide-slope track's vertical-speed path (issue 24 item 2): an addition beyond the report, whose
  GLIDE SLOPE TRACK law is the beam deviation's straight and integrated gains only, so that a
  vertical gust acts on the pitch command only once it has become a beam error (in the default
  campaign's turbulence the sink at 100 ft was 12.4 +- 3.7 ft/s and the largest deviation below the
  1,000 ft gate 1.2 dots, p95 2.0). The rate at which the aircraft goes below the path, from the
  inertial vertical speed against the glide path's sink at the ground speed, is washed out and
  added to the pitch command times a gain (runtime/autopilot/src/glideslope_damper.cc).
entries:
  - id: glideslope_damper_gain
    kind: constant
    doc: Pitch command per ft/s of the blended rate at which the aircraft goes below the glide path (+ pitch up while sinking through it).
    source: {document: b720b-model-report, section: GLIDE SLOPE TRACK MODE, text: no rate term given}
    provenance: estimated
    basis: >-
      Addition beyond the report. With the straight gain K (deg/ft) the path loop is
      T s^2 + (1 + V Kv) s + V K = 0 (V the speed in ft/s, T the path's lag to the attitude, about
      1.5 s at approach, gains in rad): a rate gain Kv of a few tenths of a deg per ft/s damps it and
      resists a vertical gust at once. Chosen on the tuning campaign (autoland.yaml, seed 720, 300
      runs): see docs/autoland.md "Glide-slope gust rejection".
    reference: issue 24 item 2; design value
    value: 0.3
    min: 0.0
    max: 5.0
    unit: deg/fps

  - id: glideslope_damper_washout
    kind: constant
    doc: Time constant of the washout on the inertial rate below the path (only its faster part reaches the pitch command).
    source: {document: b720b-model-report, section: GLIDE SLOPE TRACK MODE, text: no rate term given}
    provenance: estimated
    basis: >-
      Addition beyond the report. Long against a gust (seconds), short against the approach: the
      estimate's bias (the beam's true angle against the nominal one it assumes, the ground speed's
      change with the wind) and the slow convergence back onto the beam pass through to the beam
      loop. Without it (a damper on the whole rate) the path loop's slow root fell to 0.05 rad/s, and a
      GS MAN approach started on the beam was still 1.06 dots low at the 150 ft decision height
      (tests/runtime/sim/error_models_test.cc kFlare) and went around.
    reference: issue 24 item 2; design value
    value: 5.0
    min: 0.1
    max: 100.0
    unit: s
