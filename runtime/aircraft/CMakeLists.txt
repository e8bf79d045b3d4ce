# SPDX-License-Identifier: MIT
# The loaded aircraft (mass properties) and the model's physical domain.
b720_floor(aircraft
  SOURCES src/mass_properties.cc src/model_domain.cc
  DEPENDS b720_state b720_core b720_tables)
