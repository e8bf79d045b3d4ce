concern: rollout
doc: >-
  What the crew does after touchdown when a run goes on to roll out (simulation.stop: stopped or
  duration): the report ends at touchdown and gives no ground procedure, so every value here is an
  estimate of ordinary 707/720 practice, flagged as such. At main-gear touchdown the autopilot is
  disconnected, the throttles go to idle and the speed brakes deploy; once the nose gear is on the
  runway the brakes come on after a delay and the nose wheel steers to the centreline.
entries:
  - id: landing_load_window
    kind: constant
    doc: >-
      Time after main-gear touchdown over which the landing's peak load factor is taken
      (touchdown.peak_vertical_load_factor). With simulation.stop = touchdown the run flies on this
      long with a copy of the rollout crew acting to find it, then reports the touchdown as always.
    source: {document: b720b-model-report, section: AIRCRAFT DESCRIPTION, text: no ground procedure given}
    provenance: estimated
    basis: >-
      The struts' heave mode on the ground is 1.2 Hz (docs/ground.md: 7.46 rad/s): 1.5 s holds the
      impact, the first rebound and most of the second cycle; the nose-gear contact, seconds later,
      is not a landing load.
    reference: tables/ground/gear.yaml (strut stiffness and damping)
    value: 1.5
    unit: s

  - id: rollout_speed_brake
    kind: constant
    doc: Speed-brake handle at main-gear touchdown (ground spoilers).
    source: {document: b720b-model-report, figure: 3, text: "Speed brakes (delta_s): 0 deg to 60 deg"}
    provenance: estimated
    basis: >-
      Full travel of the report's speed-brake range (60 deg), the ground-spoiler setting; the report
      gives no landing procedure.
    reference: report EQUATIONS envelope list (g) and Figure 3 caption
    value: 60.0
    unit: deg

  - id: ground_spoiler_rate
    kind: constant
    doc: >-
      Rate of the speed-brake panels with weight on the wheels (the ground spoilers that
      rollout_speed_brake raises at main-gear contact); in flight they move at envelope.yaml
      airbrake_rate.
    source: {document: b720b-model-report, section: DEFINITION OF FLIGHT REGIME, text: rate of change ... not available}
    provenance: estimated
    basis: >-
      Addition beyond the report (issue 24 item 5). Jet-transport ground spoilers dump the lift
      within about 1-2 s of main-gear spin-up (no 707/720 figure found; estimated): 60 deg/s, the
      full 60 deg in 1 s, against the in-flight 30 deg/s (2 s), which left c_l at 1.0-1.4 for the
      first second on the wheels: the mains unloaded or bounced while the decrab's 8-10 deg of slip
      rolled the aircraft onto an inboard nacelle against the full wheel (docs/rollout.md). The
      panels' actuators are the roll spoilers', which this model moves faster still.
    reference: addition beyond the report; rollout_crosswind.yaml seed 720 (docs/rollout.md)
    value: 60.0
    min: 1.0
    max: 200.0
    unit: deg/s

  - id: rollout_brake_fraction
    kind: constant
    doc: Wheel brakes applied on the rollout, fraction of maximum braking.
    source: {document: b720b-model-report, section: AIRCRAFT DESCRIPTION, text: no ground procedure given}
    provenance: estimated
    basis: >-
      Half of maximum braking: with the gear data's 0.5 braking friction this decelerates the
      aircraft at about 0.2-0.25 g on a dry runway, the "medium" autobrake deceleration of later
      transports (about 7-8 ft/s^2).
    reference: tables/ground/gear.yaml braking_friction_max; airline autobrake practice (estimated)
    value: 0.5
    unit: "1"

  - id: rollout_brake_delay
    kind: constant
    doc: Time from nose-gear contact to brake application.
    source: {document: b720b-model-report, section: AIRCRAFT DESCRIPTION, text: no ground procedure given}
    provenance: estimated
    basis: "About one second for the pilot to get onto the brakes once the nose is down."
    reference: estimated
    value: 1.0
    unit: s

  - id: rollout_steer_cross_gain
    kind: constant
    doc: >-
      Nose-wheel steering per foot of lateral offset from the centreline (+ right of the line
      steers left).
    source: {document: b720b-model-report, section: AIRCRAFT DESCRIPTION, text: no ground procedure given}
    provenance: estimated
    basis: >-
      Sized with the heading gain below for a centreline return without overshoot at rollout
      speeds: 20 ft off steers 1.6 deg back. 0.08 since issue 24 item 5 (0.05 before, with the
      integral below: rollout_crosswind.yaml seed 720, 200 runs, the stop's offset -12.75/+12.66 ft
      mean -> -2.97/+3.28 ft and within 27 ft 92/93 -> 94/93 of 99, docs/rollout.md); the integral
      alone at 0.05 overshot RolloutTest's crabbed touchdown (15.6 ft at the stop).
    reference: tables/ground/gear.yaml cornering_coefficient (tuned in tests/runtime/sim/rollout_test.cc)
    value: 0.08
    unit: deg/ft

  - id: rollout_intercept_limit
    kind: constant
    doc: >-
      Largest heading away from the runway heading the rollout law asks for to regain the centreline.
    source: {document: b720b-model-report, section: AIRCRAFT DESCRIPTION, text: no ground procedure given}
    provenance: estimated
    basis: >-
      Five degrees: far off the centreline the lateral term alone would turn the aircraft across the
      runway at speed (a hostile test touched down 1,088 ft off and steered to 39 deg); a pilot
      converges gently and accepts the time it takes.
    reference: estimated from rollout practice
    value: 5.0
    unit: deg

  - id: rollout_steer_heading_gain
    kind: constant
    doc: Nose-wheel steering per degree of heading away from the runway heading (+ nose right steers left).
    source: {document: b720b-model-report, section: AIRCRAFT DESCRIPTION, text: no ground procedure given}
    provenance: estimated
    basis: >-
      One degree of steering per degree of heading error: it takes out the touchdown crab in a few
      seconds; with the cross gain it makes the path a damped return to the centreline.
    reference: tuned in tests/runtime/sim/rollout_test.cc
    value: 1.0
    unit: deg/deg

  - id: rollout_steer_yaw_rate_gain
    kind: constant
    doc: "Nose-wheel steering per deg/s of yaw rate (+ yawing right steers left), the heading loop's damping."
    source: {document: b720b-model-report, section: AIRCRAFT DESCRIPTION, text: no ground procedure given}
    provenance: estimated
    basis: >-
      Half a degree per deg/s damps the heading response of the loaded nose wheel and rudder, whose
      side force saturates at rollout speeds (the pure heading loop overshoots without it).
    reference: tuned in tests/runtime/sim/rollout_test.cc
    value: 0.5
    unit: deg/degps

  - id: rollout_rudder_per_steer
    kind: constant
    doc: >-
      Rudder per degree of steering command (the pilot's pedals move rudder and nose wheel together;
      the rudder does the work at speed, the nose wheel as the aircraft slows).
    source: {document: b720b-model-report, section: AIRCRAFT DESCRIPTION, text: no ground procedure given}
    provenance: estimated
    basis: >-
      Three degrees of rudder per degree of nose wheel: the full 7 deg of pedal steering goes with
      21 deg of rudder, near the rudder's 25 deg travel, as the pedals drive both on the 707 family.
    reference: tables/controls/rudder.yaml (travel); tuned in tests/runtime/sim/rollout_test.cc
    value: 3.0
    unit: deg/deg

  - id: rollout_steer_limit
    kind: constant
    doc: Largest nose-wheel steering the rollout law commands (the tiller goes further at taxi speed).
    source: {document: b720b-model-report, section: AIRCRAFT DESCRIPTION, text: no ground procedure given}
    provenance: estimated
    basis: >-
      Rudder-pedal steering authority of transports is a few degrees (about 7 deg on the 707 family);
      the full tiller range is for taxiing.
    reference: estimated from transport practice
    value: 7.0
    unit: deg

  - id: rollout_stop_ground_speed
    kind: constant
    doc: Ground speed below which the aircraft counts as stopped (simulation.stop = stopped ends the run).
    source: {document: b720b-model-report, section: AIRCRAFT DESCRIPTION, text: no ground procedure given}
    provenance: estimated
    basis: "A walking pace: the landing roll is over."
    reference: estimated
    value: 3.0
    unit: kt

  - id: rollout_min_airspeed
    kind: constant
    doc: >-
      Airspeed below which a run on the ground ends: the state carries V, alpha and beta relative to
      the air, which are singular as the airspeed goes to zero.
    source: {document: b720b-model-report, section: EQUATIONS, text: "translational equations in wind axes (V, alpha, beta)"}
    provenance: estimated
    basis: >-
      Two knots (3.4 ft/s) keeps 1/V and 1/(u^2 + w^2) of the wind-axis force equations finite and
      the 100 Hz step stable (tests/runtime/sim/rollout_test.cc rolls to it in calm air), and lies
      below rollout_stop_ground_speed, so in calm air a rollout reaches "stopped" first. In a
      tailwind the airspeed passes zero while the aircraft still rolls: the run then ends early and
      says so.
    reference: report EQUATIONS (wind-axis force equations)
    value: 2.0
    unit: kt

  - id: rollout_wheel_bank_gain
    kind: constant
    doc: Wheel per degree of bank on the rollout (+ bank right asks for left wheel).
    source: {document: b720b-model-report, section: AIRCRAFT DESCRIPTION, text: no ground procedure given}
    provenance: estimated
    basis: >-
      Addition beyond the report (its crew procedure ends at touchdown). The crew holds the wings
      level with the wheel after the contact: in 25 kt across, with the wheel left centred, the
      nose wheel's alignment to the runway put 8 deg of slip on the aircraft, its dihedral effect
      rolled it 5 deg on the struts and a nacelle struck 1.5 s after the contact. 20 deg of wheel
      per deg (8 until the landing window was flown by this crew, issue 24): with 8 and the
      sideslip term at 20 the wheel went full into the wind, the spoilers on that side opened and
      the aircraft rolled 5 deg onto its upwind main gear and inboard nacelle 2 s after the
      contact (25 kt crosswind, 100 runs of limit_conditions' two crosswind points with stop:
      stopped and the align from 40 ft: 12 crashed -> 1, none on a nacelle).
    reference: addition beyond the report; FAA-H-8083-3 crosswind rollout (aileron into the wind)
    value: 20.0
    unit: deg/deg
    min: 0.0
    max: 40.0

  - id: rollout_wheel_roll_rate_gain
    kind: constant
    doc: Wheel per deg/s of roll rate on the rollout.
    source: {document: b720b-model-report, section: AIRCRAFT DESCRIPTION, text: no ground procedure given}
    provenance: estimated
    basis: "Addition beyond the report: 0.4 of the bank gain in seconds (8 deg/deg/s, 4 before issue 24's landing-window change), damping the roll on the struts."
    reference: addition beyond the report
    value: 8.0
    unit: deg/degps
    min: 0.0
    max: 40.0

  - id: rollout_wheel_sideslip_gain
    kind: constant
    doc: >-
      Wheel per degree of sideslip on the rollout (+ sideslip, the wind from the right, asks for
      right wheel: into the wind).
    source: {document: b720b-model-report, section: AIRCRAFT DESCRIPTION, text: no ground procedure given}
    provenance: estimated
    basis: >-
      Addition beyond the report. The wheel into the wind as the slip builds, not once it has
      rolled the aircraft, but a quarter of the bank gain: 5 deg of wheel per degree (20 until
      issue 24's landing window: the whole 120 deg wheel at 6 deg of slip laid the upwind inboard
      nacelle on the runway, see rollout_wheel_bank_gain), so that the wings are held level and
      1 deg of bank balances 4 deg of slip.
    reference: addition beyond the report; FAA-H-8083-3 crosswind rollout (aileron into the wind)
    value: 5.0
    unit: deg/deg
    min: 0.0
    max: 60.0

  - id: rollout_lateral_max
    kind: constant
    doc: >-
      Campaign rollout criterion rollout_max_lateral_offset_ft: the cg's largest distance from the
      centreline on the ground, from the contact to the stop (judged only on runs that roll out,
      simulation.stop: stopped or duration).
    source: {document: b720b-model-report, section: AIRCRAFT DESCRIPTION, text: no ground procedure given}
    provenance: estimated
    basis: >-
      Addition beyond the report (it ends at touchdown). 27 ft, issue 24's rollout requirement and
      the touchdown box's lateral half-width (landing.yaml touchdown_lateral_max, AC 120-28D
      practice as recalled, public-facts.md section 12); an average-risk criterion like the box's
      (met at 95 %): the limit event on the ground is the outboard wheel near the edge
      (outboard_gear_edge_margin) and leaving the runway (rollout_left_runway_max).
    reference: tables/ground/landing.yaml touchdown_lateral_max; public-facts.md section 12
    value: 27.0
    min: 0.0
    max: 150.0
    unit: ft
    probability: {kind: average, outside_at_most: 0.05}

  - id: rollout_left_runway_max
    kind: constant
    doc: >-
      Campaign rollout criterion rollout_left_runway: 1 when the cg was on the ground outside the
      paved runway (off a side or past the far end, the scenario's runway) at any moment of the
      rollout, else 0; at most this.
    source: {document: b720b-model-report, section: AIRCRAFT DESCRIPTION, text: no ground procedure given}
    provenance: estimated
    basis: >-
      Addition beyond the report. A runway excursion is a limit event, to be shown improbable at
      about 1e-6 as the outboard gear beyond the edge is at touchdown (public-facts.md section 12).
    reference: public-facts.md section 12; ils::OnRunway (the paved rectangle)
    value: 0.0
    min: 0.0
    max: 1.0
    unit: "1"
    probability: {kind: limit, outside_at_most: 1.0e-6}

  - id: rollout_steer_integral_rate
    kind: constant
    doc: >-
      The centreline's integral on the rollout: the heading command grows by this times the
      lateral term (rollout_steer_cross_gain over the heading gain, times the offset) a second,
      once the nose gear is on the runway and the yaw rate is within rollout_steer_integral_gate
      (the inverse of the integral time).
    source: {document: b720b-model-report, section: AIRCRAFT DESCRIPTION, text: no ground procedure given}
    provenance: estimated
    basis: >-
      Addition beyond the report (issue 24 item 5). In 25 kt across, the fin's weathervaning needs
      a steady pedal, which the proportional law pays for with a steady offset (12.7 ft at the stop,
      rollout_crosswind.yaml seed 720, docs/rollout.md); 0.2 1/s (an integral time of 5 s) takes
      most of it out within the ~28 s roll (0.1: 8.2 ft left at 0.05 deg/ft). Gated on the heading
      settled so that the decrab of a crabbed touchdown does not wind it up; bounded by
      rollout_steer_integral_limit. An integral over the distance rolled instead of time (its rate
      at 100 kt) did worse: 7.1/7.9 ft at the stop, 18.2 ft in RolloutTest's crabbed touchdown.
    reference: addition beyond the report; tuned on rollout_crosswind.yaml seed 720 (docs/rollout.md)
    value: 0.2
    min: 0.0
    max: 1.0
    unit: 1/s

  - id: rollout_steer_integral_limit
    kind: constant
    doc: Largest heading command the rollout's centreline integral gives (either way).
    source: {document: b720b-model-report, section: AIRCRAFT DESCRIPTION, text: no ground procedure given}
    provenance: estimated
    basis: >-
      Addition beyond the report. 0.75 deg: at 2 deg and 1 deg the integral wound up while
      RolloutTest's crabbed touchdown (15 kt across) drifted back from 20 ft and overshot to 6.7
      and 5.1 ft at the stop (the test holds 5 ft); 0.75 deg passes it (the stop in 25 kt across
      is then -2.97/+3.28 ft mean, seed 720, against -1.94/+2.35 at 1 deg).
    reference: addition beyond the report
    value: 0.75
    min: 0.0
    max: 5.0
    unit: deg

  - id: rollout_steer_integral_gate
    kind: constant
    doc: >-
      The centreline integral runs only while the yaw rate is within this (the heading settled)
      and the nose gear is down.
    source: {document: b720b-model-report, section: AIRCRAFT DESCRIPTION, text: no ground procedure given}
    provenance: estimated
    basis: >-
      Addition beyond the report. 0.5 deg/s: the decrab of a 4-12 deg touchdown crab turns the
      nose at 1-4 deg/s, outside it. Not a gate on the heading error: in 25 kt across the rollout
      holds 1-2 deg of heading into the wind with the track on the runway (the tyres' slip), so a
      1 deg gate on the heading error against its command never opened (seed 720: the stop's
      offset 12.75 -> 11.93 ft, docs/rollout.md).
    reference: addition beyond the report
    value: 0.5
    min: 0.0
    max: 10.0
    unit: degps

  - id: rollout_stopped_on_runway_min
    kind: constant
    doc: >-
      Campaign rollout criterion rollout_stopped_on_runway: 1 when the aircraft came to a stop
      (rollout_stop_ground_speed) on the paved runway, after no excursion, and the run ended with no
      strike (no airframe point on the runway, no oleo on its stop), else 0; at least this. A
      rollout that ends in a strike, leaves the runway, or ends before the stop (the air-relative
      floor, rollout_min_airspeed, or the end of simulation.duration_s) fails it.
    source: {document: b720b-model-report, section: AIRCRAFT DESCRIPTION, text: no ground procedure given}
    provenance: estimated
    basis: >-
      Addition beyond the report (issue 24 item 5, "to a stop"). Before it, a rollout that struck
      its tail at walking pace passed every rollout criterion (none of its offsets or clearances
      had been reached before the strike ended the run). A strike or an excursion is a limit
      event, shown improbable at about 1e-6 like rollout_left_runway_max (public-facts.md
      section 12).
    reference: public-facts.md section 12; sim::Rollout::stopped_on_runway (contact.cc)
    value: 1.0
    min: 0.0
    max: 1.0
    unit: "1"
    probability: {kind: limit, outside_at_most: 1.0e-6}
