name: approach
description: >-
  The report's typical approach (APPROACH AND LANDING MODE DESCRIPTION, Figure 68), flown by the
  autopilot with the scenario pilot on the throttles and configuration. Cruise at 20,000 ft,
  Mach 0.4, 50 nmi from touchdown on the extended centreline; descent with speed brakes on a
  planned path to 3,000 ft at 95,000 ft (15.6 nmi) from the threshold; level in ALT HOLD at 180 KEAS; flaps 30, gear; GS AUTO captures the glide slope at its
  centreline; flaps 50 and 140 KEAS at the outer marker; flare at the inner marker; touchdown.
  Speeds: the report's 340 KIAS cruise is Mach 0.77 at 20,000 ft, outside the model's Mach 0.4
  limit, so cruise is Mach 0.4 (179 KEAS). Its 200 KIAS with flaps 30 and 190 KIAS with flaps 50
  would need alpha below 0 deg (outside the 0-10 deg envelope); flaps 30 is flown at 180 KEAS and
  the flaps-50 approach at 140 KEAS.
golden:
  default: {abs: 1.0e-6, rel: 1.0e-6}
initial:
  trim: {altitude_ft: 20000, mach: 0.4, flaps_deg: 0, gear: up, heading_deg: 0}
  north_ft: -303805.0   # 50 nmi before the threshold
environment:
  runway: {threshold_north_ft: 0, threshold_east_ft: 0, heading_deg: 0, length_ft: 10000, elevation_ft: 0}
simulation: {duration_s: 1800, rate_hz: 100, output_rate_hz: 10, controls: cockpit}
# Speeds for 185,000 lb (Vref goes with sqrt(weight)); the retard at retard.yaml's height of main
# gear, idle at the contact (until issue 24 an `altitude_below_ft: 50` throttle event).
pilot: {speed_hold_keas: 179, speeds_at_weight_lbf: 185000, retard: {}}
events:
  - when: {t_s: 0}
    do: [{engage: [pitch, roll, yaw]}, {select: localizer}]
  # The pilot flies a planned path (through the autopilot's pitch command) to 3,000 ft at
  # 95,000 ft from the threshold, so the descent ends where it should in any wind; speed brakes
  # 40 hold the speed near 180 KEAS at idle on the 4.8 deg path. Level, the pilot selects ALT HOLD.
  - when: {t_s: 20}
    do: [{airbrake_deg: 40}, {descent: {to_altitude_ft: 3000, at_range_ft: 95000}}]
  - when: {mode_engaged: altitude_hold}
    do: [{airbrake_deg: 0}, {speed_keas: 180}, {select: gs_auto}]
  - when: {range_to_threshold_below_ft: 85000}
    do: [{flaps_deg: 30}]
  - when: {range_to_threshold_below_ft: 72000}
    do: [{gear: down}]
  - when: {marker: outer}
    do: [{flaps_deg: 50}, {speed_keas: 140}]
