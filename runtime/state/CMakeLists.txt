# SPDX-License-Identifier: MIT
# The state vector, the controls, the air disturbance and the per-step outputs.
b720_floor(state
  DEPENDS b720_core b720_tables)
