// Diagnostics quote the offending line with a caret under the column; a line longer than
// the window is quoted around the column only.
#include "core/error.h"

#include <gtest/gtest.h>

#include <string>

namespace prisme {
namespace {

TEST(QuotedLine, AShortLineIsQuotedWholeWithTheCaretUnderTheColumn) {
  EXPECT_EQ(quotedLine("\t\"kd\": 2", 8), "\n  \t\"kd\": 2\n  \t      ^");
  EXPECT_EQ(quotedLine("abc", 0), "\n  abc");
  EXPECT_EQ(quotedLine("", 3), "");
}

TEST(QuotedLine, ALongLineIsCutAroundTheColumnAndTheCaretStaysOnIt) {
  std::string line(100000, 'x');
  line[70000] = 'Y';
  const std::string q = quotedLine(line, 70001);
  const size_t second = q.find('\n', 1);
  ASSERT_NE(second, std::string::npos);
  const std::string shown = q.substr(3, second - 3), caret = q.substr(second + 3);
  EXPECT_EQ(shown.substr(0, 3), "...");
  EXPECT_EQ(shown.substr(shown.size() - 3), "...");
  EXPECT_EQ(shown.size(), kQuotedLineWindow + 6);
  ASSERT_EQ(caret.back(), '^');
  EXPECT_EQ(shown[caret.size() - 1], 'Y');
  // Near either end only that end is cut.
  EXPECT_EQ(quotedLine(line, 1).substr(0, 4), "\n  x");
  const std::string end = quotedLine(line, 100000);
  EXPECT_EQ(end.substr(end.find('\n', 1) - 1, 1), "x");
  EXPECT_EQ(end.substr(3, 3), "...");
}

TEST(QuotedLine, ACutNeverSplitsAUtf8Character) {
  std::string line;
  for (int i = 0; i < 1000; ++i) line += "\xc3\xa9";  // é, two bytes
  const std::string q = quotedLine(line, 1001);
  const std::string shown = q.substr(3, q.find('\n', 1) - 3);
  const std::string body = shown.substr(3, shown.size() - 6);
  EXPECT_EQ(body.size() % 2, 0u);
  EXPECT_EQ(static_cast<unsigned char>(body.front()), 0xc3u);
  EXPECT_EQ(static_cast<unsigned char>(body.back()), 0xa9u);
}

TEST(FormatDiagnostic, StartsWithTheLocationAndEndsWithTheQuotedLine) {
  EXPECT_EQ(formatDiagnostic({"s.json", 2, 3}, "bad", "abcd"),
            "s.json:2:3: error: bad\n  abcd\n    ^");
  EXPECT_EQ(formatDiagnostic({"", 0, 0}, "bad"), "<input>: error: bad");
}

}  // namespace
}  // namespace prisme
