// The shipped plate scenes with no ritz options: every critical load and
// frequency `modes` reports, and the trivial state's values the default panel
// trace chooses its discretization on, within the default tolerance 1e-8 of
// an independent reference, and the trace's states certified without a
// warning.

#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "io/json_reader.h"
#include "tests/cli/cli_test_support.h"

namespace platebif {
namespace {

using testing_cli::CliTest;
using testing_cli::ReadFile;
using testing_cli::ShippedScene;

constexpr double kDefaultTolerance = 1e-8;

// Independent references from the corner-graded splines (ritz.basis =
// graded, a family sharing nothing with the corner-enriched Legendre basis
// the default picks), each a conforming Rayleigh-Ritz value, hence an upper
// bound of the exact one, per eta-parity (index within its parity):
//   critical loads: degree 14, grading 0.7, 36 x 60 (n = 1080 per parity),
//     the buckling pencil (K_b, G) alone; 30 x 50 differs by at most 2.4e-9;
//   frequencies: degree 14, grading 0.6, 28 x 44 (n = 616 per parity), the
//     lowest of the graded meshes tried up to their mass matrix's limit. The
//     graded family has no layers at the free-free tip corners: its
//     symmetric varpi^2 scatter by about 1e-8 over meshes, its
//     antisymmetric ones stay 1e-8 to 5e-8 above the enriched 40 x 40 values
//     (measured), so for those only the upper bound is a check: the default
//     value may not exceed it by more than the tolerance.
struct Reference {
  const char* list;      // "critical_loads" or "frequencies"
  const char* symmetry;  // "symmetric" or "antisymmetric"
  int index;             // 1-based within its parity
  double value;          // lambda or varpi^2
  bool two_sided;        // the reference resolves the value to better than the tolerance
};

struct SceneReferences {
  const char* scene;
  std::vector<Reference> references;
};

// The scenes' loads: p = 3.3696 (paper_translation), gamma^2 = 1.6848 with
// r = -2 (internal_rotation), gamma^2 = 15.1632 with r = 0.5
// (external_rotation), c = 0.5, nu = 0.3; rest with c = 1, nu = 0.3
// (square_plate_rest).
const std::vector<SceneReferences>& ShippedReferences() {
  static const std::vector<SceneReferences> references = {
      {"paper_translation",
       {{"critical_loads", "symmetric", 1, 7.47449283652126, true},
        {"critical_loads", "symmetric", 2, 53.2815147843224, true},
        {"critical_loads", "symmetric", 3, 142.928086686663, true},
        {"critical_loads", "antisymmetric", 1, 125.287870474876, true},
        {"critical_loads", "antisymmetric", 2, 210.122039038956, true},
        {"frequencies", "symmetric", 1, 6.50923313350213, true},
        {"frequencies", "symmetric", 2, 430.331477928536, true},
        {"frequencies", "symmetric", 3, 3535.01863412507, true},
        {"frequencies", "antisymmetric", 1, 213.553379980335, false},
        {"frequencies", "antisymmetric", 2, 2287.57490497955, false}}},
      {"internal_rotation",
       {{"critical_loads", "symmetric", 1, 4.00339943474616, true},
        {"critical_loads", "symmetric", 2, 38.1653827492711, true},
        {"critical_loads", "symmetric", 3, 106.509591378622, true},
        {"critical_loads", "antisymmetric", 1, 66.4246922975298, true},
        {"critical_loads", "antisymmetric", 2, 149.156667818962, true},
        {"frequencies", "symmetric", 1, 6.85353323199432, true},
        {"frequencies", "symmetric", 2, 439.544920724697, true},
        {"frequencies", "symmetric", 3, 3563.00082600289, true},
        {"frequencies", "antisymmetric", 1, 213.719907319482, false},
        {"frequencies", "antisymmetric", 2, 2297.8055108575, false}}},
      {"external_rotation",
       {{"frequencies", "symmetric", 1, 26.3428481940477, true},
        {"frequencies", "symmetric", 2, 607.323686262615, true},
        {"frequencies", "symmetric", 3, 4052.66569773053, true},
        {"frequencies", "antisymmetric", 1, 232.879419379767, false},
        {"frequencies", "antisymmetric", 2, 2486.81726090854, false}}},
      {"square_plate_rest",
       {{"frequencies", "symmetric", 1, 12.0478571931691, true},
        {"frequencies", "symmetric", 2, 453.004197858274, true},
        {"frequencies", "symmetric", 3, 739.768250342066, true},
        {"frequencies", "antisymmetric", 1, 72.3552642801796, false},
        {"frequencies", "antisymmetric", 2, 958.162215973215, false}}},
  };
  return references;
}

// The value of `reference` in a list of reported values (ascending, both
// parities merged), by its parity and index within it; NaN if not listed.
double Reported(const JsonValue& list, const Reference& reference, const char* value_key) {
  int index = 0;
  for (const JsonValue& value : list.Elements()) {
    if (value.Find("symmetry")->AsString() != reference.symmetry) continue;
    if (++index == reference.index) return value.Find(value_key)->AsNumber(std::nan(""));
  }
  return std::nan("");
}

// Every listed value certified within the tolerance, and each reference's
// value within it (two-sided) or below its upper bound plus it (one-sided).
// The values are `lambda` and `varpi2` in modes' JSON, `value` in summary.json.
void ExpectWithinReferences(const JsonValue& critical_loads, const JsonValue& frequencies, const char* load_key,
                            const char* frequency_key, const SceneReferences& scene) {
  SCOPED_TRACE(scene.scene);
  size_t listed = 0;
  for (const JsonValue* list : {&critical_loads, &frequencies}) {
    for (const JsonValue& value : list->Elements()) {
      ++listed;
      ASSERT_TRUE(value.Find("certified") != nullptr && value.Find("certified")->AsBool());
      EXPECT_LE(value.Find("error_estimate")->AsNumber(1.0), kDefaultTolerance);
    }
  }
  EXPECT_EQ(listed, scene.references.size()) << "every reported value has a reference";
  for (const Reference& reference : scene.references) {
    const bool critical = std::string(reference.list) == "critical_loads";
    const double value =
        Reported(critical ? critical_loads : frequencies, reference, critical ? load_key : frequency_key);
    const double difference = (value - reference.value) / reference.value;
    const std::string label = std::string(reference.list) + " " + reference.symmetry + " " +
                              std::to_string(reference.index) + ": " + std::to_string(value);
    if (reference.two_sided) {
      EXPECT_LE(std::abs(difference), kDefaultTolerance) << label;
    } else {
      EXPECT_LE(difference, kDefaultTolerance) << label << " above the graded upper bound";
    }
  }
}

using ShippedSceneAccuracyCli = CliTest;

TEST_F(ShippedSceneAccuracyCli, ModesOfEveryShippedPlateSceneWithinTheDefaultTolerance) {
  for (const SceneReferences& scene : ShippedReferences()) {
    const auto result = Run("modes --scene '" + ShippedScene(std::string(scene.scene) + ".ini") + "' --json");
    ASSERT_EQ(result.exit_code, 0) << scene.scene << result.err;
    JsonValue json;
    std::string error;
    ASSERT_TRUE(ParseJson(result.out, &json, &error)) << error;
    EXPECT_EQ(json.Find("accuracy")->Find("status")->AsString(), "reached") << scene.scene;
    ExpectWithinReferences(*json.Find("critical_loads"), *json.Find("frequencies"), "lambda", "varpi2", scene);
  }
}

// The default panel trace chooses its discretization on every value of the
// trivial state at the scene's load (all five critical loads and
// frequencies), and then certifies the states along its branches: no
// warning, the trivial branch's values within the tolerance.
TEST_F(ShippedSceneAccuracyCli, DefaultPanelTraceCertifiesEveryValueWithoutAWarning) {
  const std::string out = Path("panel");
  const auto result = Run("trace --scene '" + ShippedScene("paper_translation.ini") + "' --out '" + out + "'");
  ASSERT_EQ(result.exit_code, 0) << result.err;
  EXPECT_EQ(result.err.find("warning"), std::string::npos) << result.err;
  JsonValue json;
  std::string error;
  ASSERT_TRUE(ParseJson(ReadFile(out + "/summary.json"), &json, &error)) << error;
  const JsonValue& accuracy = *json.Find("accuracy");
  EXPECT_EQ(accuracy.Find("status")->AsString(), "reached");
  // The certified states are within the tolerance; the few nearest the
  // pitchfork, below a smaller run's own critical load, are not certified.
  EXPECT_EQ(accuracy.Find("states_status")->AsString(), "reached_where_certified");
  ExpectWithinReferences(*accuracy.Find("critical_loads"), *accuracy.Find("frequencies_varpi2"), "value", "value",
                         ShippedReferences().front());
  const JsonValue& trivial = *accuracy.Find("trivial_branch");
  EXPECT_EQ(trivial.Find("certified_points")->AsNumber(0.0), trivial.Find("points")->AsNumber(-1.0));
  EXPECT_LE(trivial.Find("worst_varpi2_error_estimate")->AsNumber(1.0), kDefaultTolerance);
  for (const JsonValue& branch : accuracy.Find("buckled_branches")->Elements()) {
    EXPECT_GT(branch.Find("certified_points")->AsNumber(0.0), 0.0);
    EXPECT_LE(branch.Find("worst_tip_error_estimate")->AsNumber(1.0), kDefaultTolerance);
    EXPECT_LE(branch.Find("worst_varpi2_error_estimate")->AsNumber(1.0), kDefaultTolerance);
  }
}

}  // namespace
}  // namespace platebif
