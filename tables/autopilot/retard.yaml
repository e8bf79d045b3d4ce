concern: retard
doc: >-
  The scenario pilot's throttle retard for the landing (issue 24 item 3), not part of the 720B
  autopilot: the speed hold keeps the throttles until the retard height, then they close to idle
  at a rate that reaches idle at the contact. Additions beyond the report.
entries:
  - id: retard_height
    kind: constant
    doc: Main-gear height (radio altimeter) at which the pilot retards the throttles (default of pilot.retard.height_ft).
    source: {document: b720b-model-report, section: "APPROACH AND LANDING MODE DESCRIPTION"}
    provenance: estimated
    basis: >-
      Addition beyond the report: autolands retard at 30-50 ft of radio height with idle at the
      contact (public-facts.md section 12). Until issue 24 a scenario event at 50 ft of altitude
      (about 37 ft of gear height) chopped the throttles at once. Chosen by measurement on the
      tuning campaign (autoland.yaml, seed 720, 200 runs, landed/outside/crashed/left_model; the
      flare at 50 ft, h_F -15, no feed-forward): 30 ft 99/92/7/2 (50 landed past the box), 50 ft
      119/71/8/2 (28 past the box).
    reference: issue 24 item 3; scenario-pilot design value
    value: 50.0
    min: 0.0
    max: 500.0
    unit: ft

  - id: retard_sink_min
    kind: constant
    doc: Least sink rate the retard's time to the contact is figured from (time = height / sink).
    source: {document: b720b-model-report, section: "APPROACH AND LANDING MODE DESCRIPTION"}
    provenance: estimated
    basis: >-
      Addition beyond the report: an aircraft an updraft holds level at the retard height would
      otherwise give an unbounded time to the contact (throttles that never close).
    reference: issue 24 item 3; scenario-pilot design value
    value: 2.0
    min: 0.1
    max: 20.0
    unit: fps

  - id: retard_time_factor
    kind: constant
    doc: The retard's time to idle as a multiple of height / sink at the retard.
    source: {document: b720b-model-report, section: "APPROACH AND LANDING MODE DESCRIPTION"}
    provenance: estimated
    basis: >-
      Addition beyond the report: the flare slows the sink after the retard, so height / sink at
      the retard is shorter than the time to the contact; 1 takes the throttles to idle at the
      contact of a sink held constant. Thrust kept longer floats the flare: tuning campaign (seed
      720, 200 runs, retard at 50 ft, landed/outside/crashed/left_model): factor 2: 93/99/6/2, 1:
      119/71/8/2, 0.5: 128/64/6/2 (flare at 50 ft); at the final flare (80 ft, h_F -30) 1: 123/71/5/1,
      0.5: 140/56/3/1. The throttles reach idle about half-way from the retard to the contact.
    reference: issue 24 item 3; scenario-pilot design value
    value: 0.5
    min: 0.1
    max: 10.0
    unit: "1"
