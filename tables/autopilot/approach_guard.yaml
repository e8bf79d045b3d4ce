concern: approach_guard
doc: >-
  The approach's guards (issue 24 items 6 and 7), all additions beyond the report: the localizer
  capture path (a turn onto the course planned on the closure rate), the re-arm after a loss, the
  glide-slope capture from above and its pitch limiter, the go-around gates that end an approach
  that cannot land, and the wind-shear alert and escape. The report's autopilot has none of them;
  each value says what chose it.
entries:
  - id: loc_capture_bank
    kind: constant
    doc: Bank the localizer capture path is planned for (its turn radius, V^2 / (g tan phi)).
    source: {document: b720b-model-report, figure: 65}
    provenance: estimated
    basis: >-
      Addition beyond the report: the report's LOCALIZER captures at the threshold with no capture
      path. 20 deg, two thirds of the 30 deg localizer bank limit, so a wind or the roll-in's lag
      can be taken up by banking more. Measured (approach_captures campaign): 90 deg intercepts at
      8 and 15 nmi captured with at most 0.25 dot overshoot.
    reference: issue 24 item 6; tables/autopilot/autopilot.yaml bank_limit_localizer
    value: 20.0
    min: 5.0
    max: 30.0
    unit: deg
  - id: loc_capture_track_gain
    kind: constant
    doc: Bank command per degree of ground-track error from the capture path's track.
    source: {document: b720b-model-report, figure: 65}
    provenance: estimated
    basis: >-
      Addition beyond the report: 2 deg of bank per deg, so 10 deg of track error asks for the
      path's whole bank; the roll loop (10/5) follows a bank command in about 2 s, and the track
      follows the bank at about g tan(phi) / V (2 deg/s at 20 deg and 180 KEAS).
    reference: issue 24 item 6; design value
    value: 2.0
    min: 0.1
    max: 10.0
    unit: deg/deg
  - id: loc_capture_lead
    kind: constant
    doc: Time of the roll-in the capture point is advanced by (the closure flown while the bank builds).
    source: {document: b720b-model-report, figure: 65}
    provenance: estimated
    basis: >-
      Addition beyond the report: 4 s, the time the roll loop and the 3 deg/s-class roll rate take
      to reach the path's 20 deg of bank; the aircraft closes the beam at V sin(track) meanwhile.
    reference: issue 24 item 6; design value
    value: 4.0
    min: 0.0
    max: 20.0
    unit: s
  - id: loc_capture_handover_track
    kind: constant
    doc: Ground-track error to the course under which the capture hands over to localizer track.
    source: {document: b720b-model-report, figure: 65}
    provenance: estimated
    basis: >-
      Addition beyond the report: 10 deg. The report's track law (its gains unchanged) captured a
      45 deg intercept at 12 nmi with a 1 dot overshoot, and 60 deg at 8 nmi left the beam; handed
      10 deg or less of track error inside the capture threshold it settles without leaving it.
    reference: issue 24 item 6; the off-nominal matrix's intercept_45
    value: 10.0
    min: 1.0
    max: 45.0
    unit: deg
  - id: loc_reintercept_angle
    kind: constant
    doc: Track angle to the course the re-armed localizer flies back toward the beam after a loss.
    source: {document: b720b-model-report, figure: 65}
    provenance: estimated
    basis: >-
      Addition beyond the report (the report's fail-safe holds the heading, flying away): 30 deg,
      a standard intercept angle, and one the capture path turns out of inside the beam at 8 nmi.
    reference: issue 24 item 6; design value
    value: 30.0
    min: 5.0
    max: 90.0
    unit: deg
  - id: gs_limit_pitch_rate
    kind: constant
    doc: Rate the glide-slope pitch command may change at while the capture limiter holds it (GS MAN, GS AUTO from above).
    source: {document: b720b-model-report, section: "GLIDE SLOPE TRACK"}
    provenance: estimated
    basis: >-
      Addition beyond the report: 0.5 deg/s, a flight-path rate of 0.5 deg/s, or 0.09 g at 180 KEAS
      (V gamma-dot / g with V 320 ft/s), inside the +-0.1 g the issue asks for. Unlimited, GS MAN from
      above dived to -18.6 deg pitch, 110 ft/s sink.
    reference: issue 24 item 6
    value: 0.5
    min: 0.05
    max: 5.0
    unit: deg/s
  - id: gs_limit_pitch_down
    kind: constant
    doc: Largest nose-down change of the glide-slope pitch command from its engagement attitude while the capture limiter holds it.
    source: {document: b720b-model-report, section: "GLIDE SLOPE TRACK"}
    provenance: estimated
    basis: >-
      Addition beyond the report: 5 deg, the law's 3 deg descent preset (glideslope_capture_pitch_step)
      and 2 deg more, so a capture from above may fly a path a little steeper than the beam's and
      no more. Unlimited, GS MAN from above dived to -18.6 deg pitch, 110 ft/s sink.
    reference: issue 24 item 6; tables/autopilot/autopilot.yaml glideslope_capture_pitch_step
    value: 5.0
    min: 0.5
    max: 15.0
    unit: deg
  - id: gs_limit_sink_extra
    kind: constant
    doc: >-
      Sink beyond the glide path's (ground speed times tan 3 deg) the capture limiter allows at
      gs_limit_full_dots or more above the beam, in proportion to the deviation below it.
    source: {document: b720b-model-report, section: "GLIDE SLOPE TRACK"}
    provenance: estimated
    basis: >-
      Addition beyond the report: 15 ft/s, a path about 3.5 deg steeper than the beam at 140 KEAS,
      shrinking with the deviation so the beam is closed on an exponential and not crossed at
      speed. Measured (tools/approach_captures.py, 10 nmi out, flaps 50): on the beam (0.3 dot) in
      61, 84 and 133 s from 1, 2 and 3 dots above, each landing inside the criteria. 8 ft/s took
      390 s from 3 dots and reached the 1,000 ft gate at full scale (a go-around). With the pitch
      bounds alone (5 deg below the level attitude), flaps 30 to 50 at the capture took the sink to
      37-40 ft/s, the beam was crossed at that rate and the law's pull-up took the pitch to 10 deg
      with the stall warning on.
    reference: issue 24 item 6
    value: 15.0
    min: 0.0
    max: 40.0
    unit: fps
  - id: gs_limit_sink_gain
    kind: constant
    doc: Pitch-command floor per ft/s of sink beyond the limiter's allowed sink (above the beam, the floor is the attitude plus this times the excess).
    source: {document: b720b-model-report, section: "GLIDE SLOPE TRACK"}
    provenance: estimated
    basis: >-
      Addition beyond the report: 0.1 deg per ft/s. 0.3 (10 ft/s of excess sink raising the floor
      3 deg) cycled the sink between 10 and 38 ft/s with the 0.5 deg/s rate limit (2 dots above,
      GS AUTO, flaps 30 to 50 at the capture); 0.1 holds it (see gs_limit_sink_extra for the
      capture times it gives).
    reference: issue 24 item 6; design value
    value: 0.1
    min: 0.0
    max: 5.0
    unit: deg/fps
  - id: gs_limit_full_dots
    kind: constant
    doc: Glide-slope deviation from which the capture limiter allows its whole gs_limit_sink_extra.
    source: {document: b720b-model-report, section: "GLIDE SLOPE TRACK"}
    provenance: estimated
    basis: >-
      Addition beyond the report: 1 dot (0.35 deg; about 250 ft at 8 nmi): within it the allowed
      extra sink falls with the deviation, so the closure rate does too.
    reference: issue 24 item 6
    value: 1.0
    min: 0.1
    max: 2.0
    unit: "1"
  - id: gs_limit_pitch_up
    kind: constant
    doc: Largest nose-up change of the glide-slope pitch command from its engagement attitude while the capture limiter holds it.
    source: {document: b720b-model-report, section: "GLIDE SLOPE TRACK"}
    provenance: estimated
    basis: >-
      Addition beyond the report: 3 deg, a capture from below needs no more than the level
      attitude plus the glide path's change; the bound keeps a GS MAN engaged far below the beam
      from pitching up to the stall.
    reference: issue 24 item 6
    value: 3.0
    min: 0.5
    max: 15.0
    unit: deg
  - id: gs_limit_release
    kind: constant
    doc: Glide-slope deviation inside which the capture limiter lets go (the track law alone from then on).
    source: {document: b720b-model-report, section: "GLIDE SLOPE TRACK"}
    provenance: estimated
    basis: >-
      Addition beyond the report: 0.3 dot (0.1 deg): near the beam the track law's command is
      within the limiter's bounds, and the rate limit still applies until the two agree.
    reference: issue 24 item 6
    value: 0.3
    min: 0.05
    max: 2.0
    unit: "1"
  - id: gs_above_capture_max
    kind: constant
    doc: Glide-slope error above the path beyond which GS AUTO does not capture from above (a false lobe or the beam's edge).
    source: {document: b720b-model-report, section: "GLIDE SLOPE TRACK"}
    provenance: estimated
    basis: >-
      Addition beyond the report: 3 deg, a little more than four full scales (0.7 deg) above the
      path and well below the 6 deg first false lobe of a 3 deg glide slope (at twice its angle).
    reference: issue 24 item 6; ICAO Annex 10 Vol I (glide-path false lobes at multiples of the angle)
    value: 3.0
    min: 0.5
    max: 6.0
    unit: deg
  - id: approach_gate_height
    kind: constant
    doc: Radio height below which an approach that has not captured both beams, or loses one, goes around.
    source: {document: b720b-model-report, section: "APPROACH AND LANDING MODE DESCRIPTION"}
    provenance: estimated
    basis: >-
      Addition beyond the report: 1,000 ft, the stabilized-approach gate of airline practice
      (on the localizer and the glide path by 1,000 ft above the runway in instrument conditions).
    reference: issue 24 item 6; Flight Safety Foundation ALAR briefing note 7.1 (stabilized approach)
    value: 1000.0
    min: 100.0
    max: 3000.0
    unit: ft
  - id: approach_gate_floor_height
    kind: constant
    doc: Radio height below which no approach gate acts (the aircraft is landing, or on the ground).
    source: {document: b720b-model-report, section: "APPROACH AND LANDING MODE DESCRIPTION"}
    provenance: estimated
    basis: >-
      Addition beyond the report: 50 ft, the flare's and the retard's heights: below it a
      go-around is the pilot's (pilot.decision_height, a commanded one), and on the runway the
      gates must not ask for one.
    reference: issue 24 item 6; design value
    value: 50.0
    min: 0.0
    max: 500.0
    unit: ft
  - id: approach_deviation_gate_height
    kind: constant
    doc: Radio height below which an excess beam deviation makes the approach go around (down to approach_deviation_floor_height).
    source: {document: b720b-model-report, section: "APPROACH AND LANDING MODE DESCRIPTION"}
    provenance: estimated
    basis: >-
      Addition beyond the report: 1,000 ft, the instrument stabilized-approach gate: from it the
      approach is judged on its deviations.
    reference: issue 24 item 6; Flight Safety Foundation ALAR briefing note 7.1 (stabilized approach)
    value: 1000.0
    min: 50.0
    max: 3000.0
    unit: ft
  - id: approach_deviation_floor_height
    kind: constant
    doc: Radio height below which the deviation gate no longer applies (the decision height, the flare and the decrab own the landing).
    source: {document: b720b-model-report, section: "APPROACH AND LANDING MODE DESCRIPTION"}
    provenance: estimated
    basis: >-
      Addition beyond the report: 500 ft, the visual stabilized-approach gate. Below about 500 ft the
      glide-slope beam is so narrow (1 dot is 15-40 ft) that moderate turbulence's excursions
      reach full scale on approaches that land: with the window down to 200 ft and a 2 dot
      limit, moderate-turbulence seeds 2, 7 and 19 of the 20-seed sample went around at 240-280
      ft (seed 2 had landed inside the criteria); with 1.5 dots down to 100 ft, seeds 1, 2, 3, 7.
      Below 500 ft the pilot's decision-height rule (pilot.decision_height) judges the beams.
    reference: issue 24 item 6; Flight Safety Foundation ALAR briefing note 7.1
    value: 500.0
    min: 0.0
    max: 1000.0
    unit: ft
  - id: approach_localizer_deviation_max
    kind: constant
    doc: Localizer deviation between the deviation gate and its floor beyond which the approach goes around.
    source: {document: b720b-model-report, section: "APPROACH AND LANDING MODE DESCRIPTION"}
    provenance: estimated
    basis: >-
      Addition beyond the report: 1.0 dot (0.9 deg at the threshold's 1.82 deg full scale; about
      450 ft off the centreline at 500 ft of height), the stabilized-approach limit.
    reference: issue 24 item 6; Flight Safety Foundation ALAR briefing note 7.1 (one dot)
    value: 1.0
    min: 0.1
    max: 2.0
    unit: "1"
  - id: approach_glideslope_deviation_max
    kind: constant
    doc: Glide-slope deviation between the deviation gate and its floor at or beyond which the approach goes around.
    source: {document: b720b-model-report, section: "APPROACH AND LANDING MODE DESCRIPTION"}
    provenance: estimated
    basis: >-
      Addition beyond the report: 2 dots, the receiver's full scale (the needle on its stop, 120-230
      ft off the path at 500-1,000 ft). The stabilized-approach one dot, and 1.5 dots, sent
      approaches that landed around in moderate turbulence with the present glide-slope track law
      (1.5 dots: seeds 13, 16, 18 of the 20-seed sample at 500-1,000 ft, 1.5 dots below the path);
      the flare helper is re-tuning that law, after which the limit can come down.
    reference: issue 24 item 6; Flight Safety Foundation ALAR briefing note 7.1
    value: 2.0
    min: 0.1
    max: 2.0
    unit: "1"
  - id: shear_filter_time
    kind: constant
    doc: Time constant of the F-factor's low-pass (the rates it is made of are differences of sensed speeds).
    source: {document: b720b-model-report, section: "APPROACH AND LANDING MODE DESCRIPTION"}
    provenance: estimated
    basis: >-
      Addition beyond the report: 3 s. NASA's airborne wind-shear work judged the hazard by F
      averaged over 1 km (about 6 s at 140 KEAS); 3 s lets a first-order filter rise to 0.85 of a
      sustained F in 6 s and damps turbulence's fast gusts.
    reference: issue 24 item 7; NASA TM-100632 and the airborne wind-shear program (Bowles, NASA CP-10050, the F-factor)
    value: 3.0
    min: 0.1
    max: 20.0
    unit: s
  - id: shear_alert_f_factor
    kind: constant
    doc: F-factor (performance loss in g, tailwind-shear rate over g less the updraft over airspeed) above which the wind-shear alert starts.
    source: {document: b720b-model-report, section: "APPROACH AND LANDING MODE DESCRIPTION"}
    provenance: estimated
    basis: >-
      Addition beyond the report: 0.105, the F averaged over 1 km that the FAA's airborne
      wind-shear criteria call hazardous (a transport's excess thrust at approach is about 0.1-0.15
      of its weight), inside NASA's 0.1-0.13 band.
    reference: issue 24 item 7; FAA TSO-C117a / AC 25-12 (F-factor 0.105 over 1 km); Bowles, NASA CP-10050
    value: 0.105
    min: 0.01
    max: 0.5
    unit: "1"
  - id: shear_alert_sustain
    kind: constant
    doc: Time the filtered F-factor must stay above the alert level before the alert and the escape.
    source: {document: b720b-model-report, section: "APPROACH AND LANDING MODE DESCRIPTION"}
    provenance: estimated
    basis: >-
      Addition beyond the report: 2 s, with the 3 s filter about 1 km of shear at 140 KEAS before
      the escape, and a moderate-turbulence gust (F under 0.05 filtered) never lasts it.
    reference: issue 24 item 7; design value
    value: 2.0
    min: 0.0
    max: 20.0
    unit: s
  - id: shear_alert_ceiling_height
    kind: constant
    doc: Radio height above which the wind-shear alert does not start.
    source: {document: b720b-model-report, section: "APPROACH AND LANDING MODE DESCRIPTION"}
    provenance: estimated
    basis: >-
      Addition beyond the report: 1,500 ft, where reactive wind-shear warning systems work (below
      1,500 ft radio height on approach and take-off). With the alert up to 2,000 ft and the
      tailwind taken as ground speed less airspeed, 5 of 160 dispersed intercepts (approach_captures
      campaign, seed 9001) escaped at 1,840-1,910 ft from their intercept turns in a steady wind
      (the ground speed changes in the turn); the along-path inertial acceleration now used has no
      such term.
    reference: issue 24 item 7; FAA TSO-C117a (airborne wind-shear warning, below 1,500 ft)
    value: 1500.0
    min: 100.0
    max: 5000.0
    unit: ft
  - id: shear_alert_floor_height
    kind: constant
    doc: Radio height below which no shear escape starts (the aircraft is landing; the touchdown is judged).
    source: {document: b720b-model-report, section: "APPROACH AND LANDING MODE DESCRIPTION"}
    provenance: estimated
    basis: >-
      Addition beyond the report: 50 ft: below it a rotation to the escape attitude strikes the
      tail before it climbs; the alert is still logged.
    reference: issue 24 item 7; design value
    value: 50.0
    min: 0.0
    max: 500.0
    unit: ft
  - id: shear_escape_pitch
    kind: constant
    doc: Pitch attitude the wind-shear escape rotates to (limited by the stall-warning angle of attack).
    source: {document: b720b-model-report, section: "APPROACH AND LANDING MODE DESCRIPTION"}
    provenance: estimated
    basis: >-
      Addition beyond the report: 10 deg, the end of the report's pitch data
      (tables/aircraft/envelope.yaml); airline escapes rotate to 15 deg, limited by the stick
      shaker, and this one is also held below the stall-warning alpha less shear_escape_alpha_margin.
    reference: "issue 24 item 7; FAA AC 00-54 (pilot wind-shear guide, 15 deg to the stick shaker)"
    value: 10.0
    min: 0.0
    max: 17.0
    unit: deg
  - id: shear_escape_pitch_rate
    kind: constant
    doc: Rate the wind-shear escape rotates the pitch command at.
    source: {document: b720b-model-report, section: "APPROACH AND LANDING MODE DESCRIPTION"}
    provenance: estimated
    basis: >-
      Addition beyond the report: 2 deg/s (AC 00-54's smooth rotation at about 1.5-3 deg/s), twice
      the go-around's: the escape trades airspeed for height at once.
    reference: issue 24 item 7; FAA AC 00-54
    value: 2.0
    min: 0.1
    max: 5.0
    unit: deg/s
  - id: shear_escape_alpha_margin
    kind: constant
    doc: Margin below the stall-warning angle of attack at which the escape's pitch command is held.
    source: {document: b720b-model-report, section: "APPROACH AND LANDING MODE DESCRIPTION"}
    provenance: estimated
    basis: >-
      Addition beyond the report: 1 deg, twice the stall warning's 0.5 deg hysteresis, so a gust
      in the escape does not run the alpha into the shaker.
    reference: issue 24 item 7; tables/aero/stall.yaml stall_warning_alpha
    value: 1.0
    min: 0.0
    max: 5.0
    unit: deg
  - id: shear_escape_throttle
    kind: constant
    doc: Throttle the scenario pilot sets for the wind-shear escape.
    source: {document: b720b-model-report, section: "APPROACH AND LANDING MODE DESCRIPTION"}
    provenance: estimated
    basis: >-
      Addition beyond the report: full throttle (AC 00-54: maximum thrust), more than the
      go-around's 0.75; the shear takes the speed the extra thrust would have added.
    reference: issue 24 item 7; FAA AC 00-54
    value: 1.0
    min: 0.0
    max: 1.0
    unit: "1"
  - id: go_around_level_off_height
    kind: constant
    doc: Radio height at which the scenario pilot selects ALT HOLD after a go-around the autopilot's guards started.
    source: {document: b720b-model-report, section: "APPROACH AND LANDING MODE DESCRIPTION"}
    provenance: estimated
    basis: >-
      Addition beyond the report: 2,000 ft, a missed-approach altitude, above the 1,000 ft gate,
      so the aircraft levels in ALT HOLD (MANUAL + ALT HOLD, a Table 23 row) and does not climb on.
    reference: issue 24 item 6; design value
    value: 2000.0
    min: 100.0
    max: 10000.0
    unit: ft
  - id: panel_alerts_max
    kind: constant
    doc: How many of the approach guards' latest alerts the panel's ALERTS list shows (the run summary has them all).
    source: {document: b720b-model-report, section: "APPROACH AND LANDING MODE DESCRIPTION"}
    provenance: estimated
    basis: >-
      Addition beyond the report: 4, the lines the panel's ALERTS box holds beside its input
      alerts; a re-armed localizer that keeps losing the beam cannot grow the state without bound.
    reference: issue 24 item 6; docs/panel-protocol.md (alerts)
    value: 4.0
    min: 1.0
    max: 20.0
    unit: "1"
