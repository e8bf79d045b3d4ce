concern: error_model_limits
doc: >-
  The scenario loader's ranges for the error-model keys (sensors:, environment.ils.beam_bends,
  environment.ils.threshold_crossing_height_ft, environment.wind_model) and the events'
  height_below_ft: sanity bounds on the scenario text, not aircraft data, kept apart from
  scenario_limits.yaml because they belong to one concern (tables/autopilot/sensor_errors.yaml).
entries:
  - id: scenario_radio_altimeter_bias_max
    kind: constant
    doc: >-
      Largest radio altimeter bias (plus or minus).
    source: {document: "b720 scenario format", text: "sensors radio_altimeter bias_ft"}
    provenance: estimated
    basis: >-
      Ten times the few feet of a certified installation's scatter: refuses typos (a 1,000 ft bias) only.
    reference: docs/environment.md (Sensor errors)
    value: 100.0
    unit: ft

  - id: scenario_radio_altimeter_scale_error_max
    kind: constant
    doc: >-
      Largest radio altimeter scale error (plus or minus, a fraction of the height).
    source: {document: "b720 scenario format", text: "sensors radio_altimeter scale_error"}
    provenance: estimated
    basis: >-
      Half the height either way; a scale error of 1 would read zero or twice the height.
    reference: docs/environment.md (Sensor errors)
    value: 0.5
    unit: "1"

  - id: scenario_radio_altimeter_noise_max
    kind: constant
    doc: >-
      Largest radio altimeter noise rms.
    source: {document: "b720 scenario format", text: "sensors radio_altimeter noise_ft"}
    provenance: estimated
    basis: >-
      Far beyond any working altimeter; refuses typos only.
    reference: docs/environment.md (Sensor errors)
    value: 50.0
    unit: ft

  - id: scenario_ils_current_max
    kind: constant
    doc: >-
      Largest ILS receiver bias, noise rms or beam-bend rms, in receiver current.
    source: {document: "b720 scenario format", text: "sensors ils_receiver localizer_bias_ua ..., environment ils beam_bends"}
    provenance: estimated
    basis: >-
      Full scale (ils_receiver_full_scale, 150 uA, two dots): an error beyond it is no signal at all.
    reference: docs/environment.md (Sensor errors)
    value: 150.0
    unit: "1"

  - id: scenario_sensor_correlation_min
    kind: constant
    doc: >-
      Shortest correlation time of a sensor noise.
    source: {document: "b720 scenario format", text: "sensors ... noise_correlation_s"}
    provenance: estimated
    basis: >-
      One step at the loader's 100 Hz default rate; shorter is white noise at the step.
    reference: docs/environment.md (Sensor errors)
    value: 0.01
    unit: s

  - id: scenario_sensor_correlation_max
    kind: constant
    doc: >-
      Longest correlation time of a sensor noise.
    source: {document: "b720 scenario format", text: "sensors ... noise_correlation_s"}
    provenance: estimated
    basis: >-
      Longer than a final approach's last minutes: a noise that slow is a bias, which has its own key.
    reference: docs/environment.md (Sensor errors)
    value: 100.0
    unit: s

  - id: scenario_beam_bend_length_min
    kind: constant
    doc: >-
      Shortest beam-bend correlation length.
    source: {document: "b720 scenario format", text: "environment ils beam_bends correlation_length_ft"}
    provenance: estimated
    basis: >-
      Below about half a second of flight the aircraft filters the bends out whatever their size.
    reference: docs/environment.md (Sensor errors)
    value: 100.0
    unit: ft

  - id: scenario_beam_bend_length_max
    kind: constant
    doc: >-
      Longest beam-bend correlation length.
    source: {document: "b720 scenario format", text: "environment ils beam_bends correlation_length_ft"}
    provenance: estimated
    basis: >-
      Longer is a course misalignment (environment.ils.localizer_offset_ft), not a bend.
    reference: docs/environment.md (Sensor errors)
    value: 20000.0
    unit: ft

  - id: scenario_threshold_crossing_height_min
    kind: constant
    doc: >-
      Lowest glide-path threshold crossing height.
    source: {document: "b720 scenario format", text: "environment ils threshold_crossing_height_ft"}
    provenance: estimated
    basis: >-
      Below the 720B's main-gear-to-antenna height the wheels would meet the threshold on the path.
    reference: docs/environment.md (Sensor errors)
    value: 20.0
    unit: ft

  - id: scenario_threshold_crossing_height_max
    kind: constant
    doc: >-
      Highest glide-path threshold crossing height.
    source: {document: "b720 scenario format", text: "environment ils threshold_crossing_height_ft"}
    provenance: estimated
    basis: >-
      Three times the 50 ft of the usual design (52 ft here): puts the antenna 2,860 ft down a 3 deg path, past any touchdown zone.
    reference: docs/environment.md (Sensor errors)
    value: 150.0
    unit: ft

  - id: scenario_event_height_max
    kind: constant
    doc: >-
      Highest main-gear height of an event's height_below_ft.
    source: {document: "b720 scenario format", text: "events when height_below_ft"}
    provenance: estimated
    basis: >-
      As scenario_altitude_max would be for a runway at sea level: refuses typos only.
    reference: docs/environment.md (Sensor errors)
    value: 20000.0
    unit: ft
