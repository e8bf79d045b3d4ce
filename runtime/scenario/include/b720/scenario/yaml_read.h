// SPDX-License-Identifier: MIT
#pragma once

// The one YAML reader the scenario and campaign loaders share: a located failure, the checks of
// a mapping's keys, and locale-independent numbers. Every refusal carries the node's mark, so the
// loaders report file:line:column.

#include <set>
#include <string>

#include <yaml-cpp/yaml.h>

namespace b720::yamlread {

/// A refusal at `mark`; `key` names what was being read (the scenario loader shows it).
struct Fail {
  YAML::Mark mark;
  std::string key, message;
};

[[noreturn]] void Throw(const YAML::Node& n, const std::string& key, const std::string& message);

/// "a list", "a mapping", "'text'", "nothing": what a node is, for messages.
[[nodiscard]] std::string Got(const YAML::Node& n);

enum class Values { kAny, kPresent };

/// Refuses a node that is not a mapping, a key that is not a word, a key given twice (yaml-cpp
/// keeps the first of two equal keys and drops the second without a word) and a key not in
/// `allowed`; with Values::kPresent also a key with no value.
void Keys(const YAML::Node& n, const std::string& what, const std::set<std::string>& allowed, Values values = Values::kAny);

/// Locale-independent number parsing (yaml-cpp's own conversion follows the global C++ locale, so
/// a host program with a decimal-comma locale would misread "0.4"). One leading '+' is taken.
[[nodiscard]] bool ParseNumber(const std::string& text, double* v);

}  // namespace b720::yamlread
