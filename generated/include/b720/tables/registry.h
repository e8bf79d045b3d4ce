// -----------------------------------------------------------------------------
// GENERATED FILE - DO NOT EDIT.   Regenerate: python3 -m b720gen --write
// Source: tables/**/*.yaml   Template: registry.h.jinja   b720gen 1.0 / schema 1
// -----------------------------------------------------------------------------
// SPDX-License-Identifier: MIT
#pragma once

// Id -> function table for tools (b720 coeff, b720 data). Not for the simulation
// hot path: the runtime calls the typed functions in the concern headers directly.

#include <span>
#include <string_view>

namespace b720::tables {

struct RegistryInput {
  const char* name;  ///< bare name as in the YAML
  const char* unit;
  double lo;  ///< table range or formula domain
  double hi;
};

struct RegistryEntry {
  const char* id;
  const char* kind;  ///< constant | table | formula | linkage
  const char* cpp_name;
  const char* unit;  ///< unit of the result
  const char* provenance;  ///< report | erratum | estimated
  const char* source;
  const char* file;
  const char* doc;
  std::span<const RegistryInput> inputs;
  double (*eval)(const double* args);  ///< args in the order of inputs
};

struct ProvenanceCounts {
  int report;
  int erratum;
  int estimated;
};

/// Every entry, in file then YAML order.
[[nodiscard]] std::span<const RegistryEntry> AllEntries() noexcept;
/// The entry with this id, or nullptr.
[[nodiscard]] const RegistryEntry* FindEntry(std::string_view id) noexcept;
[[nodiscard]] ProvenanceCounts CountProvenance() noexcept;

}  // namespace b720::tables
