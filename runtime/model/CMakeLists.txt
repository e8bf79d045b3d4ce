# SPDX-License-Identifier: MIT
# The composed aircraft model (the equations of motion), the environment it sees, its options, the integrator.
b720_floor(model
  SOURCES src/aircraft_model.cc src/integrator.cc
  DEPENDS b720_atmosphere b720_aero b720_engine b720_aircraft b720_fcs b720_ground b720_environment b720_state b720_core b720_tables)
