# SPDX-License-Identifier: MIT
# The three-axis autopilot and its mode logic (Table 23).
b720_floor(autopilot
  SOURCES src/autopilot.cc src/mode_logic.cc src/approach_guard.cc src/approach_gates.cc src/landing_monitor.cc src/flare_law.cc src/align.cc src/glideslope_damper.cc src/localizer_blend.cc src/thrust_pitch.cc
  DEPENDS b720_ils b720_core b720_tables)
