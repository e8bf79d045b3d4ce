concern: landing_monitor
doc: >-
  The landing monitor (issue 24 item 6, an addition beyond the report): below the approach gates'
  500 ft and down to the commit height, an approach in glide-slope track or the flare under
  LOCALIZER track that is leaving what lands (the glide path by many feet, a sink, a bank, the
  centreline, the stall warning's angle of attack) goes around with its reason. Below the commit
  height the landing is committed: a go-around from there touches down anyway. The report's
  autopilot has none of it; each value says what chose it (the 20-seed turbulence_levels
  campaign, tuned on its moderate and severe seeds; the cost on the default campaign in
  docs/autoland.md).
entries:
  - id: landing_monitor_ceiling_height
    kind: constant
    doc: Radio height below which the landing monitor judges the approach.
    source: {document: b720b-model-report, section: "APPROACH AND LANDING MODE DESCRIPTION"}
    provenance: estimated
    basis: >-
      Addition beyond the report: 300 ft, below the approach gates' deviation window (1,000-500
      ft) with a margin for the gates' own floor. Measured on turbulence_levels (seed 24): of the
      severe runs that crashed or landed outside the criteria, every one whose glide path was
      lost was lost below 300 ft (the largest deviations above it, 93 ft at 300-500 ft, were on a
      run that landed inside).
    reference: issue 24 item 6; Flight Safety Foundation ALAR briefing note 7.1 (stabilized approach)
    value: 300.0
    min: 50.0
    max: 1000.0
    unit: ft
  - id: landing_commit_height
    kind: constant
    doc: Radio height below which the landing is committed (no monitor asks for a go-around).
    source: {document: b720b-model-report, section: "APPROACH AND LANDING MODE DESCRIPTION"}
    provenance: estimated
    basis: >-
      Addition beyond the report: 50 ft. Measured with tools/approach_captures.py (the capture
      set's commanded go-arounds, light turbulence): from 200, 100 and 50 ft the go-around loses
      49, 33 and 12 ft of gear height and climbs away; from 30 ft (17 ft of gear height when
      commanded) it touches down before the climb. From 50 ft a go-around that meets a 20 ft/s
      sink loses more; below it, it lands anyway.
    reference: issue 24 items 3, 6; docs/autoland.md "Captures, alerts and shear"
    value: 50.0
    min: 0.0
    max: 300.0
    unit: ft
  - id: landing_monitor_glidepath_floor_height
    kind: constant
    doc: Radio height below which the glide-path deviation is no longer judged (the flare owns the path).
    source: {document: b720b-model-report, section: "APPROACH AND LANDING MODE DESCRIPTION"}
    provenance: estimated
    basis: >-
      Addition beyond the report: 100 ft. Below it the beam is a few feet wide and the flare
      (at 60 ft) flies the radio height, not the beam.
    reference: issue 24 item 6; design value
    value: 100.0
    min: 0.0
    max: 300.0
    unit: ft
  - id: landing_monitor_glidepath_deviation
    kind: constant
    doc: Glide-path deviation (above or below, feet at the aircraft) beyond which the approach goes around.
    source: {document: b720b-model-report, section: "APPROACH AND LANDING MODE DESCRIPTION"}
    provenance: estimated
    basis: >-
      Addition beyond the report: 55 ft for 1 s, in feet rather than dots (at 300 ft 1 dot is
      40 ft, at 100 ft 14 ft). Measured on turbulence_levels seed 24 at 100-300 ft: the moderate
      runs deviate at most 42 ft; of the severe runs that crashed or landed long or short, 8
      deviate 51-70 ft. 50 ft for 0.5 s also sent 12 of the default campaign's (seed 720) runs that
      land inside around; 55 ft for 1 s sends 7 (and 8 of the 1,000 on seed 9001), 60 ft would
      miss 4 of the severe crashes and long landings.
    reference: issue 24 item 6; design value
    value: 55.0
    min: 10.0
    max: 200.0
    unit: ft
  - id: landing_monitor_sink
    kind: constant
    doc: Sink rate beyond which the approach goes around.
    source: {document: b720b-model-report, section: "APPROACH AND LANDING MODE DESCRIPTION"}
    provenance: estimated
    basis: >-
      Addition beyond the report: 26.5 ft/s (the glide path's 11-12 ft/s at 130 kt and 15 ft/s more).
      Measured on turbulence_levels seed 24 at 50-300 ft: moderate runs sink at most 22.3 ft/s;
      the severe runs that landed short or crashed 27.6-30.3 ft/s.
    reference: issue 24 item 6; design value
    value: 26.5
    min: 10.0
    max: 60.0
    unit: fps
  - id: landing_monitor_bank
    kind: constant
    doc: Bank beyond which the approach goes around.
    source: {document: b720b-model-report, section: "APPROACH AND LANDING MODE DESCRIPTION"}
    provenance: estimated
    basis: >-
      Addition beyond the report: 9.6 deg. At 50 ft a 9.6 deg bank is half-way to the nacelle's
      ground contact at the touchdown attitude, and the landing criterion is 5 deg. Measured on
      turbulence_levels seed 24 at 50-300 ft: moderate runs bank at most 7.1 deg; the severe runs
      that struck a nacelle or landed at the sink limit 10.2-16.1 deg.
    reference: issue 24 item 6; tables/ground/landing.yaml
    value: 9.6
    min: 2.0
    max: 30.0
    unit: deg
  - id: landing_monitor_lateral
    kind: constant
    doc: Lateral offset from the centreline (from the localizer's error and range) beyond which the approach goes around.
    source: {document: b720b-model-report, section: "APPROACH AND LANDING MODE DESCRIPTION"}
    provenance: estimated
    basis: >-
      Addition beyond the report: 40 ft, beyond the landing criterion's 27 ft. Measured on
      turbulence_levels seed 24 at 50-300 ft: moderate runs at most 26.7 ft off; severe runs that
      landed beyond 27 ft were 35-54 ft off. 30 ft sent 5 of the default campaign's (seed 720)
      runs that land inside around (the localizer brings 30 ft back by the flare); 40 ft none.
    reference: issue 24 item 6; tables/ground/landing.yaml
    value: 40.0
    min: 5.0
    max: 200.0
    unit: ft
  - id: landing_monitor_alpha_excess
    kind: constant
    doc: Angle of attack above the stall warning's beyond which the approach goes around.
    source: {document: b720b-model-report, section: "APPROACH AND LANDING MODE DESCRIPTION"}
    provenance: estimated
    basis: >-
      Addition beyond the report: 1 deg above the stall warning's angle. The pitch protection
      holds the command 1 deg below it (flare.yaml alpha_protection_margin); gusts carry the
      angle past it for a moment (severe runs that land inside reach 0.9 deg above it): beyond a
      degree the protection no longer holds it.
    reference: issue 24 items 2, 6; tables/aero/stall.yaml
    value: 1.0
    min: 0.0
    max: 5.0
    unit: deg
  - id: landing_monitor_persistence
    kind: constant
    doc: Time a limit must be exceeded before the monitor asks for the go-around.
    source: {document: b720b-model-report, section: "APPROACH AND LANDING MODE DESCRIPTION"}
    provenance: estimated
    basis: >-
      Addition beyond the report: 0.5 s, so one gust's peak does not decide; at 26 ft/s the
      aircraft loses 13 ft meanwhile.
    reference: issue 24 item 6; design value
    value: 0.5
    min: 0.0
    max: 5.0
    unit: s
  - id: landing_monitor_glidepath_persistence
    kind: constant
    doc: Time the glide-path deviation must exceed its limit before the monitor asks for the go-around.
    source: {document: b720b-model-report, section: "APPROACH AND LANDING MODE DESCRIPTION"}
    provenance: estimated
    basis: >-
      Addition beyond the report: 1 s, longer than the other limits' (a deviation in feet at a
      narrow beam swings with each gust). Chosen with the deviation limit (above).
    reference: issue 24 item 6; design value
    value: 1.0
    min: 0.0
    max: 5.0
    unit: s
  - id: landing_monitor_tailwind
    kind: constant
    doc: Tailwind (the ground speed less the true airspeed) beyond which the approach goes around.
    source: {document: b720b-model-report, section: "APPROACH AND LANDING MODE DESCRIPTION"}
    provenance: estimated
    basis: >-
      Addition beyond the report: the autoland's tailwind limit. Jet-transport autolands are
      certified to about 10 kt of tailwind at the surface (the default campaign's wind_limits);
      on the runway's log profile (wind.yaml, z0 .15 ft) 10 kt at 20 ft is 13.3 kt at 100 ft and
      15.5 kt at 300 ft, the monitor's window. 20 kt sensed leaves the turbulence's few knots
      above that; a crosswind reads as a little headwind (25 kt across at 130 kt: -2.4 kt), so
      the limit errs toward landing. Eighth session: approach_captures run 18 (24.6 kt of
      tailwind at 50 ft) floated 16.7 s to 3,963 ft and crashed at 12.0 ft/s.
    reference: issue 24 item 6 ("every approach that cannot land ends in a go-around with its reason")
    value: 20.0
    min: 0.0
    max: 100.0
    unit: kt
  - id: landing_monitor_tailwind_filter
    kind: constant
    doc: Time constant of the first-order low-pass the tailwind (ground speed less true airspeed) passes before the monitor judges it.
    source: {document: b720b-model-report, section: "APPROACH AND LANDING MODE DESCRIPTION"}
    provenance: estimated
    basis: >-
      Addition beyond the report (as the limit itself): the sensed difference carries the
      turbulence's along-wind gusts (severe W20 45 kt: sigma_u several knots near the ground,
      lasting seconds), so a 3 s persistence alone lets a gust on a modest tailwind trip the
      limit; 5 s, longer than the gusts' along-wind time scale near the ground (L_u / V, about 4 s
      at 300 ft), keeps the mean wind, which changes over tens of seconds on the descent through
      the monitor's window. Not tuned; measured before / after: turbulence_levels' severe level
      with a 10 kt tailwind (20 seeds) no tailwind go-around either way (runs.csv identical);
      approach_captures (160 runs) its 12 tailwind go-arounds kept (run 18: 30.3 / 31.2 kt
      sensed), 2 more (runs 70 and 76, about 16 kt of tailwind, which landed inside: the raw
      estimate's gusts below 20 kt had restarted the timer); the default campaign unchanged.
    reference: issue 24 item 6; design value
    value: 5.0
    min: 0.1
    max: 30.0
    unit: s
  - id: landing_monitor_tailwind_persistence
    kind: constant
    doc: Time the tailwind must exceed its limit before the monitor asks for the go-around.
    source: {document: b720b-model-report, section: "APPROACH AND LANDING MODE DESCRIPTION"}
    provenance: estimated
    basis: >-
      Addition beyond the report: 3 s, longer than the other limits' (a gust's along-wind part
      lasts seconds at the scale lengths near the ground, and a tailwind is not an immediate
      danger: it is the long float it brings).
    reference: issue 24 item 6; design value
    value: 3.0
    min: 0.0
    max: 20.0
    unit: s
