// Shapes and user points end to end: `platebif modes --shapes`, `platebif
// trace --continuation.at ... --shapes`, their files and their errors.

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "io/json_reader.h"
#include "problems/plate_basis.h"
#include "problems/plate_model.h"
#include "problems/post_buckled_state.h"
#include "tests/cli/cli_test_support.h"

namespace platebif {
namespace {

namespace fs = std::filesystem;
using testing_cli::CliTest;
using testing_cli::ReadFile;
using testing_cli::ShippedScene;
using testing_cli::SplitCsvLine;

JsonValue ReadJson(const fs::path& path) {
  JsonValue json;
  std::string error;
  EXPECT_TRUE(ParseJson(ReadFile(path), &json, &error)) << path << ": " << error;
  return json;
}

// The square plate's first five modes (docs/model.md 7; characters as in
// tests/problems/shape_field_test.cc, where they are checked on the
// converged enriched basis): the shipped 12 x 12 Legendre scene finds the same.
TEST_F(CliTest, ModesShapesOfTheSquarePlateCarryTheirCharacter) {
  const auto result = Run("modes --scene '" + ShippedScene("square_plate_rest.ini") + "' --shapes '" + Path("shapes") +
                          "' --output.grid 21,21");
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const JsonValue index = ReadJson(Path("shapes") + "/index.json");
  const std::vector<JsonValue>& shapes = index.Find("shapes")->Elements();
  ASSERT_EQ(shapes.size(), 5u) << "a rest scene has vibration modes only";
  const char* expected[5] = {"1st bending", "1st torsion", "2nd bending", "symmetric (0, 2)", "2nd torsion"};
  for (int k = 0; k < 5; ++k) {
    EXPECT_EQ(shapes[k].Find("character")->AsString(), expected[k]) << "mode " << k + 1;
    const std::string name = shapes[k].Find("name")->AsString();
    for (const char* extension : {".csv", ".vtk", ".json"}) {
      EXPECT_TRUE(fs::is_regular_file(Path("shapes") + "/" + name + extension)) << name << extension;
    }
  }
  // The text report names them too.
  EXPECT_NE(result.out.find("     2  1st torsion"), std::string::npos) << result.out;
  const auto json = Run("modes --scene '" + ShippedScene("square_plate_rest.ini") + "' --json");
  EXPECT_NE(json.out.find("\"name\": \"2nd torsion\""), std::string::npos) << json.out;
}

// platebif plot on a modes shapes directory: one picture per shape and the
// gallery, each a PNG (its signature), the script beside them.
TEST_F(CliTest, PlotDrawsTheShapesOfAModesDirectory) {
  ASSERT_EQ(Run("modes --scene '" + ShippedScene("square_plate_rest.ini") + "' --shapes '" + Path("shapes") +
                "' --output.grid 11,11")
                .exit_code,
            0);
  const auto result = Run("plot '" + Path("shapes") + "'");
  ASSERT_EQ(result.exit_code, 0) << result.err;
  EXPECT_NE(result.out.find("shape pictures written to"), std::string::npos) << result.out;
  for (const std::string name : {"gallery", "vibration_01", "vibration_05"}) {
    const std::string png = ReadFile(Path("shapes") + "/" + name + ".png");
    ASSERT_GT(png.size(), 8u) << name;
    EXPECT_EQ(png.substr(1, 3), "PNG") << name;
  }
  EXPECT_TRUE(fs::is_regular_file(Path("shapes") + "/shapes.gp"));
}

TEST_F(CliTest, ModesRefusesABadGrid) {
  const auto result = Run("modes --scene '" + ShippedScene("square_plate_rest.ini") + "' --shapes '" + Path("s") +
                          "' --output.grid 1,5");
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_EQ(result.err, "platebif modes: output.grid = 1, 5: NX and NY must be integers with 2 <= NX, NY <= 1001\n");
}

// The acceptance run on the shipped scene as it is (the c = 0.5 plate, its
// discretization chosen by the default tolerance): a user point at one and a
// half times the first critical A on both buckled halves and the trivial
// branch; the buckled tip equals an independent solve at that load on the
// run's own discretization (PostBuckledSolver: Koiter predictor and
// load-stepped KINSOL Newton at fixed load, not the continuation) to 1e-10;
// the shape files exist and `plot` draws them.
TEST_F(CliTest, PlateTraceUserPointEqualsAnIndependentSolve) {
  const double a_critical = 443.6427377;  // the panel's first critical A, 443.642737183 (estimate 1.3e-11), to 1e-9
  const std::string at = "665.46410655";  // 1.5 a_critical
  const auto result =
      Run("trace --scene '" + ShippedScene("paper_translation.ini") +
          "' --continuation.parameter A --continuation.at " + at + " --shapes --quiet --out '" + Path("plate") + "'");
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const JsonValue summary = ReadJson(Path("plate") + "/summary.json");
  const JsonValue* discretization = summary.Find("discretization");
  EXPECT_EQ(discretization->Find("model")->AsString(), "plate");
  RitzBasisKind basis;
  ASSERT_TRUE(FromString(discretization->Find("basis")->AsString(), &basis));
  ParitySubspace symmetry;
  ASSERT_TRUE(FromString(discretization->Find("symmetry")->AsString(), &symmetry));
  const RitzSettings ritz = MakeRitzSettings(basis, static_cast<int>(discretization->Find("nx")->AsNumber(0)),
                                             static_cast<int>(discretization->Find("ny")->AsNumber(0)), symmetry);
  PlateModelParameters plate;
  plate.kind = SceneKind::kTranslation;
  plate.aspect_ratio = 0.5;
  plate.poisson_ratio = 0.3;
  const double rigidity = 7e10 * std::pow(0.005, 3) / (12.0 * (1.0 - 0.09));
  const double p = 2700.0 * 0.005 * std::stod(at) / rigidity;
  EXPECT_GT(p / (a_critical * 2700.0 * 0.005 / rigidity), 1.4999);
  const PlateModel model(plate, MakePlateBasis(ritz, plate));
  PostBuckledSolver::Options options;
  // The residual's rounding floor of the default enriched 24 x 24 (n = 580):
  // KINSOL stalls at ||F|| = 4e-13 there (measured), so 1e-12.
  options.newton.residual_tolerance = 1e-12;
  const PostBuckledSolver::Summary independent = PostBuckledSolver(options).Solve(model, p);
  ASSERT_TRUE(independent.IsUsable()) << independent.BriefReport();
  int buckled = 0, trivial = 0;
  for (const JsonValue& point : summary.Find("special_points")->Elements()) {
    if (point.Find("type")->AsString() != "user") continue;
    EXPECT_NEAR(point.Find("lambda")->AsNumber(0), p, 1e-14 * p);
    if (point.Find("branch")->AsNumber(-1) == 0) {
      ++trivial;
      continue;
    }
    ++buckled;
    EXPECT_NEAR(std::abs(point.Find("tip")->AsNumber(std::nan(""))), independent.tip, 1e-10 * independent.tip);
  }
  EXPECT_EQ(trivial, 1);
  EXPECT_EQ(buckled, 2);
  EXPECT_TRUE(fs::exists(fs::path(Path("plate")) / "shapes" / "index.json"));
  if (std::system("command -v gnuplot >/dev/null 2>&1") != 0) GTEST_SKIP() << "gnuplot is not installed";
  ASSERT_EQ(Run("plot '" + Path("plate") + "'").exit_code, 0);
  EXPECT_TRUE(fs::exists(fs::path(Path("plate")) / "shapes" / "buckling.png") ||
              fs::exists(fs::path(Path("plate")) / "buckling.png"));
}

// The acceptance run: the paper's panel traced in A with a user point at one
// and a half times the first critical A (465.1796913 m/s^2, the README's
// walkthrough): the state at exactly that load on the trivial branch and on
// both buckled halves, whose tip equals PostBuckledSolver's (an independent
// load-stepped KINSOL solve on the run's own discretization) to 1e-10. The
// scene as a strip (plate.model = strip), whose modes are the beam's.
TEST_F(CliTest, TraceUserPointAtOneAndAHalfCriticalLoads) {
  const double a_critical = 465.1796913;
  const std::string at = "697.76953695";  // 1.5 a_critical
  const auto result = Run("trace --scene '" + ShippedScene("paper_translation.ini") +
                          "' --plate.model strip --continuation.parameter A --continuation.at " + at +
                          " --shapes --quiet --out '" + Path("out") + "'");
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const JsonValue summary = ReadJson(Path("out") + "/summary.json");
  std::vector<const JsonValue*> users;
  for (const JsonValue& point : summary.Find("special_points")->Elements()) {
    if (point.Find("type")->AsString() == "user") users.push_back(&point);
  }
  ASSERT_EQ(users.size(), 3u) << "the trivial branch and both buckled halves cross A = " << at;
  // p = rho h A a^3 / D (docs/model.md 3) for the panel a = 1, h = 0.005, E = 7e10, rho = 2700, nu = 0.3.
  const double rigidity = 7e10 * std::pow(0.005, 3) / (12.0 * (1.0 - 0.09));
  const double p = 2700.0 * 0.005 * std::stod(at) / rigidity;
  PlateModelParameters plate;
  plate.kind = SceneKind::kTranslation;
  plate.aspect_ratio = 0.5;
  const int nx = static_cast<int>(summary.Find("discretization")->Find("nx")->AsNumber(0));
  const PlateModel model(plate,
                         MakePlateBasis(MakeRitzSettings(RitzBasisKind::kLegendre, nx, 1, ParitySubspace::kAll)));
  PostBuckledSolver::Options options;
  options.newton.residual_tolerance = 1e-13;
  const PostBuckledSolver::Summary independent = PostBuckledSolver(options).Solve(model, p);
  ASSERT_TRUE(independent.IsUsable()) << independent.BriefReport();
  int buckled = 0;
  for (const JsonValue* user : users) {
    EXPECT_NEAR(user->Find("lambda")->AsNumber(0), p, 1e-14 * p);
    EXPECT_NEAR(user->Find("physical")->AsNumber(0), std::stod(at), 1e-11 * std::stod(at));
    const double tip = user->Find("tip")->AsNumber(std::nan(""));
    if (user->Find("branch")->AsNumber(-1) == 0) {
      EXPECT_EQ(tip, 0.0);
      EXPECT_FALSE(user->Find("stable")->AsBool(true)) << "the trivial state is unstable past A_c";
      continue;
    }
    ++buckled;
    EXPECT_NEAR(std::abs(tip), independent.tip, 1e-10 * independent.tip);
    EXPECT_TRUE(user->Find("stable")->AsBool(false));
  }
  EXPECT_EQ(buckled, 2);
  EXPECT_GT(p / (a_critical * 2700.0 * 0.005 / rigidity), 1.4999);
  // Every branch CSV carries its user row (column `at` = 1) at exactly that load.
  for (const JsonValue& branch : summary.Find("branches")->Elements()) {
    std::istringstream csv(ReadFile(Path("out") + "/" + branch.Find("file")->AsString()));
    std::string line;
    std::getline(csv, line);
    const std::vector<std::string> header = SplitCsvLine(line);
    const std::size_t at_column = std::find(header.begin(), header.end(), "at") - header.begin();
    ASSERT_LT(at_column, header.size());
    int user_rows = 0;
    while (std::getline(csv, line)) {
      const std::vector<std::string> cells = SplitCsvLine(line);
      if (cells[at_column] != "1") continue;
      ++user_rows;
      EXPECT_NEAR(std::stod(cells[2]), p, 1e-14 * p);
    }
    EXPECT_EQ(user_rows, 1) << branch.Find("file")->AsString();
  }
  // The mode character per point: at p = 0 the strip's k-th mode is the
  // clamped-free beam's k-th mode, which has k - 1 nodes (oscillation
  // property of the beam's eigenfunctions), symmetric, no nodal line along.
  {
    std::istringstream csv(ReadFile(Path("out") + "/branch_0_primary.csv"));
    std::string line;
    std::getline(csv, line);
    const std::vector<std::string> header = SplitCsvLine(line);
    const auto column = [&](const std::string& name) {
      return static_cast<int>(std::find(header.begin(), header.end(), name) - header.begin());
    };
    bool found = false;
    while (std::getline(csv, line)) {
      const std::vector<std::string> cells = SplitCsvLine(line);
      if (std::stod(cells[column("lambda")]) != 0.0) continue;
      found = true;
      for (int k = 1; k <= 5; ++k) {
        const std::string index = std::to_string(k);
        EXPECT_EQ(cells[column("parity_" + index)], "1");
        EXPECT_EQ(cells[column("across_" + index)], std::to_string(k - 1));
        EXPECT_EQ(cells[column("along_" + index)], "0");
      }
    }
    EXPECT_TRUE(found) << "no point at p = 0 on the primary branch";
  }
  // Printed, and in the AUTO table as UZ (type -4).
  EXPECT_NE(result.out.find("  user 1        on branch 0: p = "), std::string::npos) << result.out;
  EXPECT_NE(ReadFile(Path("out") + "/b.platebif").find("  -4"), std::string::npos);
  // Shapes: the user points' states, the pitchfork's critical mode, the branch ends.
  const JsonValue index = ReadJson(Path("out") + "/shapes/index.json");
  int user_states = 0, critical = 0;
  for (const JsonValue& shape : index.Find("shapes")->Elements()) {
    const std::string name = shape.Find("name")->AsString();
    for (const char* extension : {".csv", ".vtk", ".json"}) {
      EXPECT_TRUE(fs::is_regular_file(Path("out") + "/shapes/" + name + extension)) << name << extension;
    }
    if (name.rfind("user01_", 0) == 0 && shape.Find("kind")->AsString() == "state") ++user_states;
    if (shape.Find("kind")->AsString() == "critical_mode") {
      ++critical;
      EXPECT_EQ(shape.Find("character")->AsString(), "1st bending");
    }
  }
  EXPECT_EQ(user_states, 3);
  EXPECT_EQ(critical, 1);
}

// A depth-2 diagram of the c = 1 panel (8 x 4) to p = 60 holds the
// eta-antisymmetric torsional branches bif2+- (second pitchfork, p = 45.89):
// their tip W(1, 1/2) is zero by symmetry (exactly, up to rounding), so
// against the tip they lie on the trivial axis. The default ordinate, the
// free corner, moves on every branch but the trivial one.
TEST_F(CliTest, DefaultObservableShowsEveryBranchOfADepthTwoDiagram) {
  const auto result =
      Run("trace --scene '" + ShippedScene("paper_translation.ini") +
          "' --plate.b 1.0 --ritz.nx 8 --ritz.ny 4 --depth 2 --continuation.to 60 --quiet --out '" + Path("out") + "'");
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const JsonValue summary = ReadJson(Path("out") + "/summary.json");
  EXPECT_EQ(summary.Find("observable")->AsString(), "corner");
  int hidden_by_tip = 0, branches = 0;
  for (const JsonValue& branch : summary.Find("branches")->Elements()) {
    if (branch.Find("depth")->AsNumber(0) == 0) continue;
    std::istringstream csv(ReadFile(Path("out") + "/" + branch.Find("file")->AsString()));
    std::string line;
    std::getline(csv, line);
    const std::vector<std::string> header = SplitCsvLine(line);
    const auto column = [&](const std::string& name) {
      return static_cast<int>(std::find(header.begin(), header.end(), name) - header.begin());
    };
    double tip = 0.0, corner = 0.0;
    while (std::getline(csv, line)) {
      const std::vector<std::string> cells = SplitCsvLine(line);
      // The continuation's points are exactly symmetric; a special point's row
      // (type 1 or 2) is the located state, symmetric only to the locator's
      // accuracy (a tip of 2e-11 where bif2+ breaks its symmetry), so the
      // claim is about the former.
      const std::string type = cells[column("type")];
      if (type == "1" || type == "2") continue;
      tip = std::max(tip, std::abs(std::stod(cells[column("tip")])));
      corner = std::max(corner, std::abs(std::stod(cells[column("corner")])));
    }
    ++branches;
    if (tip < 1e-12) ++hidden_by_tip;
    EXPECT_GT(corner, 1e-2) << branch.Find("file")->AsString() << " lies on the axis of the default diagram";
  }
  EXPECT_GE(branches, 6);
  EXPECT_EQ(hidden_by_tip, 2) << "bif2+ and bif2-, the antisymmetric pair, are invisible against the tip";
}

TEST_F(CliTest, TraceRefusesBadUserLoads) {
  const std::string scene = "'" + ShippedScene("paper_translation.ini") + "'";
  auto result = Run("trace --scene " + scene + " --continuation.at '10, x' --out '" + Path("o") + "'");
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_EQ(result.err,
            "platebif trace: continuation.at = 10, x: 'x' is not a finite number; give loads in "
            "continuation.parameter's units, e.g. 10, 12.5\n");
  result = Run("trace --scene " + scene + " --continuation.at 99 --out '" + Path("o") + "'");
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_NE(result.err.find("continuation.at = 99: 99 is outside the load range [0, "), std::string::npos)
      << result.err;
  EXPECT_FALSE(fs::exists(Path("o")));
}

}  // namespace
}  // namespace platebif
