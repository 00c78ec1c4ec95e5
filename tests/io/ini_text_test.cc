#include "io/ini_text.h"

#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace platebif {
namespace {

std::vector<IniEntry> Entries(const std::string& text) {
  std::vector<IniEntry> entries;
  IniError error;
  EXPECT_TRUE(ParseIniText(text, &entries, &error)) << "line " << error.line << ": " << error.message;
  return entries;
}

IniError ErrorOf(const std::string& text) {
  std::vector<IniEntry> entries;
  IniError error;
  EXPECT_FALSE(ParseIniText(text, &entries, &error)) << "expected the text to be refused";
  return error;
}

TEST(IniText, ReadsSectionsKeysValuesAndLines) {
  const std::vector<IniEntry> entries =
      Entries("# header\n\n[plate]\nnu = 0.3   # Poisson\n  c=1\n[ ritz ]\nbasis = legendre\nnote = a = b\nempty =\n");
  ASSERT_EQ(entries.size(), 5u);
  EXPECT_EQ(entries[0].line, 4);
  EXPECT_EQ(entries[0].Name(), "plate.nu");
  EXPECT_EQ(entries[0].value, "0.3") << "comment and spaces removed";
  EXPECT_EQ(entries[1].line, 5);
  EXPECT_EQ(entries[1].Name(), "plate.c");
  EXPECT_EQ(entries[1].value, "1");
  EXPECT_EQ(entries[2].Name(), "ritz.basis") << "the section name is trimmed";
  EXPECT_EQ(entries[3].value, "a = b") << "the value runs past a second '='";
  EXPECT_EQ(entries[4].value, "");
}

TEST(IniText, KeepsKeysOutsideSectionsAndRepeatsForTheCaller) {
  const std::vector<IniEntry> entries = Entries("nu = 1\n[plate]\nnu = 2\nnu = 3\n");
  ASSERT_EQ(entries.size(), 3u);
  EXPECT_EQ(entries[0].section, "");
  EXPECT_EQ(entries[0].Name(), "nu");
  EXPECT_EQ(entries[2].line, 4);
}

TEST(IniText, SkipsByteOrderMarkAndCarriageReturns) {
  const std::vector<IniEntry> entries = Entries("\xEF\xBB\xBF[plate]\r\nnu = 0.3\r\n");
  ASSERT_EQ(entries.size(), 1u);
  EXPECT_EQ(entries[0].Name(), "plate.nu");
  EXPECT_EQ(entries[0].value, "0.3");
}

TEST(IniText, AcceptsUtf8AndRefusesWhatIsNotText) {
  EXPECT_EQ(Entries("# \xCE\xBD, \xE2\x82\xAC, \xF0\x9F\x98\x80\n[plate]\nnu = 0.3\n").size(), 1u);
  const char with_nul[] = "[plate]\nnu\0 = 1\n";
  const IniError nul = ErrorOf(std::string(with_nul, sizeof(with_nul) - 1));
  EXPECT_EQ(nul.line, 0);
  EXPECT_EQ(nul.message, "is not a text file (NUL byte on line 2, column 3, counted in characters)");
  EXPECT_EQ(ErrorOf("a\x7f").message,
            "is not a text file (control character 0x7f on line 1, column 2, counted in characters)");
  EXPECT_EQ(ErrorOf("a\rb\n").message,
            "is not a text file (control character 0x0d on line 1, column 2, counted in characters)")
      << "a lone CR is not a line end";
  // 0xc0 0xaf: overlong '/'; 0xed 0xa0 0x80: the surrogate U+D800;
  // 0xf4 0x90: above U+10FFFF; 0xe2 0x82: truncated at the end.
  EXPECT_EQ(ErrorOf("#\xC0\xAF").message, "is not UTF-8 text (byte 0xc0 on line 1, column 2, counted in characters)");
  EXPECT_EQ(ErrorOf("#\xED\xA0\x80").message,
            "is not UTF-8 text (byte 0xed on line 1, column 2, counted in characters)");
  EXPECT_EQ(ErrorOf("\n\n#\xF4\x90\x80\x80").message,
            "is not UTF-8 text (byte 0xf4 on line 3, column 2, counted in characters)");
  EXPECT_EQ(ErrorOf("#\xE2\x82").message, "is not UTF-8 text (byte 0xe2 on line 1, column 2, counted in characters)");
}

// "# \xC3\xA9" is "# e-acute": three characters in four bytes, so the
// control character after it is the fourth character an editor shows.
TEST(IniText, CountsColumnsInCharactersNotBytes) {
  EXPECT_EQ(ErrorOf("[plate]\n# \xC3\xA9\x01").message,
            "is not a text file (control character 0x01 on line 2, column 4, counted in characters)");
  EXPECT_EQ(ErrorOf("# \xE2\x82\xAC\xF0\x9F\x98\x80\xFF").message,
            "is not UTF-8 text (byte 0xff on line 1, column 5, counted in characters)")
      << "a euro sign (3 bytes) and an emoji (4 bytes) are one character each";
}

TEST(IniText, RefusesMalformedLinesWithTheirNumber) {
  const IniError no_equals = ErrorOf("[plate]\n\nnu 0.3\n");
  EXPECT_EQ(no_equals.line, 3);
  EXPECT_EQ(no_equals.message, "'nu 0.3' is neither a [section] header nor key = value");
  EXPECT_EQ(ErrorOf("[]\n").message, "'[]' names no section");
  EXPECT_EQ(ErrorOf("[ ]\n").message, "'[ ]' names no section");
  EXPECT_EQ(ErrorOf("[a]b]\n").message, "'[a]b]' is neither a [section] header nor key = value");
  EXPECT_EQ(ErrorOf("[plate] = 1\n").message, "'[plate] = 1' is neither a [section] header nor key = value");
  EXPECT_EQ(ErrorOf("[plate]\n  = 1 # x\n").message, "'= 1' has no key before '='");
}

}  // namespace
}  // namespace platebif
