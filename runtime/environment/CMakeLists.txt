# SPDX-License-Identifier: MIT
# The mean wind field, discrete gusts and Dryden turbulence.
b720_floor(environment
  SOURCES src/gust.cc src/turbulence.cc src/wind_field.cc
  DEPENDS b720_core b720_tables)
# The turbulence noise must be bit-identical everywhere: no FMA contraction.
set_source_files_properties(src/turbulence.cc PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
