// SPDX-License-Identifier: MIT
#include "b720/scenario/yaml_read.h"

#include <charconv>
#include <map>

namespace b720::yamlread {

void Throw(const YAML::Node& n, const std::string& key, const std::string& message) { throw Fail{n.Mark(), key, message}; }

std::string Got(const YAML::Node& n) {
  if (n.IsSequence()) return "a list";
  if (n.IsMap()) return "a mapping";
  if (n.IsScalar()) return "'" + n.Scalar() + "'";
  return "nothing";
}

void Keys(const YAML::Node& n, const std::string& what, const std::set<std::string>& allowed, Values values) {
  if (!n.IsMap()) Throw(n, what, what + " must be a mapping (got " + Got(n) + ")");
  std::map<std::string, YAML::Mark> seen;
  for (const auto& kv : n) {
    if (!kv.first.IsScalar()) throw Fail{kv.first.Mark(), what, "a key of " + what + " must be a word (got " + Got(kv.first) + ")"};
    const std::string k = kv.first.Scalar();
    if (const auto it = seen.find(k); it != seen.end()) {
      throw Fail{kv.first.Mark(), k, "duplicate key '" + k + "' in " + what + " (first at line " + std::to_string(it->second.line + 1) +
                                         ", column " + std::to_string(it->second.column + 1) + ")"};
    }
    seen.emplace(k, kv.first.Mark());
    if (!allowed.count(k)) {
      std::string list;
      for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
      throw Fail{kv.first.Mark(), k, "unknown key '" + k + "' in " + what + " (allowed: " + list + ")"};
    }
    if (values == Values::kPresent && kv.second.IsNull()) throw Fail{kv.first.Mark(), k, "'" + k + "' in " + what + " has no value"};
  }
}

bool ParseNumber(const std::string& text, double* v) {
  const char* first = text.data();
  const char* last = text.data() + text.size();
  if (first != last && *first == '+') ++first;
  if (first != last && (*first == '+' || *first == '-') && first != text.data()) return false;  // "+-5" is not a number
  const auto r = std::from_chars(first, last, *v);
  return r.ec == std::errc() && r.ptr == last;
}

}  // namespace b720::yamlread
