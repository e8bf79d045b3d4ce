// SPDX-License-Identifier: MIT
// Escaping user text for the terminal: C0, DEL, C1 and malformed UTF-8 become \xNN; printable
// text and well-formed UTF-8 pass; the stream filter judges a sequence split across writes whole.

#include "b720/cli/terminal_text.h"

#include <ostream>
#include <sstream>

#include <gtest/gtest.h>

namespace {

using b720::cli::EscapeForTerminal;
using b720::cli::TerminalSafeBuf;

TEST(EscapeForTerminalTest, EscapesControlCharacters) {
  EXPECT_EQ(EscapeForTerminal("\x1b[31mred"), "\\x1b[31mred");
  EXPECT_EQ(EscapeForTerminal(std::string("a\0b", 3)), "a\\x00b");
  EXPECT_EQ(EscapeForTerminal("bell\a tab\t cr\r del\x7f"), "bell\\x07 tab\\x09 cr\\x0d del\\x7f");
  EXPECT_EQ(EscapeForTerminal("two\nlines"), "two\\x0alines");
  EXPECT_EQ(EscapeForTerminal("two\nlines", /*keep_newlines=*/true), "two\nlines");
}

TEST(EscapeForTerminalTest, EscapesC1ControlsAndMalformedUtf8) {
  EXPECT_EQ(EscapeForTerminal("\xc2\x9b" "31m"), "\\xc2\\x9b31m");  // U+009B, CSI
  EXPECT_EQ(EscapeForTerminal("\x9b"), "\\x9b");                    // a lone continuation byte
  EXPECT_EQ(EscapeForTerminal("\xc0\xaf"), "\\xc0\\xaf");           // overlong '/'
  EXPECT_EQ(EscapeForTerminal("\xed\xa0\x80"), "\\xed\\xa0\\x80");  // a surrogate
  EXPECT_EQ(EscapeForTerminal("\xe2\x82"), "\\xe2\\x82");           // cut short
}

TEST(EscapeForTerminalTest, KeepsPrintableTextAndUtf8) {
  EXPECT_EQ(EscapeForTerminal("cl_basic alpha=4 'x' \\ /tmp/a b.yaml"), "cl_basic alpha=4 'x' \\ /tmp/a b.yaml");
  EXPECT_EQ(EscapeForTerminal("Zürich \xc2\xa0 \xe2\x82\xac \xf0\x9f\x9b\xab"), "Zürich \xc2\xa0 \xe2\x82\xac \xf0\x9f\x9b\xab");
}

TEST(TerminalSafeBufTest, EscapesLinesAndJudgesSplitSequencesWhole) {
  std::ostringstream target;
  {
    TerminalSafeBuf buf(target.rdbuf());
    std::ostream out(&buf);
    out << "error: '\x1b]0;title\x07'\n";
    out << "euro \xe2" << std::flush;  // the sequence is held back, not escaped, at a flush
    EXPECT_EQ(target.str(), "error: '\\x1b]0;title\\x07'\neuro ");
    out << "\x82\xac\n";
    out << "unfinished \xe2";  // still unfinished at the end: escaped
  }
  EXPECT_EQ(target.str(), "error: '\\x1b]0;title\\x07'\neuro \xe2\x82\xac\nunfinished \\xe2");
}

}  // namespace
