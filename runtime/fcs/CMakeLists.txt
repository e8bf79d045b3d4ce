# SPDX-License-Identifier: MIT
# The manual flight-control system: linkages, tabs, hinge moments, boost, control forces.
b720_floor(fcs
  SOURCES src/flight_controls.cc
  DEPENDS b720_state b720_core b720_tables)
