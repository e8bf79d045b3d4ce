concern: sensor_errors
doc: >-
  Error models of the approach sensors the autopilot and the scenario pilot read: the radio
  altimeter (bias, scale error, correlated noise), the ILS receiver (localizer and glide-slope
  bias and correlated noise) and the beam bends of the ground installation (a spatial noise
  along the approach path). Every amplitude is a scenario key (sensors:, environment.ils.beam_bends)
  with default zero, so a scenario that names none flies the exact signals; these entries are
  the fixed parts of the models: correlation times and lengths when the scenario does not give
  them, the receiver's current scale, and the extent of the beam-bend grid. None of this is in
  the 720B report (runtime/ils/src/sensor_errors.cc does the arithmetic; docs/environment.md
  "Sensor errors").
entries:
  - id: radio_altimeter_noise_correlation
    kind: constant
    doc: >-
      Correlation time of the radio altimeter's noise (a first-order Gauss-Markov process, the
      noise's autocorrelation exp(-|dt|/T)), when the scenario gives no noise_correlation_s.
    source: {document: "b720 sensor error model", text: "sensors.radio_altimeter.noise_correlation_s default"}
    provenance: estimated
    basis: >-
      0.1 s, a bandwidth of about 1.6 Hz (1/(2 pi T)): the output smoothing of an FM-CW
      radio altimeter's height tracker, slower than the 100 Hz step and faster than the flare's
      10 s time constant, so the noise reaches the flare law as noise, not as a bias. An
      engineering estimate; no figure for the 720B's altimeter was found.
    reference: public-facts.md section 12 (flare engaged on radio height with a few feet of scatter)
    value: 0.1
    unit: s
    min: 0.01
    max: 100.0

  - id: ils_receiver_noise_correlation
    kind: constant
    doc: >-
      Correlation time of the ILS receiver's noise on each deviation output (first-order
      Gauss-Markov), when the scenario gives no noise_correlation_s.
    source: {document: "b720 sensor error model", text: "sensors.ils_receiver.noise_correlation_s default"}
    provenance: estimated
    basis: >-
      0.5 s: the deviation outputs of an airborne ILS receiver are filtered to a bandwidth near
      0.3 Hz (1/(2 pi T)), below the 90/150 Hz tones and above the autopilot's beam loops. An
      engineering estimate, not verified against an ARINC 710 or a receiver specification.
    reference: public-facts.md section 5 (receiver outputs in dots)
    value: 0.5
    unit: s
    min: 0.01
    max: 100.0

  - id: ils_receiver_full_scale
    kind: constant
    doc: >-
      Receiver current at full-scale deflection (receiver_full_scale_dots, two dots), the unit of
      the scenario's ILS biases, noises and beam bends: 75 uA a dot.
    source: {document: "ICAO Annex 10 Vol I", section: "3.1.3.7 / 3.1.5.6", text: "full-scale deflection 150 microamperes"}
    provenance: estimated
    basis: >-
      The ILS indicator convention: 150 uA of deviation current at full scale, for the localizer
      (0.155 DDM at the course-sector edge) and the glide path (0.175 DDM); ICAO states bend
      limits in DDM with 0.001 DDM taken as about 1 uA (so 0.005 DDM is quoted as 5 uA). The
      150 uA figure is the common convention, not verified here against a primary copy.
    reference: public-facts.md section 5 (ICAO Annex 10 0.155 DDM at 105 m; +/-2 dots full scale)
    value: 150.0
    unit: "1"
    min: 1.0
    max: 1000.0

  - id: beam_bend_correlation_length
    kind: constant
    doc: >-
      Correlation length of the beam bends along the approach path (their autocorrelation
      exp(-|dx|/L) in the along-track distance), when the scenario gives no correlation_length_ft.
    source: {document: "ICAO Annex 10 Vol I", section: "Attachment C 2.1.4 / 2.1.5", text: "bends evaluated over a 40 s averaging window"}
    provenance: estimated
    basis: >-
      1,000 ft, a few seconds of flight at 140 kt: the scalloping a reflector puts on a course is
      of hundreds to a few thousand feet wavelength; bends much shorter are filtered by the
      aircraft, much longer are course misalignment (environment.ils.localizer_offset_ft). An
      engineering estimate; the Attachment's averaging window was not verified.
    reference: "ICAO Annex 10 Vol I Attachment C 2.1.4 (course bends on a 95 per cent probability basis; aero.cn mirror)"
    value: 1000.0
    unit: ft
    min: 100.0
    max: 20000.0

  - id: beam_bend_grid_before_threshold
    kind: constant
    doc: >-
      How far before the threshold the beam-bend noise is drawn; beyond it the bend of the grid's
      end holds.
    source: {document: "b720 sensor error model", text: "beam-bend grid extent"}
    provenance: estimated
    basis: >-
      25 nmi (151,900 ft), the localizer's coverage within 10 deg of the course (ICAO Annex 10
      3.1.3.3); every scenario in the repository starts inside it.
    reference: ICAO Annex 10 Vol I 3.1.3.3 (25 NM within 10 deg of the course)
    value: 152000.0
    unit: ft
    min: 1000.0
    max: 1000000.0

  - id: beam_bend_grid_past_threshold
    kind: constant
    doc: How far past the threshold the beam-bend noise is drawn (the rollout); beyond it the last bend holds.
    source: {document: "b720 sensor error model", text: "beam-bend grid extent"}
    provenance: estimated
    basis: The longest runway the loader takes (scenario_runway_length_max) plus the localizer's distance beyond its end.
    reference: tables/common/scenario_limits.yaml scenario_runway_length_max
    value: 21000.0
    unit: ft
    min: 0.0
    max: 100000.0

  - id: beam_bend_nodes_per_length
    kind: constant
    doc: >-
      Grid nodes per correlation length of the beam-bend noise (linear interpolation between
      them).
    source: {document: "b720 sensor error model", text: "beam-bend grid spacing"}
    provenance: estimated
    basis: >-
      48: linear interpolation between nodes of a process with autocorrelation exp(-|dx|/L)
      loses (1 - a)/3 of its variance on average, a = exp(-1/48): 0.7 % of the variance, 0.3 % of
      the rms. Finer costs memory and start-up time for nothing the autopilot sees.
    reference: runtime/ils/src/sensor_errors.cc (the grid)
    value: 48.0
    unit: "1"
    min: 4.0
    max: 1024.0
