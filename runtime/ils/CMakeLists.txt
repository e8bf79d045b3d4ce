# SPDX-License-Identifier: MIT
# The ILS: localizer and glide-slope geometry, markers, receiver signals.
b720_floor(ils
  SOURCES src/ils.cc
  DEPENDS b720_core b720_tables)
