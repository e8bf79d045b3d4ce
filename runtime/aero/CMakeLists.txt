# SPDX-License-Identifier: MIT
# The aerodynamic coefficients (the build-ups of Tables 4-9) at an aero condition.
b720_floor(aero
  SOURCES src/coefficients.cc
  DEPENDS b720_core b720_tables)
