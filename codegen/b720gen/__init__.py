"""b720gen: validates tables/*.yaml and emits generated C++ for the b720 simulation."""

GENERATOR_VERSION = "1.0"
# Bump when the shape of generated headers changes; the C++ side checks it with static_assert.
SCHEMA_VERSION = 1
