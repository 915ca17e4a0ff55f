// The source excerpt under a diagnostic (hostsim/cli/source_excerpt.h): the whole line with the
// bytes a terminal would hide made visible, a long line cut around the column, and the caret
// under the byte the column names.
#include <gtest/gtest.h>

#include <string>

#include "source_excerpt.h"

namespace stiffis::cli {
namespace {

using namespace std::string_literals;

TEST(SourceExcerpt, ANulByteIsShownAndTheRestOfTheLineToo) {
  const std::string text = "FUNCTION_BLOCK a\n  x\0y IS b;\n"s;
  EXPECT_EQ(source_excerpt(text, {2, 4}),
            "    2 |   x\\x00y IS b;\n"
            "      |    ^\n");
  // The caret after a rendered control byte moves by its shown width.
  EXPECT_EQ(source_excerpt(text, {2, 5}),
            "    2 |   x\\x00y IS b;\n"
            "      |        ^\n");
}

TEST(SourceExcerpt, ControlBytesAndInvalidUtf8AreShownAsHexAndValidUtf8AsIs) {
  EXPECT_EQ(source_excerpt("a\x01\x7f\xff \xC3\xA9z", {1, 8}),
            "    1 | a\\x01\\x7f\\xff \xC3\xA9z\n"
            "      | " +
                std::string(15, ' ') + "^\n");
}

TEST(SourceExcerpt, TabsStayTabsSoTheCaretLinesUp) {
  EXPECT_EQ(source_excerpt("\tName='a'\r\n", {1, 7}),
            "    1 | \tName='a'\n"
            "      | \t     ^\n");
}

TEST(SourceExcerpt, ALongLineIsCutToAWindowAroundTheColumn) {
  std::string line(200, 'x');
  line[149] = 'Y';
  const std::string got = source_excerpt(line, {1, 150});
  EXPECT_EQ(got, "    1 | ..." + std::string(40, 'x') + "Y" + std::string(39, 'x') + "...\n" +
                     "      |    " + std::string(40, ' ') + "^\n");
  // 50 MB in, a terminal line out.
  const std::string huge(50'000'000, '7');
  EXPECT_LT(source_excerpt(huge, {1, 25'000'000}).size(), 2 * kMaxExcerptChars + 40);
  EXPECT_EQ(source_excerpt(huge, {1, 1}).substr(0, 12), "    1 | 7777");
}

TEST(SourceExcerpt, TheEndOfTheLineAndABomAreHandled) {
  EXPECT_EQ(source_excerpt("abc\n", {1, 4}),
            "    1 | abc\n"
            "      |    ^\n");
  EXPECT_EQ(source_excerpt("\xEF\xBB\xBF[System]\n", {1, 1}),
            "    1 | [System]\n"
            "      | ^\n");
  EXPECT_EQ(source_excerpt("abc", {3, 1}), "");
}

}  // namespace
}  // namespace stiffis::cli
