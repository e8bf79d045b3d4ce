// SPDX-License-Identifier: MIT
#pragma once

// Text from the user (ids, paths, option values, scenario strings) echoed on a terminal: a
// control character in it must not reach the terminal raw, where it could move the cursor,
// recolour or retitle the window, or forge a line. Escaped bytes are written as \xNN.

#include <ostream>
#include <streambuf>
#include <string>
#include <string_view>

namespace b720::cli {

/// `text` safe to print: every C0 control (with newline unless `keep_newlines`), DEL, every C1
/// control (U+0080..U+009F) and every byte not part of well-formed UTF-8 becomes `\xNN`, one
/// per byte; printable ASCII and well-formed UTF-8 are kept as they are.
[[nodiscard]] std::string EscapeForTerminal(std::string_view text, bool keep_newlines = false);

/// Forwards to another stream buffer what is written to it, escaped as EscapeForTerminal with
/// newlines kept. Text is passed on at each newline, sync and at destruction; an unfinished
/// UTF-8 sequence at the end waits for its next bytes, so a sequence split across writes is
/// judged whole (at destruction it is escaped).
class TerminalSafeBuf : public std::streambuf {
 public:
  explicit TerminalSafeBuf(std::streambuf* target) : target_(target) {}
  ~TerminalSafeBuf() override;
  TerminalSafeBuf(const TerminalSafeBuf&) = delete;
  TerminalSafeBuf& operator=(const TerminalSafeBuf&) = delete;

 protected:
  int_type overflow(int_type c) override;
  std::streamsize xsputn(const char* s, std::streamsize n) override;
  int sync() override;

 private:
  /// Passes on the pending text; keeps an unfinished UTF-8 sequence at its end unless `all`.
  void Forward(bool all);
  std::streambuf* target_;
  std::string pending_;
};

}  // namespace b720::cli
