#include "output/shape_plot_script.h"

#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <unistd.h>

#include "io/usage_error.h"

namespace platebif {
namespace {

namespace fs = std::filesystem;

class ShapeIndexTest : public ::testing::Test {
 protected:
  void SetUp() override {
    directory_ = fs::temp_directory_path() / ("platebif_shape_index_" + std::to_string(getpid()) + "_" +
                                              ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(directory_);
  }
  void TearDown() override { fs::remove_all(directory_); }
  void WriteIndex(const std::string& shapes) const {
    std::ofstream(directory_ / "index.json")
        << "{\"format\": \"platebif-shapes-1\", \"grid\": [41, 21], \"load_name\": \"p\", \"physical\": false, "
           "\"shapes\": [" +
               shapes + "]}";
  }
  static std::string Shape(const std::string& name, const std::string& kind, int branch, const std::string& extra) {
    return "{\"name\": \"" + name + "\", \"kind\": \"" + kind + "\", \"branch\": " + std::to_string(branch) +
           ", \"lambda\": 7.5, \"varpi2\": 4, \"symmetry\": \"antisymmetric\", \"nodal_across\": 1, "
           "\"nodal_along\": 1" +
           extra + "}";
  }
  fs::path directory_;
};

// Titles are rebuilt from numbers and fixed text: a title, label or
// character string in the file never reaches the script.
TEST_F(ShapeIndexTest, ScriptCarriesOnlyCheckedNamesNumbersAndFixedText) {
  WriteIndex(Shape("sp01_pitchfork_mode", "critical_mode", 0, ", \"title\": \"x'; system('rm -rf /') #\"") + ", " +
             Shape("end_b1_bif1p_state", "state", 1, ", \"character\": \"'; quit #\"") + ", " +
             Shape("vibration_01", "vibration_mode", -1, ""));
  const ShapePlotScript script = MakeShapePlotScript(ReadShapeIndex(directory_.string()));
  EXPECT_EQ(script.text.find("system"), std::string::npos);
  EXPECT_EQ(script.text.find("quit"), std::string::npos);
  EXPECT_NE(script.text.find("set title 'critical mode, branch 0, p = 7.5, ϖ = 2, 2nd torsion'"), std::string::npos)
      << script.text;
  // The pictures' symbols, as in every other picture; the nodal lines named
  // outside the panels, not by a key between a panel and its tics.
  EXPECT_NE(script.text.find("set xlabel 'ξ = x/a (root to tip)'"), std::string::npos);
  EXPECT_NE(script.text.find("set encoding utf8"), std::string::npos);
  EXPECT_EQ(script.text.find("title 'nodal lines"), std::string::npos);
  EXPECT_NE(script.text.find("unset key"), std::string::npos);
  EXPECT_NE(script.text.find("(black lines: nodal lines W = 0)'"), std::string::npos) << "the gallery's title";
  EXPECT_NE(script.text.find("'sp01_pitchfork_mode.csv' skip 3 using 1:2:5 with pm3d"), std::string::npos);
  EXPECT_EQ(script.outputs, (std::vector<std::string>{"sp01_pitchfork_mode.png", "end_b1_bif1p_state.png",
                                                      "vibration_01.png", "gallery.png", "buckling.png"}));
}

TEST_F(ShapeIndexTest, RefusesNamesOutsideTheGrammar) {
  WriteIndex(Shape("../x'", "state", 0, ""));
  try {
    ReadShapeIndex(directory_.string());
    FAIL() << "expected a UsageError";
  } catch (const UsageError& error) {
    EXPECT_EQ(std::string(error.what()),
              (directory_ / "index.json").string() + ": shape name '../x'' is not of [A-Za-z0-9_.-]");
  }
  WriteIndex(Shape("ok", "picture", 0, ""));
  EXPECT_THROW(ReadShapeIndex(directory_.string()), UsageError);
}

}  // namespace
}  // namespace platebif
