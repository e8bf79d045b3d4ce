name: glideslope_capture
description: Level at 2,000 ft below the glide slope 9 nmi out in LOCALIZER + ALT HOLD + GS AUTO; GS track must engage at the centreline.
initial:
  trim: {altitude_ft: 2000, keas: 160, flaps_deg: 30, gear: down}
  north_ft: -54684
environment:
  runway: {threshold_north_ft: 0, threshold_east_ft: 0, heading_deg: 0, length_ft: 10000, elevation_ft: 0}
simulation: {duration_s: 120, rate_hz: 100, output_rate_hz: 10, controls: cockpit}
pilot: {speed_hold_keas: 160}
events:
  - when: {t_s: 0}
    do: [{engage: [pitch, roll, yaw]}, {select: localizer}, {select: alt_hold}, {select: gs_auto}]
