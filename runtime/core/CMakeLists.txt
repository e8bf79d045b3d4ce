# SPDX-License-Identifier: MIT
# Units, the rigid body and its sines, the float mode, and one of each helper (number formatting,
# UTF-8, the bounded file reader, the stop signals): what every floor may use.
b720_floor(core
  SOURCES src/format.cc src/read_file.cc src/signals.cc src/utf8.cc
  DEPENDS )
