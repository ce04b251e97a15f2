// OneLine escapes control characters and caps the length; IsValidUtf8 accepts exactly the
// well-formed encodings.
#include <gtest/gtest.h>

#include <string>

#include "core/util/text.h"

namespace wbp {
namespace {

TEST(OneLine, EscapesControlCharacters) {
  EXPECT_EQ(OneLine("plain text"), "plain text");
  EXPECT_EQ(OneLine("a\nb\tc\rd"), "a\\nb\\tc\\rd");
  EXPECT_EQ(OneLine(std::string("x\x1b[31my\x7f", 8)), "x\\x1b[31my\\x7f");
  EXPECT_EQ(OneLine(std::string("nul\0here", 8)), "nul\\x00here");
}

TEST(OneLine, CapsTheLength) {
  const std::string text = OneLine(std::string(30000, 'a'), 100);
  EXPECT_EQ(text, std::string(100, 'a') + "... (30000 characters)");
}

TEST(IsValidUtf8, AcceptsWellFormedText) {
  EXPECT_TRUE(IsValidUtf8(""));
  EXPECT_TRUE(IsValidUtf8("left_foot"));
  EXPECT_TRUE(IsValidUtf8("\xc3\xa9paule"));           // é
  EXPECT_TRUE(IsValidUtf8("\xe2\x82\xac"));            // €
  EXPECT_TRUE(IsValidUtf8("\xf0\x9f\xa4\x96 robot"));  // U+1F916
}

TEST(IsValidUtf8, RejectsMalformedText) {
  EXPECT_FALSE(IsValidUtf8("\xff"));
  EXPECT_FALSE(IsValidUtf8("a\x80"));             // stray continuation byte
  EXPECT_FALSE(IsValidUtf8("\xc3"));              // truncated
  EXPECT_FALSE(IsValidUtf8("\xc0\xaf"));          // overlong '/'
  EXPECT_FALSE(IsValidUtf8("\xe0\x80\xaf"));      // overlong, 3 bytes
  EXPECT_FALSE(IsValidUtf8("\xed\xa0\x80"));      // surrogate U+D800
  EXPECT_FALSE(IsValidUtf8("\xf4\x90\x80\x80"));  // above U+10FFFF
  EXPECT_FALSE(IsValidUtf8("\xe2\x28\xa1"));      // bad continuation
}

}  // namespace
}  // namespace wbp
