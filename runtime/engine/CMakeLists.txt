# SPDX-License-Identifier: MIT
# The JT3D engines: thrust, spool, windmilling.
b720_floor(engine
  SOURCES src/engines.cc
  DEPENDS b720_core b720_tables)
