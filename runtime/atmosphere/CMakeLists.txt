# SPDX-License-Identifier: MIT
# US 1976 air data.
b720_floor(atmosphere
  SOURCES src/air_data.cc
  DEPENDS b720_core b720_tables)
