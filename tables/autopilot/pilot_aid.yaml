concern: pilot_aid
doc: >-
  The scenario pilot's speed aid: the report's autopilot has no autothrottle and its pilot flies the
  throttles. This proportional-integral speed hold stands in for that pilot so scripted approaches
  hold their speeds. It is labelled as the pilot in every output and is not part of the 720B autopilot.
entries:
  - id: speed_hold_gain
    kind: constant
    doc: Throttle per knot of equivalent-airspeed error.
    source: {document: b720b-model-report, section: "APPROACH AND LANDING MODE DESCRIPTION", text: "descent and engine throttling back"}
    provenance: estimated
    basis: A 10 kt error asks for 0.2 throttle (about 2,500 lbf per engine at low altitude), about what a pilot moves for such an error.
    reference: scenario-pilot design value
    value: 0.02
    min: 0.0
    max: 0.2
    unit: 1/kt
  - id: speed_hold_integral_gain
    kind: constant
    doc: Throttle per knot-second of equivalent-airspeed error.
    source: {document: b720b-model-report, section: "APPROACH AND LANDING MODE DESCRIPTION"}
    provenance: estimated
    basis: Removes the steady error in about 20 s, slower than the engines' 1-3 s spool lag.
    reference: scenario-pilot design value
    value: 0.001
    min: 0.0
    max: 0.05
    unit: 1/kt
  - id: speed_hold_rate_gain
    kind: constant
    doc: Throttle per knot/s of equivalent-airspeed rate (anticipation).
    source: {document: b720b-model-report, section: "APPROACH AND LANDING MODE DESCRIPTION"}
    provenance: estimated
    basis: Damps the speed loop against the phugoid; a pilot leads a speed change by the trend.
    reference: scenario-pilot design value
    value: 0.05
    min: 0.0
    max: 1.0
    unit: 1/kt
  - id: throttle_rate_limit
    kind: constant
    doc: Fastest the scenario pilot moves the throttles.
    source: {document: b720b-model-report, section: "APPROACH AND LANDING MODE DESCRIPTION"}
    provenance: estimated
    basis: Idle to take-off in about 4 s.
    reference: scenario-pilot design value
    value: 0.25
    unit: 1/s
