concern: localizer_blend
doc: >-
  The localizer's complementary path (issue 24, the autoland's lateral half): an addition beyond
  the report, whose LOCALIZER law is the beam error's straight and integrated gains with the path
  damping, and whose flare holds the heading (autopilot.yaml flare_heading_gain) while the bank
  limit closes to the runway, so that a gust's drift in the flare went uncorrected (tuning runs
  186 and 261 of autoland.yaml, seed 720: 10-12 ft/s of cross-track speed after a 35 ft/s side
  gust at 30 ft, 41 and 72 ft off at the contact, the bank command at its 2.5 deg). The offset from
  the beam is blended with the inertial cross-track speed (runtime/autopilot/src/localizer_blend.cc);
  the localizer law takes the blend below its height, and in the flare the heading held moves to
  steer the track back onto the centreline with the rudder.
entries:
  - id: localizer_blend_time_constant
    kind: constant
    doc: Time constant of the complementary filter (critically damped, second order) between the beam's offset and the inertial cross-track speed.
    source: {document: b720b-model-report, section: LOCALIZER, text: no rate or inertial term given}
    provenance: estimated
    basis: >-
      Addition beyond the report. Slower than a gust's drift (seconds) so the inertial speed
      carries it, faster than the approach below 300 ft (about 20 s) so the beam still sets where
      the aircraft goes; a beam bend of 1,000 ft wavelength (4.7 s of flight at 125 kt) is then attenuated 3.4:1, one of 2,000 ft 1.8:1 (the beam's path to the estimate, (2 tau s + 1) / (tau s + 1)^2).
    reference: issue 24; design value
    value: 5.0
    min: 0.5
    max: 100.0
    unit: s

  - id: localizer_blend_top_height
    kind: constant
    doc: Main-gear height above which the localizer law takes the beam's error alone (the blend fades in below it).
    source: {document: b720b-model-report, section: LOCALIZER, text: no rate or inertial term given}
    provenance: estimated
    basis: "Addition beyond the report: the last 300 ft (about 20 s), where the brief of issue 24 asks for gust rejection; above it the report's law as it was. Measured in the lateral session (tuning campaign, autoland.yaml seed 720, 300 runs): with the top and bottom heights 0 (the law without the blend) 2 lateral failures, lateral sd 8.9 ft, 260 inside, the same as at 300 ft; certification.yaml (300 runs, beam bends and receiver noise) 13 lateral failures with and without. No measured gain yet (docs/autoland.md 'Align and rollout'); 0 turns the law's part off."
    reference: issue 24; design value
    value: 300.0
    min: 0.0
    max: 2000.0
    unit: ft

  - id: localizer_blend_bottom_height
    kind: constant
    doc: Main-gear height below which the localizer law takes the blend alone.
    source: {document: b720b-model-report, section: LOCALIZER, text: no rate or inertial term given}
    provenance: estimated
    basis: "Addition beyond the report: 100 ft below the top, so the change is spread over about 7 s."
    reference: issue 24; design value
    value: 200.0
    min: 0.0
    max: 2000.0
    unit: ft

  - id: localizer_blend_convergence
    kind: constant
    doc: Time over which the flare's rudder path asks the offset from the centreline to be flown off (the cross-track speed wanted is the offset over it).
    source: {document: b720b-model-report, section: LOCALIZER, text: no rate or inertial term given}
    provenance: estimated
    basis: "Addition beyond the report: about half the flare's 8-15 s to the contact, so an offset at the flare's start is mostly gone at the contact."
    reference: issue 24; design value
    value: 5.0
    min: 0.5
    max: 100.0
    unit: s

  - id: localizer_blend_rudder_track_gain
    kind: constant
    doc: Heading held per degree of track wanted (the flare's rudder path; the track follows the heading through the side force).
    source: {document: b720b-model-report, section: LOCALIZER, text: no rate or inertial term given}
    provenance: estimated
    basis: "Addition beyond the report: 1, the heading moved by the track's error from the track wanted."
    reference: issue 24; design value
    value: 1.0
    min: 0.0
    max: 10.0
    unit: "1"

  - id: localizer_blend_heading_limit
    kind: constant
    doc: Largest move of the flare's heading hold from the flare-entry heading by the rudder path.
    source: {document: b720b-model-report, section: LOCALIZER, text: no rate or inertial term given}
    provenance: estimated
    basis: "Addition beyond the report: 3 deg, 11 ft/s of cross-track speed at 125 kt, the drift of the worst tuning runs. Measured on the tuning campaign (autoland.yaml, seed 720, 300 runs, the flare's roll loop the align's): 0 (no rudder path) 4 lateral failures, lateral at contact sd 9.4 ft, 4 nacelle clearances below 1 ft; 3 (with 1 deg/s) 2, 8.9 ft, 8; 6 (with 3 deg/s) 2, 8.8 ft, 8. The track follows the heading only through the side force (a 3 deg slip turns it about 1 deg in 4 s at 125 kt), so the bank does most of it; kept at 3, the smaller slip."
    reference: issue 24; design value
    value: 3.0
    min: 0.0
    max: 10.0
    unit: deg

  - id: localizer_blend_heading_rate
    kind: constant
    doc: Rate at which the flare's heading-hold offset moves toward the rudder path's.
    source: {document: b720b-model-report, section: LOCALIZER, text: no rate or inertial term given}
    provenance: estimated
    basis: "Addition beyond the report: 1 deg/s, the whole 3 deg in 3 s, slow against the yaw channel's heading loop (no step of the rudder at the flare's start)."
    reference: issue 24; design value
    value: 1.0
    min: 0.0
    max: 10.0
    unit: degps
