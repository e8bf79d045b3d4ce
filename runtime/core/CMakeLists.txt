# SPDX-License-Identifier: MIT
# Units, the rigid body and its sines, the float mode: what every floor may use.
b720_floor(core
  SOURCES src/format.cc src/read_file.cc src/signals.cc src/utf8.cc
  DEPENDS )
