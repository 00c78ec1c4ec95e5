#include "continuation/branch_file_name.h"

#include <gtest/gtest.h>

#include <string>

namespace platebif {
namespace {

// The labels the diagram builder gives (continuation/bifurcation_diagram.cc):
// their files keep them as written, and the reader takes every name the
// writer makes.
TEST(BranchFileName, TheWritersNamesKeepTheLabelAndPassTheReader) {
  for (const std::string label : {"primary", "bif1+", "bif1-", "bif1+.2-", "bif12+.3+.1-"}) {
    const std::string name = BranchFileName(7, label);
    EXPECT_EQ(name, "branch_7_" + label + ".csv");
    EXPECT_TRUE(IsBranchFileName(name)) << name;
    EXPECT_TRUE(IsBranchLabel(label)) << label;
  }
}

// Outside the set, a character becomes '_', and so does a leading . + -:
// the name still passes the reader, so nothing the writer makes is refused.
TEST(BranchFileName, ALabelOutsideTheSetIsWrittenWithUnderscores) {
  EXPECT_EQ(BranchFileName(2, "a b/c"), "branch_2_a_b_c.csv");
  EXPECT_EQ(BranchFileName(1, "+x"), "branch_1__x.csv");
  EXPECT_TRUE(IsBranchFileName(BranchFileName(2, "a b/c")));
  EXPECT_TRUE(IsBranchFileName(BranchFileName(1, "+x")));
  EXPECT_TRUE(IsBranchFileName(BranchFileName(1, std::string(kMaxBranchLabelLength, 'a'))));
}

TEST(BranchFileName, TheReaderRefusesNamesOutsideTheGrammar) {
  EXPECT_FALSE(IsBranchFileName("branch_1_+x.csv"));  // leading punctuation
  EXPECT_FALSE(IsBranchFileName("branch_1_a b.csv"));
  EXPECT_FALSE(IsBranchFileName("branch__a.csv"));  // no id
  EXPECT_FALSE(IsBranchFileName("branch_x_a.csv"));
  EXPECT_FALSE(IsBranchFileName("branch_1_a.txt"));
  EXPECT_FALSE(IsBranchFileName("< cmd"));
  EXPECT_FALSE(IsBranchFileName("branch_1_" + std::string(kMaxBranchLabelLength + 1, 'a') + ".csv"));
  EXPECT_FALSE(IsBranchLabel(""));
  EXPECT_FALSE(IsBranchLabel(std::string(kMaxBranchLabelLength + 1, 'a')));
}

}  // namespace
}  // namespace platebif
