#include "io/message_text.h"

#include <string>

#include <gtest/gtest.h>

namespace platebif {
namespace {

TEST(ReadableMessage, NamesEveryInvisibleCharacterWhereItStands) {
  EXPECT_EQ(ReadableMessage("plate.nu = '0.3\xC2\xA0': not a number"),
            "plate.nu = '0.3<U+00A0 no-break space>': not a number");
  EXPECT_EQ(ReadableMessage("line 3: '\xEF\xBB\xBFnu'"), "line 3: '<U+FEFF byte order mark>nu'");
  EXPECT_EQ(ReadableMessage("a\tb\rc\x01"), "a<U+0009 tab>b<U+000D carriage return>c<U+0001 control character>");
  EXPECT_EQ(ReadableMessage("x\xE2\x80\x8By"), "x<U+200B zero width space>y");
  EXPECT_EQ(ReadableMessage("bad \xFF byte"), "bad <0xFF> byte");
}

TEST(ReadableMessage, KeepsOrdinaryTextAndUnicodeSymbols) {
  const std::string text = "ritz.nx = 0: must be an integer >= 1 (ϖ₁, γ², Ω)";
  EXPECT_EQ(ReadableMessage(text), text);
}

TEST(ReadableMessage, CutsARunLongerThanItsLimit) {
  const std::string key(500000, 'k');
  const std::string shown = ReadableMessage("unrecognised option '" + key + "' (see --help)");
  EXPECT_EQ(shown, "unrecognised option '" + std::string(kShownPrefix - 1, 'k') + "...(500000 bytes)' (see --help)")
      << "the quotes are the message's: kept, and not counted";
  const std::string value(100000, '1');
  EXPECT_EQ(ReadableMessage("plate.c = " + value + ": too large"),
            "plate.c = " + std::string(kShownPrefix, '1') + "...(100000 bytes): too large")
      << "the colon after a cut value is kept";
  const std::string kept(kLongestShownRun, 'k');
  EXPECT_EQ(ReadableMessage(kept), kept) << "a run at the limit is kept whole";
}

}  // namespace
}  // namespace platebif
