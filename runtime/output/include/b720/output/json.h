// SPDX-License-Identifier: MIT
#pragma once

// Minimal JSON writer for the CLI's machine-readable output (summaries, trim, linearize).
// Numbers are written shortest round-trip; NaN and infinities become null.

#include <string>
#include <string_view>

#include "b720/core/format.h"

namespace b720::sim {

class JsonWriter {
 public:
  JsonWriter& BeginObject();
  JsonWriter& EndObject();
  JsonWriter& BeginArray();
  JsonWriter& EndArray();
  JsonWriter& Key(std::string_view k);
  JsonWriter& Value(double v);
  JsonWriter& Value(int v);
  JsonWriter& Value(long v);
  JsonWriter& Value(unsigned long v);  ///< a 64-bit seed, exactly
  JsonWriter& Value(bool v);
  JsonWriter& Value(std::string_view s);
  /// String literals are text, never bool.
  JsonWriter& Value(const char* s) { return Value(std::string_view(s)); }
  JsonWriter& Null();
  const std::string& str() const { return out_; }

 private:
  void Sep();
  std::string out_;
  bool need_comma_ = false;
};


}  // namespace b720::sim
