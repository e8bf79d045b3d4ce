// SPDX-License-Identifier: MIT
// The summary's JSON writer: what JSON requires escaped is escaped, and bytes that are not UTF-8
// (a file name can hold any) become U+FFFD, so the text stays valid JSON.

#include "b720/output/json.h"

#include <gtest/gtest.h>

namespace {

using b720::sim::JsonWriter;

std::string Str(std::string_view s) {
  JsonWriter j;
  j.Value(s);
  return j.str();
}

TEST(JsonWriterTest, EscapesQuotesBackslashesAndControls) {
  EXPECT_EQ(Str("a\"b\\c\n\x1b"), "\"a\\\"b\\\\c\\u000a\\u001b\"");
}

TEST(JsonWriterTest, KeepsWellFormedUtf8) {
  EXPECT_EQ(Str("\xC3\xA9 \xE2\x82\xAC \xF0\x9F\x9B\xAB"), "\"\xC3\xA9 \xE2\x82\xAC \xF0\x9F\x9B\xAB\"");
}

TEST(JsonWriterTest, ReplacesBytesThatAreNotUtf8) {
  EXPECT_EQ(Str("\xC0\xAF"), "\"\\ufffd\\ufffd\"");          // overlong '/'
  EXPECT_EQ(Str("\xED\xA0\x80"), "\"\\ufffd\\ufffd\\ufffd\"");  // a surrogate
  EXPECT_EQ(Str("\xF4\x90\x80\x80"), "\"\\ufffd\\ufffd\\ufffd\\ufffd\"");  // above U+10FFFF
  EXPECT_EQ(Str("x\xFFy"), "\"x\\ufffdy\"");
  EXPECT_EQ(Str("\xE2\x82"), "\"\\ufffd\\ufffd\"");  // cut short
}

}  // namespace
