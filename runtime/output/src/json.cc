// SPDX-License-Identifier: MIT
#include "b720/output/json.h"

#include "b720/core/utf8.h"

#include <charconv>
#include <cmath>
#include <cstdio>

namespace b720::sim {

void JsonWriter::Sep() {
  if (need_comma_) out_ += ',';
  need_comma_ = true;
}

JsonWriter& JsonWriter::BeginObject() {
  Sep();
  out_ += '{';
  need_comma_ = false;
  return *this;
}
JsonWriter& JsonWriter::EndObject() {
  out_ += '}';
  need_comma_ = true;
  return *this;
}
JsonWriter& JsonWriter::BeginArray() {
  Sep();
  out_ += '[';
  need_comma_ = false;
  return *this;
}
JsonWriter& JsonWriter::EndArray() {
  out_ += ']';
  need_comma_ = true;
  return *this;
}
JsonWriter& JsonWriter::Key(std::string_view k) {
  Value(k);
  out_ += ':';
  need_comma_ = false;
  return *this;
}
JsonWriter& JsonWriter::Value(double v) {
  Sep();
  out_ += core::FormatNumber(v);
  return *this;
}
JsonWriter& JsonWriter::Value(int v) {
  Sep();
  out_ += std::to_string(v);
  return *this;
}
JsonWriter& JsonWriter::Value(long v) {
  Sep();
  out_ += std::to_string(v);
  return *this;
}
JsonWriter& JsonWriter::Value(unsigned long v) {
  Sep();
  out_ += std::to_string(v);
  return *this;
}
JsonWriter& JsonWriter::Value(bool v) {
  Sep();
  out_ += v ? "true" : "false";
  return *this;
}
JsonWriter& JsonWriter::Null() {
  Sep();
  out_ += "null";
  return *this;
}

JsonWriter& JsonWriter::Value(std::string_view s) {
  Sep();
  out_ += '"';
  for (std::size_t i = 0; i < s.size();) {
    const char c = s[i];
    if (c == '"' || c == '\\') {
      out_ += '\\';
      out_ += c;
      ++i;
    } else if (static_cast<unsigned char>(c) < 0x20) {
      char b[8];
      std::snprintf(b, sizeof(b), "\\u%04x", c);
      out_ += b;
      ++i;
    } else if (const core::Utf8Sequence d = core::DecodeUtf8(s, i); d.kind == core::Utf8::kValid) {
      out_.append(s.data() + i, d.len);
      i += d.len;
    } else {
      // A byte that is not UTF-8 (a file name can hold any): JSON text must be Unicode, so it
      // becomes U+FFFD, one per byte.
      out_ += "\\ufffd";
      ++i;
    }
  }
  out_ += '"';
  return *this;
}

}  // namespace b720::sim
