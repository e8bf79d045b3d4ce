// SPDX-License-Identifier: MIT
#include "b720/cli/terminal_text.h"

namespace b720::cli {
namespace {

enum class Seq { kValid, kInvalid, kUnfinished };

struct Decoded {
  Seq seq;
  std::size_t len;  ///< bytes of a valid sequence
};

// Well-formed UTF-8 (Unicode 15, table 3-7): the second byte's range depends on the first, which
// rules out overlong forms, surrogates and code points above U+10FFFF.
Decoded Decode(std::string_view s, std::size_t i) {
  const auto b = [&](std::size_t k) { return static_cast<unsigned char>(s[k]); };
  const unsigned c = b(i);
  if (c < 0x80) return {Seq::kValid, 1};
  std::size_t len = 0;
  unsigned lo = 0x80, hi = 0xBF;
  if (c >= 0xC2 && c <= 0xDF) len = 2;
  else if (c == 0xE0) len = 3, lo = 0xA0;
  else if (c >= 0xE1 && c <= 0xEC) len = 3;
  else if (c == 0xED) len = 3, hi = 0x9F;
  else if (c >= 0xEE && c <= 0xEF) len = 3;
  else if (c == 0xF0) len = 4, lo = 0x90;
  else if (c >= 0xF1 && c <= 0xF3) len = 4;
  else if (c == 0xF4) len = 4, hi = 0x8F;
  else return {Seq::kInvalid, 0};
  for (std::size_t k = 1; k < len; ++k) {
    if (i + k >= s.size()) return {Seq::kUnfinished, 0};
    const unsigned t = b(i + k);
    if (t < (k == 1 ? lo : 0x80) || t > (k == 1 ? hi : 0xBF)) return {Seq::kInvalid, 0};
  }
  return {Seq::kValid, len};
}

void AppendHex(std::string* out, unsigned char c) {
  static constexpr char kHex[] = "0123456789abcdef";
  *out += "\\x";
  *out += kHex[c >> 4];
  *out += kHex[c & 0xF];
}

// Escapes text[0, end) into *out; returns where an unfinished sequence starts (or end).
std::size_t Escape(std::string_view text, bool keep_newlines, bool finish, std::string* out) {
  std::size_t i = 0;
  while (i < text.size()) {
    const auto c = static_cast<unsigned char>(text[i]);
    const Decoded d = Decode(text, i);
    if (d.seq == Seq::kUnfinished && !finish) return i;
    if (d.seq != Seq::kValid) {
      AppendHex(out, c);
      ++i;
    } else if (d.len == 1) {
      if ((c < 0x20 && !(keep_newlines && c == '\n')) || c == 0x7F) AppendHex(out, c);
      else *out += static_cast<char>(c);
      ++i;
    } else if (c == 0xC2 && static_cast<unsigned char>(text[i + 1]) <= 0x9F) {
      // U+0080..U+009F: C1 controls (0x9B is CSI on terminals that read them).
      AppendHex(out, c);
      AppendHex(out, static_cast<unsigned char>(text[i + 1]));
      i += 2;
    } else {
      out->append(text.substr(i, d.len));
      i += d.len;
    }
  }
  return i;
}

}  // namespace

std::string EscapeForTerminal(std::string_view text, bool keep_newlines) {
  std::string out;
  out.reserve(text.size());
  Escape(text, keep_newlines, /*finish=*/true, &out);
  return out;
}

TerminalSafeBuf::~TerminalSafeBuf() {
  Forward(/*all=*/true);
  target_->pubsync();
}

TerminalSafeBuf::int_type TerminalSafeBuf::overflow(int_type c) {
  if (traits_type::eq_int_type(c, traits_type::eof())) return traits_type::not_eof(c);
  pending_ += traits_type::to_char_type(c);
  if (pending_.back() == '\n') Forward(false);
  return c;
}

std::streamsize TerminalSafeBuf::xsputn(const char* s, std::streamsize n) {
  pending_.append(s, static_cast<std::size_t>(n));
  if (pending_.find('\n') != std::string::npos) Forward(false);
  return n;
}

int TerminalSafeBuf::sync() {
  Forward(false);
  return target_->pubsync();
}

void TerminalSafeBuf::Forward(bool all) {
  std::string out;
  const std::size_t done = Escape(pending_, /*keep_newlines=*/true, all, &out);
  target_->sputn(out.data(), static_cast<std::streamsize>(out.size()));
  pending_.erase(0, done);
}

}  // namespace b720::cli
