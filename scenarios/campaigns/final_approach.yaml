name: final_approach
description: >-
  The base of the autoland campaign: the last 13 nmi of scenarios/approach.yaml. Level at 3,000 ft
  in ALT HOLD, 80,000 ft before the threshold on the extended centreline, flaps 30 at 180 KEAS
  under LOCALIZER with GS AUTO selected; gear down at 72,000 ft, flaps 50 and 140 KEAS at the
  glide-slope capture (a stabilised approach), glide slope from its centreline, flare, the
  autopilot's runway align below 20 ft, touchdown. The campaign disperses the loading, the wind with its log profile, the Dryden
  turbulence, the temperature and the ILS beam errors (scenarios/campaigns/autoland.yaml). The
  cruise and descent of the full approach are left out: they cost two thirds of the run and
  the touchdown statistics do not see them (the planned descent ends on this state whatever the
  wind: docs/autoland.md).
initial:
  trim: {altitude_ft: 3000, keas: 180, flaps_deg: 30, gear: up, heading_deg: 0, weight_lbf: 185000, cg_mac: 0.25}
  north_ft: -80000
  east_ft: 0
environment:
  runway: {threshold_north_ft: 0, threshold_east_ft: 0, heading_deg: 0, length_ft: 10000, elevation_ft: 0}
  wind_speed_kt: 0
  wind_from_deg: 0
  wind_shear: {model: log}
  turbulence: {model: dryden, w20_kt: 15}
  isa_deviation_degC: 0
  ils: {localizer_offset_ft: 0, glideslope_angle_error_deg: 0}
simulation: {duration_s: 600, rate_hz: 100, output_rate_hz: 10, controls: cockpit}
# The pilot's retard (issue 24): the speed hold keeps the throttles to the retard height of main
# gear (tables/autopilot/retard.yaml), then they close to idle at the rate that reaches idle at the
# contact. Until issue 24 a `altitude_below_ft: 50` event (about 37 ft of gear height) chopped them.
# The autopilot's runway align (align.yaml), not the pilot's decrab: with the landing window flown
# by the rollout crew, the default campaign (seed 720, 1,000 runs) went 789/201/10 with the align
# (0 nacelle strikes, 45 lateral failures) against 746/241/13 with the pilot's decrab at 20 ft
# (4 nacelle strikes, 108 lateral failures; docs/autoland.md "Align and rollout").
pilot: {speed_hold_keas: 180, speeds_at_weight_lbf: 185000, retard: {}}
events:
  - when: {t_s: 0}
    do: [{engage: [pitch, roll, yaw]}, {select: localizer}, {select: alt_hold}, {select: gs_auto}]
  - when: {range_to_threshold_below_ft: 72000}
    do: [{gear: down}]
  # Landing configuration at the glide-slope capture (a stabilised approach), not at the outer
  # marker as the report's typical approach and approach.yaml do: configuring at 1,650 ft left
  # a 100 ft path transient that the glide-slope loop carried into the flare. On 200 runs of
  # the campaign: crashes 21 -> 7, mean largest deviation below 1,000 ft 126 -> 60 ft.
  - when: {mode_engaged: glideslope}
    do: [{flaps_deg: 50}, {speed_keas: 140}]
