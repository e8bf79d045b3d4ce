// SPDX-License-Identifier: MIT
#include "b720/cli/terminal_text.h"

#include "b720/core/utf8.h"

namespace b720::cli {
namespace {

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
    const core::Utf8Sequence d = core::DecodeUtf8(text, i);
    if (d.kind == core::Utf8::kUnfinished && !finish) return i;
    if (d.kind != core::Utf8::kValid) {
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
