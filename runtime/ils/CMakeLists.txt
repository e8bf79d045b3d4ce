# SPDX-License-Identifier: MIT
# The ILS: localizer and glide-slope geometry, markers, receiver signals; the approach sensors'
# error models (radio altimeter, ILS receiver, beam bends), whose noise is environment's.
b720_floor(ils
  SOURCES src/ils.cc src/sensor_errors.cc
  DEPENDS b720_core b720_tables b720_environment)
# The sensor noise must be bit-identical everywhere, as the turbulence's: no FMA contraction.
set_source_files_properties(src/sensor_errors.cc PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
