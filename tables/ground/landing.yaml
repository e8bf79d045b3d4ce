concern: landing
doc: >-
  How a run's landing is judged (summary outcome and touchdown.criteria): the touchdown box, the
  sink, bank, pitch and speed a landing must stay within to count as `landed`, the landing's
  load, side load, nose-gear-first contact, the outboard gear's distance from the centreline and
  the nacelles' and wingtips' clearance, and the structural limit beyond which a contact is a
  crash. Each criterion's first limit carries its probability (campaign summary
  criteria.requirement): `limit`, an event to be shown improbable (AC 120-28D practice: about
  1e-6; public-facts.md section 12), or `average`, a criterion to be met at 95 % (the touchdown
  box). The report gives none of these; each is the
  public criterion or the aircraft geometry it comes from, flagged as estimated where it is one.
entries:
  - id: touchdown_distance_min
    kind: constant
    doc: Nearest touchdown to the threshold inside the touchdown box (main-gear contact, along the runway).
    source: {document: b720b-model-report, section: "APPROACH AND LANDING MODE DESCRIPTION", text: "touchdown"}
    provenance: estimated
    basis: >-
      The autoland touchdown box of FAA AC 120-28D practice as the autoland issue states it
      (200-2,700 ft past the threshold, |lateral| <= 27 ft). The AC's own table was not found in a
      public copy (public-facts.md, AC 120-28D entry: NOT FOUND), so the numbers are the issue's.
    reference: FAA AC 120-28D (Criteria for Approval of Category III Weather Minima), touchdown dispersion; public-facts.md
    value: 200.0
    min: 0.0
    max: 10000.0
    unit: ft
    probability: {kind: average, outside_at_most: 0.05}
  - id: touchdown_distance_max
    kind: constant
    doc: Farthest touchdown from the threshold inside the touchdown box.
    source: {document: b720b-model-report, section: "APPROACH AND LANDING MODE DESCRIPTION", text: "touchdown"}
    provenance: estimated
    basis: See touchdown_distance_min.
    reference: FAA AC 120-28D touchdown dispersion (as stated in the autoland issue)
    value: 2700.0
    min: 0.0
    max: 10000.0
    unit: ft
  - id: touchdown_lateral_max
    kind: constant
    doc: Largest distance of the main-gear contact from the centreline inside the touchdown box (either side).
    source: {document: b720b-model-report, section: "APPROACH AND LANDING MODE DESCRIPTION", text: "touchdown"}
    provenance: estimated
    basis: See touchdown_distance_min (27 ft keeps the outer main wheels, 11 ft off the aircraft's centreline, about 37 ft inside the edge of a 150 ft runway).
    reference: FAA AC 120-28D touchdown dispersion (as stated in the autoland issue); tables/ground/gear.yaml main_gear_y
    value: 27.0
    min: 0.0
    max: 500.0
    unit: ft
    probability: {kind: average, outside_at_most: 0.05}
  - id: touchdown_sink_max
    kind: constant
    doc: Largest main-gear sink rate at touchdown that counts as a landing inside the criteria.
    source: {document: b720b-model-report, section: "APPROACH AND LANDING MODE DESCRIPTION", text: "touchdown"}
    provenance: estimated
    basis: >-
      10 ft/s, the limit descent velocity at the design landing weight a transport's landing gear
      is designed for (14 CFR 25.473(a)(2)); beyond it the gear's limit load is exceeded.
    reference: 14 CFR 25.473(a)(2) landing load conditions, limit descent velocity 10 fps
    value: 10.0
    min: 0.0
    max: 30.0
    unit: fps
    probability: {kind: limit, outside_at_most: 1.0e-6}
  - id: touchdown_sink_structural
    kind: constant
    doc: Main-gear sink rate at touchdown beyond which the contact is a crash (outcome crashed), whatever the struts then do.
    source: {document: b720b-model-report, section: "APPROACH AND LANDING MODE DESCRIPTION", text: "touchdown"}
    provenance: estimated
    basis: >-
      12 ft/s, the reserve-energy descent velocity the gear must absorb without collapsing (14 CFR
      25.723(b)); a faster contact is treated as breaking the gear even if the linear struts of
      tables/ground/gear.yaml do not bottom.
    reference: 14 CFR 25.723(b) shock absorption tests, reserve energy 12 fps
    value: 12.0
    min: 0.0
    max: 50.0
    unit: fps
  - id: touchdown_bank_max
    kind: constant
    doc: Largest bank at touchdown inside the criteria (either side).
    source: {document: b720b-model-report, section: "APPROACH AND LANDING MODE DESCRIPTION", text: "touchdown"}
    provenance: estimated
    basis: >-
      5 deg: with the struts extended the outboard nacelle (tables/ground/airframe.yaml, 5.3 ft
      above the runway, 44.9 ft out) touches at 6.7 deg of bank; 5 deg keeps a margin for the
      strut compression and roll rate of the contact.
    reference: tables/ground/airframe.yaml outboard_nacelle_z; tables/engine/installation.yaml outboard arm
    value: 5.0
    min: 0.0
    max: 30.0
    unit: deg
    probability: {kind: average, outside_at_most: 0.05}
  - id: touchdown_pitch_min
    kind: constant
    doc: Least pitch attitude at touchdown inside the criteria (below it the nose gear lands first).
    source: {document: b720b-model-report, section: "APPROACH AND LANDING MODE DESCRIPTION", text: "touchdown"}
    provenance: estimated
    basis: "0 deg: at a negative pitch the nose gear (60 ft ahead, tables/ground/gear.yaml) meets the runway first or together with the mains."
    reference: tables/ground/gear.yaml
    value: 0.0
    min: -10.0
    max: 20.0
    unit: deg
    probability: {kind: average, outside_at_most: 0.05}
  - id: touchdown_pitch_max
    kind: constant
    doc: Largest pitch attitude at touchdown inside the criteria.
    source: {document: b720b-model-report, section: "APPROACH AND LANDING MODE DESCRIPTION", text: "touchdown"}
    provenance: estimated
    basis: >-
      8 deg: the aft body (tables/ground/airframe.yaml, 42 ft behind the mains and 6.8 ft above
      their contact point) strikes at 9.2 deg with the struts extended; 8 deg keeps a margin.
    reference: tables/ground/airframe.yaml aft_body_x, aft_body_z; tables/ground/gear.yaml main_gear_x, main_gear_z
    value: 8.0
    min: 0.0
    max: 20.0
    unit: deg
  - id: touchdown_speed_min
    kind: constant
    doc: Least equivalent airspeed at touchdown inside the criteria.
    source: {document: b720b-model-report, section: "APPROACH AND LANDING MODE DESCRIPTION", text: "190 KIAS with flaps 50"}
    provenance: estimated
    basis: >-
      110 KEAS, about 1.05 of the flaps-50 stall speed at the 185,000 lb reference weight (the
      approach at 140 KEAS is flown near 1.3 Vs, so Vs is about 105 KEAS); slower is a landing at
      the stall.
    reference: scenarios/approach.yaml approach speed; design value
    value: 110.0
    min: 0.0
    max: 300.0
    unit: kt
    probability: {kind: average, outside_at_most: 0.05}
  - id: touchdown_speed_reference_weight
    kind: constant
    doc: >-
      Weight the touchdown speed limits are written for. At another weight both limits are
      multiplied by sqrt(weight / this): the stall speed, and with it the approach speed, go with
      the square root of the weight (same lift coefficient).
    source: {document: b720b-model-report, section: "APPROACH AND LANDING MODE DESCRIPTION", text: "190 KIAS with flaps 50"}
    provenance: estimated
    basis: >-
      The limits' basis weight (touchdown_speed_min's basis: 185,000 lb, mass.yaml's reference
      gross weight). A fixed 110 KEAS floor would call a 150,000 lb landing at 1.1 of its own
      stall speed (about 104 KEAS) a landing outside the criteria; the first campaign did.
    reference: scenarios/approach.yaml pilot.speeds_at_weight_lbf (the pilot's speeds scale the same way)
    value: 185000.0
    min: 1.0
    max: 1000000.0
    unit: lbf
  - id: glideslope_monitor_floor_height
    kind: constant
    doc: >-
      Campaign statistics (runs.csv max_glideslope_dots): the glide-slope deviation is watched
      from its capture down to this main-gear height. Below it the beam's angular deviation
      grows without meaning as the range to the antenna shrinks (a 3 ft error at 50 ft is most of
      a dot), and the flare takes over.
    source: {document: b720b-model-report, section: "APPROACH AND LANDING MODE DESCRIPTION", text: "glide slope"}
    provenance: estimated
    basis: >-
      The Category II decision height (100 ft), below which no crew monitors the glide slope's
      deviation for a go-around decision (pilot.decision_height in the scenarios).
    reference: public-facts.md section 5 (inner marker at the Category II decision height); tables/autopilot/ils.yaml inner_marker_distance
    value: 100.0
    min: 0.0
    max: 2000.0
    unit: ft
  - id: approach_monitor_top_height
    kind: constant
    doc: >-
      Campaign statistics (runs.csv max_lateral_deviation_ft, max_vertical_deviation_ft): the
      linear deviations from the beams are watched from this main-gear height down (the lateral
      to touchdown, the vertical to glideslope_monitor_floor_height). Above it the intercept and
      the capture are still settling and a deviation in feet far out says little.
    source: {document: b720b-model-report, section: "APPROACH AND LANDING MODE DESCRIPTION", text: "glide slope"}
    provenance: estimated
    basis: >-
      The 1,000 ft stabilised-approach gate of airline practice (on the beams, on speed, configured
      by 1,000 ft above the touchdown zone in instrument conditions), remembered, not in
      public-facts.md.
    reference: design value; docs/campaigns.md (the metrics' windows)
    value: 1000.0
    min: 0.0
    max: 5000.0
    unit: ft
  - id: touchdown_speed_max
    kind: constant
    doc: Largest equivalent airspeed at touchdown inside the criteria.
    source: {document: b720b-model-report, section: "APPROACH AND LANDING MODE DESCRIPTION", text: "190 KIAS with flaps 50"}
    provenance: estimated
    basis: "160 KEAS, 20 kt above the 140 KEAS approach speed: a faster touchdown has not flared and floats or bounces."
    reference: scenarios/approach.yaml approach speed; design value
    value: 160.0
    min: 0.0
    max: 300.0
    unit: kt
  - id: touchdown_load_factor_max
    kind: constant
    doc: >-
      Largest peak normal load factor of the landing (touchdown.peak_vertical_load_factor, over
      rollout.yaml's landing_load_window after contact) inside the criteria.
    source: {document: b720b-model-report, section: "APPROACH AND LANDING MODE DESCRIPTION", text: "touchdown"}
    provenance: estimated
    basis: >-
      2.5 g: an oleo gear is sized near 2-2.5 g at the 10 ft/s limit descent velocity of 14 CFR
      25.473(a)(2) (validation evidence gear_peak_load_10fps: this model's gear gives 1.97 g at 10
      ft/s and 175,000 lb); beyond 2.5 g the landing exceeds the gear's design load whatever the
      sink was.
    reference: 14 CFR 25.473(a)(2); tables/validation/evidence.yaml gear_peak_load_10fps; public-facts.md section 12
    value: 2.5
    min: 1.0
    max: 10.0
    unit: "1"
    probability: {kind: limit, outside_at_most: 1.0e-6}
  - id: touchdown_side_load_ratio_max
    kind: constant
    doc: >-
      Largest side-load ratio of the landing inside the criteria: the largest |lateral ground
      force| of the gear (body y, all legs) over the largest total normal load of the legs, both
      over rollout.yaml's landing_load_window after contact (a crabbed contact's tyre side force).
    source: {document: b720b-model-report, section: "APPROACH AND LANDING MODE DESCRIPTION", text: "touchdown"}
    provenance: estimated
    basis: >-
      0.7: 14 CFR 25.485's side-load condition as remembered (not in public-facts.md, to be
      checked): on each main gear a side load of 0.8 of its vertical reaction inward on one side
      and 0.6 outward on the other (the same direction in the airplane's axes), a total side
      load of (0.8 + 0.6) / 2 = 0.7 of the total vertical reaction. The condition's vertical
      reaction is half the level landing's largest, so holding a landing's ratio to 0.7 against
      its own largest vertical load is on the safe side of the rule.
    reference: 14 CFR 25.485 (side load conditions), remembered
    value: 0.7
    min: 0.0
    max: 1.0
    unit: "1"
    probability: {kind: limit, outside_at_most: 1.0e-6}
  - id: touchdown_nose_gear_first_max
    kind: constant
    doc: >-
      Nose gear first: the touchdown's nose_gear_first flag (1 when the nose gear touched before
      the mains, else 0) must not exceed this; 0, no nose-first contact inside the criteria.
    source: {document: b720b-model-report, section: "APPROACH AND LANDING MODE DESCRIPTION", text: "touchdown"}
    provenance: estimated
    basis: >-
      A nose-gear-first landing loads a leg not designed for the landing's impact and leads to
      wheelbarrowing; a limit event in autoland practice (public-facts.md section 12 lists the
      structural limits among the 1e-6 events).
    reference: public-facts.md section 12 (limit events); tables/ground/gear.yaml (the nose gear 60 ft ahead)
    value: 0.0
    min: 0.0
    max: 1.0
    unit: "1"
    probability: {kind: limit, outside_at_most: 1.0e-6}
  - id: outboard_gear_edge_margin
    kind: constant
    doc: >-
      How far inside the runway's edge the outboard main gear must stay: the criterion
      outboard_gear_from_centreline_ft is judged against the runway's half width minus this,
      from contact over rollout.yaml's landing_load_window.
    source: {document: b720b-model-report, section: "APPROACH AND LANDING MODE DESCRIPTION", text: "touchdown"}
    provenance: estimated
    basis: >-
      5 ft: AC 120-28D practice keeps the outboard main gear within about 70 ft of the centreline
      on a 150 ft runway at 1e-6 (public-facts.md section 12), 75 - 70 ft; the same margin on
      another width.
    reference: public-facts.md section 12 (a main gear beyond about 70 ft from the centreline); scenario runway width_ft
    value: 5.0
    min: 0.0
    max: 100.0
    unit: ft
    probability: {kind: limit, outside_at_most: 1.0e-6}
  - id: nacelle_clearance_min
    kind: constant
    doc: >-
      Least height of the lowest engine nacelle (airframe.yaml's four) above the runway, from
      contact over rollout.yaml's landing_load_window, inside the criteria (below 0 it has struck:
      a crash).
    source: {document: b720b-model-report, section: "APPROACH AND LANDING MODE DESCRIPTION", text: "touchdown"}
    provenance: estimated
    basis: >-
      1 ft: the nacelle's position is an estimate from recalled dimensions (airframe.yaml, no
      three-view), good to about a foot; 1 ft above the runway is the margin that makes "no strike"
      hold on the real airplane too. A nacelle strike is a limit event (public-facts.md section 12).
    reference: tables/ground/airframe.yaml outboard_nacelle_z, inboard_nacelle_z; public-facts.md section 12
    value: 1.0
    min: 0.0
    max: 20.0
    unit: ft
    probability: {kind: limit, outside_at_most: 1.0e-6}
  - id: wingtip_clearance_min
    kind: constant
    doc: >-
      Least height of the lower wingtip above the runway, from contact over rollout.yaml's
      landing_load_window, inside the criteria.
    source: {document: b720b-model-report, section: "APPROACH AND LANDING MODE DESCRIPTION", text: "touchdown"}
    provenance: estimated
    basis: >-
      1 ft, as nacelle_clearance_min: the wingtip's height is estimated from the span, sweep and
      dihedral (airframe.yaml), good to about a foot. A wingtip strike is a limit event
      (public-facts.md section 12).
    reference: tables/ground/airframe.yaml wingtip_z; public-facts.md section 12
    value: 1.0
    min: 0.0
    max: 20.0
    unit: ft
    probability: {kind: limit, outside_at_most: 1.0e-6}
  - id: sink_gate_high_height
    kind: constant
    doc: >-
      Campaign metric sink_100ft_fps: the main-gear sink rate as the main gear passes this height above the runway, going down (the first time).
    source: {document: b720b-model-report, section: "APPROACH AND LANDING MODE DESCRIPTION", text: "flare"}
    provenance: estimated
    basis: >-
      The heights a landing engineer reads a flare's sink at: 100 ft (the Category II decision
      height, glideslope_monitor_floor_height's basis), 50 ft (about where a flare of this
      aircraft engages and the crew retards, public-facts.md section 12) and 20 ft (the decrab
      height of the scenarios, pilot.decrab.height_ft); the runs.csv columns are named after them.
    reference: docs/campaigns.md (Run metrics)
    value: 100.0
    min: 0.0
    max: 1000.0
    unit: ft
  - id: sink_gate_middle_height
    kind: constant
    doc: >-
      Campaign metrics sink_50ft_fps, headwind_kt and crosswind_kt: the main-gear sink rate, and the mean wind's components along and across the runway, as the main gear passes this height, going down (the first time).
    source: {document: b720b-model-report, section: "APPROACH AND LANDING MODE DESCRIPTION", text: "flare"}
    provenance: estimated
    basis: >-
      The heights a landing engineer reads a flare's sink at: 100 ft (the Category II decision
      height, glideslope_monitor_floor_height's basis), 50 ft (about where a flare of this
      aircraft engages and the crew retards, public-facts.md section 12) and 20 ft (the decrab
      height of the scenarios, pilot.decrab.height_ft); the runs.csv columns are named after them.
    reference: docs/campaigns.md (Run metrics)
    value: 50.0
    min: 0.0
    max: 1000.0
    unit: ft
  - id: sink_gate_low_height
    kind: constant
    doc: >-
      Campaign metric sink_20ft_fps: the main-gear sink rate as the main gear passes this height, going down (the first time).
    source: {document: b720b-model-report, section: "APPROACH AND LANDING MODE DESCRIPTION", text: "flare"}
    provenance: estimated
    basis: >-
      The heights a landing engineer reads a flare's sink at: 100 ft (the Category II decision
      height, glideslope_monitor_floor_height's basis), 50 ft (about where a flare of this
      aircraft engages and the crew retards, public-facts.md section 12) and 20 ft (the decrab
      height of the scenarios, pilot.decrab.height_ft); the runs.csv columns are named after them.
    reference: docs/campaigns.md (Run metrics)
    value: 20.0
    min: 0.0
    max: 1000.0
    unit: ft
