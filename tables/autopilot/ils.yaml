concern: ils
doc: >-
  ILS geometry and receiver limits. The runway itself (threshold position, heading, length,
  elevation) is given by each scenario; these are the facility's standard placement and signal
  widths (public-facts.md section 5).
entries:
  - id: glideslope_angle
    kind: constant
    doc: Glide-slope angle.
    source: {document: b720b-model-report, section: "APPROACH AND LANDING MODE DESCRIPTION", figure: 68}
    provenance: estimated
    basis: The normal ILS glide slope (AIM 1-1-9); the report's Figure 68 (typical approach) is lost.
    reference: public-facts.md section 5 (AIM 1-1-9, glide slope normally 3 deg)
    value: 3.0
    min: 2.0
    max: 4.0
    unit: deg
  - id: glideslope_antenna_past_threshold
    kind: constant
    doc: Distance of the glide-slope antenna down the runway from the threshold (the touchdown-zone aim point).
    source: {document: b720b-model-report, figure: 68}
    provenance: estimated
    basis: Middle of the AIM's 750-1,250 ft range; with 3 deg it gives a 52 ft threshold crossing height (the FAA figure quotes 55 +/- 5 ft).
    reference: public-facts.md section 5 (AIM 1-1-9 antenna placement; FAA ILS figure threshold crossing height)
    value: 1000.0
    unit: ft
  - id: glideslope_full_scale
    kind: constant
    doc: Glide-slope deviation at full-scale (two-dot) receiver output.
    source: {document: b720b-model-report, figure: 68}
    provenance: estimated
    basis: Beam 1.4 deg wide, full scale +/-0.7 deg (0.35 deg per dot).
    reference: public-facts.md section 5 (AIM 1-1-9; Deppe)
    value: 0.7
    unit: deg
  - id: localizer_beyond_far_end
    kind: constant
    doc: Distance of the localizer antenna beyond the far end of the runway.
    source: {document: b720b-model-report, figure: 68}
    provenance: estimated
    basis: Typical 1,000 ft beyond the stop end.
    reference: public-facts.md section 5 (localizer at the far end)
    value: 1000.0
    unit: ft
  - id: localizer_width_at_threshold
    kind: constant
    doc: Full-scale fly-left to full-scale fly-right width of the localizer course at the threshold.
    source: {document: b720b-model-report, figure: 68}
    provenance: estimated
    basis: 700 ft at the threshold (FAA); the angular full scale follows from the runway length and the antenna position.
    reference: public-facts.md section 5 (FAA ILS figure; ICAO Annex 10 0.155 DDM at 105 m)
    value: 700.0
    unit: ft
  - id: outer_marker_distance
    kind: constant
    doc: Outer marker distance from the threshold.
    source: {document: b720b-model-report, section: "APPROACH AND LANDING MODE DESCRIPTION", text: "outer marker (altitude approximately 1500 feet)"}
    provenance: estimated
    basis: 5 nmi, inside the AIM's 4-7 mile range; on a 3 deg path the aircraft crosses it near 1,650 ft, the report's 'approximately 1500 feet'.
    reference: public-facts.md section 5 (AIM TBL 1-1-3)
    value: 30380.0
    unit: ft
  - id: middle_marker_distance
    kind: constant
    doc: Middle marker distance from the threshold.
    source: {document: b720b-model-report, figure: 68}
    provenance: estimated
    basis: About 3,500 ft (AIM), where the 3 deg path is about 200 ft above the touchdown zone.
    reference: public-facts.md section 5 (AIM 1-1-9)
    value: 3500.0
    unit: ft
  - id: inner_marker_distance
    kind: constant
    doc: Inner marker distance from the threshold (flare initiation, report FLARE MODE).
    source: {document: b720b-model-report, section: "FLARE MODE", text: "upon crossing the inner marker"}
    provenance: estimated
    basis: "At the Category II decision height of 100 ft on the 3 deg path from the 1,000 ft aim point, about 900 ft before the threshold; 1,000 ft is the usual siting."
    reference: "public-facts.md section 5 (AIM 1-1-9: inner marker at the Cat II decision height)"
    value: 1000.0
    unit: ft
  - id: receiver_full_scale_dots
    kind: constant
    doc: Receiver output at full-scale deviation (the indicator's dots); outputs are clipped there.
    source: {document: b720b-model-report, figure: 68}
    provenance: estimated
    basis: Two dots each side of centre on ILS indicators; the localizer and glide-slope full scales above are given at two dots.
    reference: public-facts.md section 5 (+/-2 dots = +/-700 ft at the threshold; 0.35 deg per dot on the glide slope)
    value: 2.0
    unit: "1"
