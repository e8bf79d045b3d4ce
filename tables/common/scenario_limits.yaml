concern: scenario_limits
doc: >-
  What a scenario file (runtime/scenario/src/scenario.cc), the b720 trim options and the panel's weather
  form accept, and the defaults they use when a key is left out. None is aircraft data: each
  bound is a sanity range far around what a flight can be, so that a typo (altitude_ft: 200000 for
  20000) is refused with a message naming the key and the range. Bounds that are aircraft data
  (surface stops, stabilizer travel, the data's flap range, the loading envelope) come from the
  aircraft's own tables, not from here.
entries:
  - id: scenario_altitude_min
    kind: constant
    doc: >-
      Lowest altitude a scenario may give (trim, initial state, an event's altitude condition, a descent's target).
    source: {document: "b720 scenario format", text: "initial.trim/state altitude_ft; events when altitude_below_ft/above_ft; descent to_altitude_ft"}
    provenance: estimated
    basis: >-
      A sanity bound on the scenario text, not aircraft data, kept as the loader had it (runtime/scenario/src/scenario.cc before the bounds moved here): far outside every scenario in the repository, so it refuses typos only.
    reference: README.md (Scenarios)
    value: -1000.0
    unit: ft

  - id: scenario_altitude_max
    kind: constant
    doc: >-
      Highest altitude a scenario may give.
    source: {document: "b720 scenario format", text: "the same keys, and a gust's altitude_below_ft"}
    provenance: estimated
    basis: >-
      A sanity bound on the scenario text, not aircraft data, kept as the loader had it (runtime/scenario/src/scenario.cc before the bounds moved here): far outside every scenario in the repository, so it refuses typos only.
    reference: README.md (Scenarios)
    value: 40000.0
    unit: ft

  - id: scenario_keas_min
    kind: constant
    doc: >-
      Slowest equivalent airspeed a trim may ask for.
    source: {document: "b720 scenario format", text: "initial.trim keas"}
    provenance: estimated
    basis: >-
      A sanity bound on the scenario text, not aircraft data, kept as the loader had it (runtime/scenario/src/scenario.cc before the bounds moved here): far outside every scenario in the repository, so it refuses typos only.
    reference: README.md (Scenarios)
    value: 60.0
    unit: kt

  - id: scenario_keas_max
    kind: constant
    doc: >-
      Fastest equivalent airspeed a trim may ask for.
    source: {document: "b720 scenario format", text: "initial.trim keas"}
    provenance: estimated
    basis: >-
      A sanity bound on the scenario text, not aircraft data, kept as the loader had it (runtime/scenario/src/scenario.cc before the bounds moved here): far outside every scenario in the repository, so it refuses typos only.
    reference: README.md (Scenarios)
    value: 450.0
    unit: kt

  - id: scenario_mach_min
    kind: constant
    doc: >-
      Lowest Mach number a trim may ask for.
    source: {document: "b720 scenario format", text: "initial.trim mach"}
    provenance: estimated
    basis: >-
      A sanity bound on the scenario text, not aircraft data, kept as the loader had it (runtime/scenario/src/scenario.cc before the bounds moved here): far outside every scenario in the repository, so it refuses typos only.
    reference: README.md (Scenarios)
    value: 0.05
    unit: "1"

  - id: scenario_mach_max
    kind: constant
    doc: >-
      Highest Mach number a trim may ask for.
    source: {document: "b720 scenario format", text: "initial.trim mach"}
    provenance: estimated
    basis: >-
      A sanity bound on the scenario text, not aircraft data, kept as the loader had it (runtime/scenario/src/scenario.cc before the bounds moved here): far outside every scenario in the repository, so it refuses typos only.
    reference: README.md (Scenarios)
    value: 0.9
    unit: "1"

  - id: scenario_gamma_max
    kind: constant
    doc: >-
      Steepest flight-path angle a trim may ask for, climbing or descending.
    source: {document: "b720 scenario format", text: "initial.trim gamma_deg (plus or minus)"}
    provenance: estimated
    basis: >-
      A sanity bound on the scenario text, not aircraft data, kept as the loader had it (runtime/scenario/src/scenario.cc before the bounds moved here): far outside every scenario in the repository, so it refuses typos only.
    reference: README.md (Scenarios)
    value: 10.0
    unit: deg

  - id: scenario_bank_max
    kind: constant
    doc: >-
      Steepest bank of a steady coordinated turn a trim may ask for.
    source: {document: "b720 scenario format", text: "initial.trim bank_deg (plus or minus)"}
    provenance: estimated
    basis: >-
      A sanity bound on the scenario text, not aircraft data, kept as the loader had it (runtime/scenario/src/scenario.cc before the bounds moved here): far outside every scenario in the repository, so it refuses typos only.
    reference: README.md (Scenarios)
    value: 60.0
    unit: deg

  - id: scenario_heading_max
    kind: constant
    doc: >-
      Largest heading or direction magnitude a scenario may give.
    source: {document: "b720 scenario format", text: "heading_deg, psi_deg, wind_from_deg (plus or minus); runway heading_deg (0 up to it)"}
    provenance: estimated
    basis: >-
      One turn either way: a heading is read modulo 360, and a larger one is a typo.
    reference: README.md (Scenarios)
    value: 360.0
    unit: deg

  - id: scenario_airspeed_min
    kind: constant
    doc: >-
      Slowest true airspeed an initial state may give.
    source: {document: "b720 scenario format", text: "initial.state airspeed_kt"}
    provenance: estimated
    basis: >-
      A sanity bound on the scenario text, not aircraft data, kept as the loader had it (runtime/scenario/src/scenario.cc before the bounds moved here): far outside every scenario in the repository, so it refuses typos only.
    reference: README.md (Scenarios)
    value: 40.0
    unit: kt

  - id: scenario_airspeed_max
    kind: constant
    doc: >-
      Fastest true airspeed an initial state may give.
    source: {document: "b720 scenario format", text: "initial.state airspeed_kt"}
    provenance: estimated
    basis: >-
      A sanity bound on the scenario text, not aircraft data, kept as the loader had it (runtime/scenario/src/scenario.cc before the bounds moved here): far outside every scenario in the repository, so it refuses typos only.
    reference: README.md (Scenarios)
    value: 500.0
    unit: kt

  - id: scenario_alpha_min
    kind: constant
    doc: >-
      Most negative angle of attack an initial state may give.
    source: {document: "b720 scenario format", text: "initial.state alpha_deg"}
    provenance: estimated
    basis: >-
      A sanity bound on the scenario text, not aircraft data, kept as the loader had it (runtime/scenario/src/scenario.cc before the bounds moved here): far outside every scenario in the repository, so it refuses typos only.
    reference: README.md (Scenarios)
    value: -20.0
    unit: deg

  - id: scenario_alpha_max
    kind: constant
    doc: >-
      Largest angle of attack an initial state may give.
    source: {document: "b720 scenario format", text: "initial.state alpha_deg"}
    provenance: estimated
    basis: >-
      A sanity bound on the scenario text, not aircraft data, kept as the loader had it (runtime/scenario/src/scenario.cc before the bounds moved here): far outside every scenario in the repository, so it refuses typos only.
    reference: README.md (Scenarios)
    value: 30.0
    unit: deg

  - id: scenario_beta_max
    kind: constant
    doc: >-
      Largest sideslip an initial state may give.
    source: {document: "b720 scenario format", text: "initial.state beta_deg (plus or minus)"}
    provenance: estimated
    basis: >-
      A sanity bound on the scenario text, not aircraft data, kept as the loader had it (runtime/scenario/src/scenario.cc before the bounds moved here): far outside every scenario in the repository, so it refuses typos only.
    reference: README.md (Scenarios)
    value: 30.0
    unit: deg

  - id: scenario_body_rate_max
    kind: constant
    doc: >-
      Largest body rate an initial state may give.
    source: {document: "b720 scenario format", text: "initial.state p_degps, q_degps, r_degps (plus or minus)"}
    provenance: estimated
    basis: >-
      A sanity bound on the scenario text, not aircraft data, kept as the loader had it (runtime/scenario/src/scenario.cc before the bounds moved here): far outside every scenario in the repository, so it refuses typos only.
    reference: README.md (Scenarios)
    value: 100.0
    unit: degps

  - id: scenario_roll_max
    kind: constant
    doc: >-
      Largest roll angle (and heading disturbance) a scenario may give.
    source: {document: "b720 scenario format", text: "initial.state phi_deg, disturbance psi_deg (plus or minus)"}
    provenance: estimated
    basis: >-
      Half a turn: the Euler angle's own range.
    reference: README.md (Scenarios)
    value: 180.0
    unit: deg

  - id: scenario_pitch_max
    kind: constant
    doc: >-
      Largest pitch attitude an initial state may give.
    source: {document: "b720 scenario format", text: "initial.state theta_deg (plus or minus)"}
    provenance: estimated
    basis: >-
      The Euler angles are singular at 90 deg; 89 keeps the state's trigonometry finite.
    reference: README.md (Scenarios)
    value: 89.0
    unit: deg

  - id: scenario_thrust_max
    kind: constant
    doc: >-
      Largest thrust per engine an initial state may give.
    source: {document: "b720 scenario format", text: "initial.state thrust_lbf (each engine)"}
    provenance: estimated
    basis: >-
      Above the JT3D-3B's takeoff rating (17,000 lbf, engine.yaml engine_takeoff_thrust) by a wide margin; a bound on typos, the engine model limits what it makes.
    reference: README.md (Scenarios)
    value: 25000.0
    unit: lbf

  - id: scenario_event_time_max
    kind: constant
    doc: >-
      Latest time an input or an event's delay may name.
    source: {document: "b720 scenario format", text: "inputs start_s, duration_s; events after.delay_s"}
    provenance: estimated
    basis: >-
      Far beyond the longest run (simulation duration_s, at most scenario_duration_max); a bound on typos.
    reference: README.md (Scenarios)
    value: 1000000.0
    unit: s

  - id: scenario_input_amplitude_max
    kind: constant
    doc: >-
      Largest amplitude an input may give, in its channel's units.
    source: {document: "b720 scenario format", text: "inputs amplitude (plus or minus; channel units)"}
    provenance: estimated
    basis: >-
      The channel's travel (TravelOf) clamps what reaches the aircraft; this bounds only the text.
    reference: README.md (Scenarios)
    value: 1000000.0
    unit: "1"

  - id: scenario_range_max
    kind: constant
    doc: >-
      Longest range to the threshold an event may name.
    source: {document: "b720 scenario format", text: "events when range_to_threshold_below_ft; descent at_range_ft"}
    provenance: estimated
    basis: >-
      A sanity bound on the scenario text, not aircraft data, kept as the loader had it (runtime/scenario/src/scenario.cc before the bounds moved here): far outside every scenario in the repository, so it refuses typos only.
    reference: README.md (Scenarios)
    value: 10000000.0
    unit: ft

  - id: scenario_position_max
    kind: constant
    doc: >-
      Largest north or east coordinate a scenario may give.
    source: {document: "b720 scenario format", text: "initial north_ft/east_ft, runway threshold_north_ft/east_ft, microburst center_north_ft/east_ft (plus or minus)"}
    provenance: estimated
    basis: >-
      A sanity bound on the scenario text, not aircraft data, kept as the loader had it (runtime/scenario/src/scenario.cc before the bounds moved here): far outside every scenario in the repository, so it refuses typos only.
    reference: README.md (Scenarios)
    value: 10000000.0
    unit: ft

  - id: scenario_speed_command_min
    kind: constant
    doc: >-
      Slowest speed a speed command may ask for.
    source: {document: "b720 scenario format", text: "events speed_keas; pilot speed_hold_keas"}
    provenance: estimated
    basis: >-
      As scenario_keas_min.
    reference: README.md (Scenarios)
    value: 60.0
    unit: kt

  - id: scenario_speed_command_max
    kind: constant
    doc: >-
      Fastest speed a speed command may ask for.
    source: {document: "b720 scenario format", text: "events speed_keas; pilot speed_hold_keas"}
    provenance: estimated
    basis: >-
      A sanity bound on the scenario text, not aircraft data, kept as the loader had it (runtime/scenario/src/scenario.cc before the bounds moved here): far outside every scenario in the repository, so it refuses typos only.
    reference: README.md (Scenarios)
    value: 400.0
    unit: kt

  - id: scenario_weight_max
    kind: constant
    doc: >-
      Largest weight the loader reads before it checks the loading envelope (mass.yaml).
    source: {document: "b720 scenario format", text: "initial.trim/state weight_lbf"}
    provenance: estimated
    basis: >-
      A bound on the text only: mass.yaml's weight_min and weight_max then refuse anything outside the aircraft's envelope, with their own message.
    reference: README.md (Scenarios)
    value: 10000000.0
    unit: lbf

  - id: scenario_cg_max
    kind: constant
    doc: >-
      Largest cg position (fraction of MAC) the loader reads before it checks the loading envelope.
    source: {document: "b720 scenario format", text: "initial.trim/state cg_mac (plus or minus)"}
    provenance: estimated
    basis: >-
      A bound on the text only: mass.yaml's cg_min and cg_max then refuse anything outside the aircraft's envelope, with their own message.
    reference: README.md (Scenarios)
    value: 10.0
    unit: "1"

  - id: scenario_engine_count
    kind: constant
    doc: >-
      Number of engines an event may name (1 left outboard .. 4 right outboard).
    source: {document: "b720 scenario format", text: "events engine_fail and failed_engines (1 up to it); inputs engine (0, every engine, up to it); the panel's fail_engine"}
    provenance: estimated
    basis: >-
      The 720B has four engines (report, Propulsion).
    reference: README.md (Scenarios)
    value: 4.0
    unit: "1"

  - id: scenario_shear_reference_height_min
    kind: constant
    doc: >-
      Lowest reference height of the log wind profile.
    source: {document: "b720 scenario format", text: "wind shear reference_height_ft"}
    provenance: estimated
    basis: >-
      Above the largest roughness length (scenario_shear_z0_max), so the log is positive.
    reference: README.md (Scenarios)
    value: 3.0
    unit: ft

  - id: scenario_shear_reference_height_max
    kind: constant
    doc: >-
      Highest reference height of the log wind profile.
    source: {document: "b720 scenario format", text: "wind shear reference_height_ft"}
    provenance: estimated
    basis: >-
      A sanity bound on the scenario text, not aircraft data, kept as the loader had it (runtime/scenario/src/scenario.cc before the bounds moved here): far outside every scenario in the repository, so it refuses typos only.
    reference: README.md (Scenarios)
    value: 1000.0
    unit: ft

  - id: scenario_shear_z0_min
    kind: constant
    doc: >-
      Smallest roughness length.
    source: {document: "b720 scenario format", text: "wind shear z0_ft"}
    provenance: estimated
    basis: >-
      A sanity bound on the scenario text, not aircraft data, kept as the loader had it (runtime/scenario/src/scenario.cc before the bounds moved here): far outside every scenario in the repository, so it refuses typos only.
    reference: README.md (Scenarios)
    value: 0.001
    unit: ft

  - id: scenario_shear_z0_max
    kind: constant
    doc: >-
      Largest roughness length.
    source: {document: "b720 scenario format", text: "wind shear z0_ft"}
    provenance: estimated
    basis: >-
      Below scenario_shear_reference_height_min (3 ft), so ln(h/z0) stays positive; a city centre is about 3 ft.
    reference: README.md (Scenarios)
    value: 2.9
    unit: ft

  - id: scenario_shear_exponent_min
    kind: constant
    doc: >-
      Smallest power-law exponent.
    source: {document: "b720 scenario format", text: "wind shear exponent"}
    provenance: estimated
    basis: >-
      A sanity bound on the scenario text, not aircraft data, kept as the loader had it (runtime/scenario/src/scenario.cc before the bounds moved here): far outside every scenario in the repository, so it refuses typos only.
    reference: README.md (Scenarios)
    value: 0.01
    unit: "1"

  - id: scenario_microburst_radius_min
    kind: constant
    doc: >-
      Smallest microburst radius.
    source: {document: "b720 scenario format", text: "microburst radius_ft"}
    provenance: estimated
    basis: >-
      A sanity bound on the scenario text, not aircraft data, kept as the loader had it (runtime/scenario/src/scenario.cc before the bounds moved here): far outside every scenario in the repository, so it refuses typos only.
    reference: README.md (Scenarios)
    value: 300.0
    unit: ft

  - id: scenario_microburst_radius_max
    kind: constant
    doc: >-
      Largest microburst radius.
    source: {document: "b720 scenario format", text: "microburst radius_ft"}
    provenance: estimated
    basis: >-
      A sanity bound on the scenario text, not aircraft data, kept as the loader had it (runtime/scenario/src/scenario.cc before the bounds moved here): far outside every scenario in the repository, so it refuses typos only.
    reference: README.md (Scenarios)
    value: 30000.0
    unit: ft

  - id: scenario_microburst_outflow_max
    kind: constant
    doc: >-
      Strongest microburst outflow.
    source: {document: "b720 scenario format", text: "microburst max_outflow_kt"}
    provenance: estimated
    basis: >-
      A sanity bound on the scenario text, not aircraft data, kept as the loader had it (runtime/scenario/src/scenario.cc before the bounds moved here): far outside every scenario in the repository, so it refuses typos only.
    reference: README.md (Scenarios)
    value: 100.0
    unit: kt

  - id: scenario_microburst_altitude_of_max_min
    kind: constant
    doc: >-
      Lowest height of the strongest outflow.
    source: {document: "b720 scenario format", text: "microburst altitude_of_max_ft"}
    provenance: estimated
    basis: >-
      A sanity bound on the scenario text, not aircraft data, kept as the loader had it (runtime/scenario/src/scenario.cc before the bounds moved here): far outside every scenario in the repository, so it refuses typos only.
    reference: README.md (Scenarios)
    value: 30.0
    unit: ft

  - id: scenario_microburst_altitude_of_max_max
    kind: constant
    doc: >-
      Highest height of the strongest outflow.
    source: {document: "b720 scenario format", text: "microburst altitude_of_max_ft"}
    provenance: estimated
    basis: >-
      A sanity bound on the scenario text, not aircraft data, kept as the loader had it (runtime/scenario/src/scenario.cc before the bounds moved here): far outside every scenario in the repository, so it refuses typos only.
    reference: README.md (Scenarios)
    value: 3000.0
    unit: ft

  - id: scenario_wind_speed_max
    kind: constant
    doc: >-
      Strongest mean wind (and turbulence reference wind) a scenario or the panel may give.
    source: {document: "b720 scenario format", text: "environment wind_speed_kt; turbulence w20_kt; panel weather"}
    provenance: estimated
    basis: >-
      A sanity bound on the scenario text, not aircraft data, kept as the loader had it (runtime/scenario/src/scenario.cc before the bounds moved here): far outside every scenario in the repository, so it refuses typos only.
    reference: README.md (Scenarios)
    value: 100.0
    unit: kt

  - id: scenario_turbulence_sigma_max
    kind: constant
    doc: >-
      Largest turbulence intensity a scenario may give.
    source: {document: "b720 scenario format", text: "turbulence sigma_fps"}
    provenance: estimated
    basis: >-
      A sanity bound on the scenario text, not aircraft data, kept as the loader had it (runtime/scenario/src/scenario.cc before the bounds moved here): far outside every scenario in the repository, so it refuses typos only.
    reference: README.md (Scenarios)
    value: 100.0
    unit: fps

  - id: scenario_gust_amplitude_max
    kind: constant
    doc: >-
      Largest discrete gust amplitude.
    source: {document: "b720 scenario format", text: "gusts amplitude_kt (plus or minus)"}
    provenance: estimated
    basis: >-
      A sanity bound on the scenario text, not aircraft data, kept as the loader had it (runtime/scenario/src/scenario.cc before the bounds moved here): far outside every scenario in the repository, so it refuses typos only.
    reference: README.md (Scenarios)
    value: 100.0
    unit: kt

  - id: scenario_gust_length_min
    kind: constant
    doc: >-
      Shortest discrete gust length.
    source: {document: "b720 scenario format", text: "gusts length_ft"}
    provenance: estimated
    basis: >-
      A sanity bound on the scenario text, not aircraft data, kept as the loader had it (runtime/scenario/src/scenario.cc before the bounds moved here): far outside every scenario in the repository, so it refuses typos only.
    reference: README.md (Scenarios)
    value: 10.0
    unit: ft

  - id: scenario_gust_length_max
    kind: constant
    doc: >-
      Longest discrete gust length.
    source: {document: "b720 scenario format", text: "gusts length_ft"}
    provenance: estimated
    basis: >-
      A sanity bound on the scenario text, not aircraft data, kept as the loader had it (runtime/scenario/src/scenario.cc before the bounds moved here): far outside every scenario in the repository, so it refuses typos only.
    reference: README.md (Scenarios)
    value: 50000.0
    unit: ft

  - id: scenario_tolerance_abs_max
    kind: constant
    doc: >-
      Largest absolute tolerance a comparison may give.
    source: {document: "b720 scenario format", text: "expect tolerances abs (in the compared column's unit)"}
    provenance: estimated
    basis: >-
      A sanity bound on the scenario text, not aircraft data, kept as the loader had it (runtime/scenario/src/scenario.cc before the bounds moved here): far outside every scenario in the repository, so it refuses typos only.
    reference: README.md (Scenarios)
    value: 1000000000.0
    unit: "1"

  - id: scenario_duration_min
    kind: constant
    doc: >-
      Shortest run.
    source: {document: "b720 scenario format", text: "simulation duration_s"}
    provenance: estimated
    basis: >-
      A sanity bound on the scenario text, not aircraft data, kept as the loader had it (runtime/scenario/src/scenario.cc before the bounds moved here): far outside every scenario in the repository, so it refuses typos only.
    reference: README.md (Scenarios)
    value: 0.001
    unit: s

  - id: scenario_duration_max
    kind: constant
    doc: >-
      Longest run.
    source: {document: "b720 scenario format", text: "simulation duration_s"}
    provenance: estimated
    basis: >-
      Two hours: the longest a flight from cruise to touchdown takes, with margin; the CSV size check (run_limits.yaml csv_output_max) is sized from it.
    reference: README.md (Scenarios)
    value: 7200.0
    unit: s

  - id: scenario_duration_default
    kind: constant
    doc: >-
      Length of a run that does not say.
    source: {document: "b720 scenario format", text: "simulation duration_s"}
    provenance: estimated
    basis: >-
      A minute: long enough to see the short-period and the start of the phugoid.
    reference: README.md (Scenarios)
    value: 60.0
    unit: s

  - id: scenario_rate_max
    kind: constant
    doc: >-
      Fastest integration and output rate.
    source: {document: "b720 scenario format", text: "simulation rate_hz, output_rate_hz"}
    provenance: estimated
    basis: >-
      A sanity bound on the scenario text, not aircraft data, kept as the loader had it (runtime/scenario/src/scenario.cc before the bounds moved here): far outside every scenario in the repository, so it refuses typos only.
    reference: README.md (Scenarios)
    value: 10000.0
    unit: Hz

  - id: scenario_rate_default
    kind: constant
    doc: >-
      Integration rate of a run that does not say.
    source: {document: "b720 scenario format", text: "simulation rate_hz"}
    provenance: estimated
    basis: >-
      RK4 at 100 Hz resolves the actuators (0.1 s) and the gear (tables/ground); the goldens are made at it.
    reference: README.md (Scenarios)
    value: 100.0
    unit: Hz

  - id: scenario_output_rate_min
    kind: constant
    doc: >-
      Slowest output rate.
    source: {document: "b720 scenario format", text: "simulation output_rate_hz"}
    provenance: estimated
    basis: >-
      A sanity bound on the scenario text, not aircraft data, kept as the loader had it (runtime/scenario/src/scenario.cc before the bounds moved here): far outside every scenario in the repository, so it refuses typos only.
    reference: README.md (Scenarios)
    value: 0.001
    unit: Hz

  - id: scenario_output_rate_default
    kind: constant
    doc: >-
      Output rate of a run that does not say.
    source: {document: "b720 scenario format", text: "simulation output_rate_hz"}
    provenance: estimated
    basis: >-
      Ten rows a second: a flight's motions are slower.
    reference: README.md (Scenarios)
    value: 10.0
    unit: Hz

  - id: scenario_disturbance_pitch_max
    kind: constant
    doc: >-
      Largest pitch disturbance added to a trimmed state.
    source: {document: "b720 scenario format", text: "initial.disturbance theta_deg (plus or minus)"}
    provenance: estimated
    basis: >-
      A sanity bound on the scenario text, not aircraft data, kept as the loader had it (runtime/scenario/src/scenario.cc before the bounds moved here): far outside every scenario in the repository, so it refuses typos only.
    reference: README.md (Scenarios)
    value: 20.0
    unit: deg

  - id: scenario_disturbance_bank_max
    kind: constant
    doc: >-
      Largest bank disturbance added to a trimmed state.
    source: {document: "b720 scenario format", text: "initial.disturbance phi_deg (plus or minus)"}
    provenance: estimated
    basis: >-
      As scenario_bank_max.
    reference: README.md (Scenarios)
    value: 60.0
    unit: deg

  - id: scenario_disturbance_height_max
    kind: constant
    doc: >-
      Largest height disturbance added to a trimmed state.
    source: {document: "b720 scenario format", text: "initial.disturbance h_ft (plus or minus)"}
    provenance: estimated
    basis: >-
      A sanity bound on the scenario text, not aircraft data, kept as the loader had it (runtime/scenario/src/scenario.cc before the bounds moved here): far outside every scenario in the repository, so it refuses typos only.
    reference: README.md (Scenarios)
    value: 5000.0
    unit: ft

  - id: scenario_disturbance_position_max
    kind: constant
    doc: >-
      Largest horizontal displacement added to a trimmed state.
    source: {document: "b720 scenario format", text: "initial.disturbance north_ft, east_ft (plus or minus)"}
    provenance: estimated
    basis: >-
      A sanity bound on the scenario text, not aircraft data, kept as the loader had it (runtime/scenario/src/scenario.cc before the bounds moved here): far outside every scenario in the repository, so it refuses typos only.
    reference: README.md (Scenarios)
    value: 100000.0
    unit: ft

  - id: scenario_isa_deviation_max
    kind: constant
    doc: >-
      Largest temperature offset from the standard atmosphere.
    source: {document: "b720 scenario format", text: "environment isa_deviation_degC; b720 trim --isa-deviation-degC; panel weather (plus or minus)"}
    provenance: estimated
    basis: >-
      A sanity bound on the scenario text, not aircraft data, kept as the loader had it (runtime/scenario/src/scenario.cc before the bounds moved here): far outside every scenario in the repository, so it refuses typos only.
    reference: README.md (Scenarios)
    value: 50.0
    unit: degC

  - id: scenario_delta_t_max
    kind: constant
    doc: >-
      Largest temperature offset in degrees Rankine.
    source: {document: "b720 scenario format", text: "environment delta_t_degR (plus or minus)"}
    provenance: estimated
    basis: >-
      scenario_isa_deviation_max (50 degC) is 90 degR.
    reference: README.md (Scenarios)
    value: 90.0
    unit: degR

  - id: scenario_vertical_wind_max
    kind: constant
    doc: >-
      Strongest steady vertical wind.
    source: {document: "b720 scenario format", text: "environment vertical_wind_fps (plus or minus)"}
    provenance: estimated
    basis: >-
      A sanity bound on the scenario text, not aircraft data, kept as the loader had it (runtime/scenario/src/scenario.cc before the bounds moved here): far outside every scenario in the repository, so it refuses typos only.
    reference: README.md (Scenarios)
    value: 50.0
    unit: fps

  - id: scenario_runway_length_min
    kind: constant
    doc: >-
      Shortest runway.
    source: {document: "b720 scenario format", text: "environment runway length_ft"}
    provenance: estimated
    basis: >-
      A sanity bound on the scenario text, not aircraft data, kept as the loader had it (runtime/scenario/src/scenario.cc before the bounds moved here): far outside every scenario in the repository, so it refuses typos only.
    reference: README.md (Scenarios)
    value: 3000.0
    unit: ft

  - id: scenario_runway_length_max
    kind: constant
    doc: >-
      Longest runway.
    source: {document: "b720 scenario format", text: "environment runway length_ft"}
    provenance: estimated
    basis: >-
      A sanity bound on the scenario text, not aircraft data, kept as the loader had it (runtime/scenario/src/scenario.cc before the bounds moved here): far outside every scenario in the repository, so it refuses typos only.
    reference: README.md (Scenarios)
    value: 20000.0
    unit: ft

  - id: scenario_runway_length_default
    kind: constant
    doc: >-
      Runway length when a scenario does not say.
    source: {document: "b720 scenario format", text: "environment runway length_ft"}
    provenance: estimated
    basis: >-
      A long runway (the report's approach does not give one).
    reference: README.md (Scenarios)
    value: 10000.0
    unit: ft

  - id: scenario_runway_width_min
    kind: constant
    doc: >-
      Narrowest runway.
    source: {document: "b720 scenario format", text: "environment runway width_ft"}
    provenance: estimated
    basis: >-
      A sanity bound on the scenario text, not aircraft data, kept as the loader had it (runtime/scenario/src/scenario.cc before the bounds moved here): far outside every scenario in the repository, so it refuses typos only.
    reference: README.md (Scenarios)
    value: 75.0
    unit: ft

  - id: scenario_runway_width_max
    kind: constant
    doc: >-
      Widest runway.
    source: {document: "b720 scenario format", text: "environment runway width_ft"}
    provenance: estimated
    basis: >-
      A sanity bound on the scenario text, not aircraft data, kept as the loader had it (runtime/scenario/src/scenario.cc before the bounds moved here): far outside every scenario in the repository, so it refuses typos only.
    reference: README.md (Scenarios)
    value: 400.0
    unit: ft

  - id: scenario_runway_width_default
    kind: constant
    doc: >-
      Runway width when a scenario does not say.
    source: {document: "b720 scenario format", text: "environment runway width_ft"}
    provenance: estimated
    basis: >-
      150 ft, the usual width of an air-carrier runway.
    reference: README.md (Scenarios)
    value: 150.0
    unit: ft

  - id: scenario_runway_elevation_max
    kind: constant
    doc: >-
      Highest runway elevation.
    source: {document: "b720 scenario format", text: "environment runway elevation_ft (from scenario_altitude_min)"}
    provenance: estimated
    basis: >-
      A sanity bound on the scenario text, not aircraft data, kept as the loader had it (runtime/scenario/src/scenario.cc before the bounds moved here): far outside every scenario in the repository, so it refuses typos only.
    reference: README.md (Scenarios)
    value: 14000.0
    unit: ft

  - id: scenario_localizer_offset_max
    kind: constant
    doc: >-
      Largest localizer misalignment.
    source: {document: "b720 scenario format", text: "environment ils localizer_offset_ft (plus or minus)"}
    provenance: estimated
    basis: >-
      A sanity bound on the scenario text, not aircraft data, kept as the loader had it (runtime/scenario/src/scenario.cc before the bounds moved here): far outside every scenario in the repository, so it refuses typos only.
    reference: README.md (Scenarios)
    value: 350.0
    unit: ft

  - id: scenario_glideslope_angle_error_max
    kind: constant
    doc: >-
      Largest glideslope angle error.
    source: {document: "b720 scenario format", text: "environment ils glideslope_angle_error_deg (plus or minus)"}
    provenance: estimated
    basis: >-
      A sanity bound on the scenario text, not aircraft data, kept as the loader had it (runtime/scenario/src/scenario.cc before the bounds moved here): far outside every scenario in the repository, so it refuses typos only.
    reference: README.md (Scenarios)
    value: 1.0
    unit: deg

  - id: scenario_decision_height_max
    kind: constant
    doc: >-
      Highest decision height.
    source: {document: "b720 scenario format", text: "pilot decision height_ft"}
    provenance: estimated
    basis: >-
      A sanity bound on the scenario text, not aircraft data, kept as the loader had it (runtime/scenario/src/scenario.cc before the bounds moved here): far outside every scenario in the repository, so it refuses typos only.
    reference: README.md (Scenarios)
    value: 5000.0
    unit: ft

  - id: scenario_ils_dots_max
    kind: constant
    doc: >-
      Largest ILS deviation limit, in dots.
    source: {document: "b720 scenario format", text: "pilot decision localizer_dots, glideslope_dots"}
    provenance: estimated
    basis: >-
      Two dots is full scale on the indicator.
    reference: README.md (Scenarios)
    value: 2.0
    unit: "1"

  - id: scenario_decrab_height_max
    kind: constant
    doc: >-
      Highest decrab height.
    source: {document: "b720 scenario format", text: "pilot decrab height_ft"}
    provenance: estimated
    basis: >-
      A sanity bound on the scenario text, not aircraft data, kept as the loader had it (runtime/scenario/src/scenario.cc before the bounds moved here): far outside every scenario in the repository, so it refuses typos only.
    reference: README.md (Scenarios)
    value: 500.0
    unit: ft

  - id: trim_airspeed_min
    kind: constant
    doc: >-
      Slowest true airspeed trim attempts (the request is refused below it).
    source: {document: "b720 scenario format", text: "b720 trim; initial.trim"}
    provenance: estimated
    basis: >-
      A guard against a zero or negative airspeed (the turn rate divides by it), not a flight limit: trim reports an unflyable slow point itself.
    reference: README.md (Scenarios)
    value: 10.0
    unit: fps

  - id: trim_bank_max
    kind: constant
    doc: >-
      Steepest bank trim attempts (the request is refused at or beyond it).
    source: {document: "b720 scenario format", text: "b720 trim --bank-deg; initial.trim bank_deg"}
    provenance: estimated
    basis: >-
      A guard on tan(bank) in the turn rate (infinite at 90 deg), not a flight limit; scenario_bank_max (60) is the loader's tighter bound.
    reference: README.md (Scenarios)
    value: 80.0
    unit: deg

  - id: trim_default_altitude
    kind: constant
    doc: >-
      Altitude of a trim request that does not say (the report's cruise condition).
    source: {document: "b720 scenario format", text: "TrimRequest (runtime/analysis/include/b720/analysis/trim.h)"}
    provenance: estimated
    basis: >-
      The report's typical approach starts in cruise at 20,000 ft, Mach .4 (README, Quick start), the top of the data (envelope.yaml).
    reference: README.md (Scenarios)
    value: 20000.0
    unit: ft

  - id: trim_default_mach
    kind: constant
    doc: >-
      Mach number of a trim request that does not say (the report's cruise condition).
    source: {document: "b720 scenario format", text: "TrimRequest (runtime/analysis/include/b720/analysis/trim.h)"}
    provenance: estimated
    basis: >-
      As trim_default_altitude.
    reference: README.md (Scenarios)
    value: 0.4
    unit: "1"

  - id: scenario_retard_height_max
    kind: constant
    doc: >-
      Highest retard height (pilot.retard.height_ft).
    source: {document: "b720 scenario format", text: "pilot retard height_ft"}
    provenance: estimated
    basis: >-
      A sanity bound on the scenario text, not aircraft data, as scenario_decrab_height_max: far
      above any retard height in use (30-50 ft), so it refuses typos only.
    reference: README.md (Scenarios)
    value: 500.0
    unit: ft
