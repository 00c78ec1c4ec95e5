#include "settings/scene_file.h"
#include "settings/scene_options.h"

#include <cmath>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <boost/program_options.hpp>

#include "io/usage_error.h"
#include "problems/plate_basis.h"
#include "settings/option_table.h"

namespace platebif {
namespace {

namespace po = boost::program_options;

SceneSetup FromIni(const std::string& ini) {
  po::options_description options;
  AddSceneOptions(&options);
  std::istringstream in(ini);
  po::variables_map values;
  po::store(po::parse_config_file(in, options, false), values);
  po::notify(values);
  return SceneSetupFromOptions(values);
}

std::string ErrorOf(const std::string& ini) {
  try {
    FromIni(ini);
  } catch (const UsageError& error) {
    return error.what();
  }
  return "no error";
}

const char kPanel[] =
    "[plate]\n"
    "a = 1.0\n"
    "b = 0.5\n"
    "h = 0.005\n"
    "E = 7e10\n"
    "rho = 2700\n";

// A few ulps of the conversions (tests/problems/scene_test.cc).
constexpr double kRoundTrip = 1e-14;

TEST(SceneFile, EmptyFileGivesTheDocumentedDefaults) {
  const SceneSetup setup = FromIni("");
  EXPECT_EQ(setup.scene.kind, SceneKind::kRest);
  EXPECT_EQ(setup.scene.model.aspect_ratio, 1.0);
  EXPECT_EQ(setup.scene.model.poisson_ratio, 0.3);
  EXPECT_EQ(setup.scene.load, 0.0);
  EXPECT_FALSE(setup.scene.has_physical_plate);
  EXPECT_EQ(setup.ritz.basis, RitzBasisKind::kLegendre);
  EXPECT_EQ(setup.plate_model, PlateModelKind::kPlate) << "a plate unless the scene asks for the strip";
  EXPECT_FALSE(setup.ritz_sizes_given) << "no ritz sizes: the tolerance chooses them";
  EXPECT_EQ(setup.ritz.symmetry, ParitySubspace::kAll);
  EXPECT_EQ(setup.mode_count, 5);
}

TEST(SceneFile, StripIsANamedChoiceAndRitzNyOneAloneIsRefused) {
  const SceneSetup strip = FromIni("[plate]\nmodel = strip\n[ritz]\nnx = 10\n");
  EXPECT_EQ(strip.plate_model, PlateModelKind::kStrip);
  EXPECT_EQ(strip.ritz.ny, 1);
  EXPECT_TRUE(strip.ritz_sizes_given);
  try {
    FromIni("[ritz]\nnx = 10\nny = 1\n");
    FAIL() << "expected ritz.ny = 1 on a plate to be refused";
  } catch (const UsageError& error) {
    EXPECT_EQ(std::string(error.what()),
              "ritz.ny = 1: plate.model = plate needs ritz.ny >= 2 (the width's own functions); W independent of "
              "eta, the wide-plate limit, is plate.model = strip");
  }
  try {
    FromIni("[plate]\nmodel = strip\n[ritz]\nny = 4\n");
    FAIL() << "expected ritz.ny = 4 on the strip to be refused";
  } catch (const UsageError& error) {
    EXPECT_NE(std::string(error.what()).find("ritz.ny = 4: plate.model = strip"), std::string::npos) << error.what();
  }
}

TEST(SceneFile, DimensionlessSceneIsTakenAsGiven) {
  const SceneSetup setup = FromIni(
      "[scene]\nkind = rotation\n[plate]\nc = 0.25\nnu = 0.2\n[motion]\nr = -2\ngamma2 = 3.5\n"
      "[ritz]\nnx = 8\nny = 4\nsymmetry = symmetric\n[modes]\ncount = 3\n");
  EXPECT_EQ(setup.scene.kind, SceneKind::kRotation);
  EXPECT_EQ(setup.scene.model.kind, SceneKind::kRotation);
  EXPECT_EQ(setup.scene.model.aspect_ratio, 0.25);
  EXPECT_EQ(setup.scene.model.poisson_ratio, 0.2);
  EXPECT_EQ(setup.scene.model.hub_radius_ratio, -2.0);
  EXPECT_EQ(setup.scene.load, 3.5);
  EXPECT_EQ(setup.ritz.nx, 8);
  EXPECT_EQ(setup.ritz.ny, 4);
  EXPECT_EQ(setup.ritz.symmetry, ParitySubspace::kSymmetric);
  EXPECT_EQ(setup.mode_count, 3);
}

TEST(SceneFile, PhysicalTranslationConvertsToDimensionless) {
  const SceneSetup setup = FromIni(std::string("[scene]\nkind = translation\n") + kPanel + "[motion]\nA = 200\n");
  ASSERT_TRUE(setup.scene.has_physical_plate);
  EXPECT_EQ(setup.scene.model.aspect_ratio, 0.5) << "expected c = b / a";
  // p = A rho h a^3 / D = 200 * 1053 / 62500 (D = 31250/39 N m).
  EXPECT_NEAR(setup.scene.load, 3.3696, 3.3696 * kRoundTrip) << "expected p = 3.3696";
}

TEST(SceneFile, PhysicalRotationConvertsToDimensionless) {
  const SceneSetup setup =
      FromIni(std::string("[scene]\nkind = rotation\n") + kPanel + "[motion]\nR = -2\nOmega = 10\n");
  ASSERT_TRUE(setup.scene.has_physical_hub);
  EXPECT_EQ(setup.scene.hub_radius, -2.0);
  EXPECT_EQ(setup.scene.model.hub_radius_ratio, -2.0) << "expected r = R / a";
  EXPECT_NEAR(setup.scene.load, 1.6848, 1.6848 * kRoundTrip) << "expected gamma^2 = 100 * 1053 / 62500";
}

TEST(SceneFile, PaperBasisDefaultsToOneFunction) {
  const SceneSetup setup = FromIni("[ritz]\nbasis = paper\n");
  EXPECT_EQ(setup.ritz.basis, RitzBasisKind::kPaper);
  EXPECT_EQ(setup.ritz.nx, 1) << "expected the single assumed mode";
}

TEST(SceneFile, OutOfRangeValuesNameTheOptionValueAndRule) {
  // The option table's rule (settings/option_table.h), against the isotropic
  // range of Poisson's ratio, -1 < nu < 1/2 (positive definite elastic energy).
  const std::string nu_rule = FindOption(SceneOptionTable(), "plate.nu").rule;
  EXPECT_EQ(nu_rule, "must satisfy -1 < nu < 0.5");
  EXPECT_EQ(ErrorOf("[plate]\nnu = 0.7\n"), "plate.nu = 0.7: " + nu_rule);
  EXPECT_EQ(ErrorOf("[plate]\nnu = -1\n"), "plate.nu = -1: " + nu_rule);
  EXPECT_EQ(ErrorOf("[plate]\nnu = 0.5\n"), "plate.nu = 0.5: " + nu_rule);
  EXPECT_EQ(ErrorOf("[plate]\nnu = nan\n"), "plate.nu = nan: " + nu_rule);
  EXPECT_EQ(ErrorOf("[plate]\na = -1\n"), "plate.a = -1: must be finite and > 0");
  EXPECT_EQ(ErrorOf("[plate]\nE = 0\n"), "plate.E = 0: must be finite and > 0");
  EXPECT_EQ(ErrorOf("[plate]\nrho = nan\n"), "plate.rho = nan: must be finite and > 0");
  EXPECT_EQ(ErrorOf("[plate]\nh = inf\n"), "plate.h = inf: must be finite and > 0");
  // plate.c's range: kMinAspectRatio < c < kMaxAspectRatio (problems/plate_model.h).
  EXPECT_EQ(ErrorOf("[plate]\nc = 0\n"), "plate.c = 0: must satisfy 1e-04 < c < 1e+08");
  EXPECT_EQ(ErrorOf("[plate]\nc = 1e308\n"), "plate.c = 1e+308: must satisfy 1e-04 < c < 1e+08");
  EXPECT_EQ(ErrorOf("[scene]\nkind = rotation\n[motion]\nr = inf\n"), "motion.r = inf: must be finite");
  EXPECT_EQ(ErrorOf(std::string("[scene]\nkind = rotation\n") + kPanel + "[motion]\nR = inf\n"),
            "motion.R = inf: must be finite");
  EXPECT_EQ(ErrorOf(std::string("[scene]\nkind = translation\n") + kPanel + "[motion]\nA = -inf\n"),
            "motion.A = -inf: must be finite");
  EXPECT_EQ(ErrorOf(std::string("[scene]\nkind = rotation\n") + kPanel + "[motion]\nOmega = nan\n"),
            "motion.Omega = nan: must be finite");
  EXPECT_EQ(ErrorOf("[scene]\nkind = translation\n[motion]\np = nan\n"), "motion.p = nan: must be finite");
  EXPECT_EQ(ErrorOf("[scene]\nkind = rotation\n[motion]\ngamma2 = -1\n"),
            "motion.gamma2 = -1: must be finite and >= 0");
  EXPECT_EQ(ErrorOf("[ritz]\nnx = 0\n"), "ritz.nx = 0: " + kRitzSizeRule.Rule("nx"));
  EXPECT_EQ(ErrorOf("[ritz]\nny = 0\n"), "ritz.ny = 0: " + kRitzSizeRule.Rule("ny"));
  EXPECT_EQ(ErrorOf("[modes]\ncount = 0\n"), "modes.count = 0: must be an integer >= 1");
}

TEST(SceneFile, UnknownNamesListTheAllowedOnes) {
  EXPECT_EQ(ErrorOf("[scene]\nkind = spin\n"), "scene.kind = spin: must be one of rest, translation, rotation");
  EXPECT_EQ(ErrorOf("[ritz]\nbasis = fourier\n"),
            "ritz.basis = fourier: must be one of legendre, paper, graded, enriched");
  EXPECT_EQ(ErrorOf("[ritz]\nsymmetry = odd\n"), "ritz.symmetry = odd: must be one of all, symmetric, antisymmetric");
  EXPECT_EQ(ErrorOf("[ritz]\nbasis = paper\nnx = 3\n"),
            "ritz.nx = 3: the paper basis is the single assumed mode, so ritz.nx must be 1");
}

TEST(SceneFile, BothFormsOfOneQuantityConflict) {
  EXPECT_EQ(ErrorOf(std::string(kPanel) + "c = 0.5\n"),
            "plate.c = 0.5: conflicts with plate.b = 0.5; give the dimensionless form or the physical one, not both");
  const std::string rotation = std::string("[scene]\nkind = rotation\n") + kPanel;
  EXPECT_EQ(ErrorOf(rotation + "[motion]\nr = -2\nR = -2\n"),
            "motion.r = -2: conflicts with motion.R = -2; give the dimensionless form or the physical one, not both");
  EXPECT_EQ(ErrorOf(rotation + "[motion]\ngamma2 = 1\nOmega = 3\n"),
            "motion.gamma2 = 1: conflicts with motion.Omega = 3; give the dimensionless form or the physical one, "
            "not both");
  EXPECT_EQ(ErrorOf(std::string("[scene]\nkind = translation\n") + kPanel + "[motion]\np = 1\nA = 3\n"),
            "motion.p = 1: conflicts with motion.A = 3; give the dimensionless form or the physical one, not both");
}

TEST(SceneFile, IncompletePhysicalPlateIsAnError) {
  EXPECT_EQ(ErrorOf("[plate]\nb = 0.5\n"),
            "plate.b = 0.5: a physical plate needs all of plate.a, plate.b, plate.h, plate.E and plate.rho; "
            "plate.a is missing");
  EXPECT_EQ(ErrorOf("[plate]\na = 1\nb = 0.5\nh = 0.005\nE = 7e10\n"),
            "plate.a = 1: a physical plate needs all of plate.a, plate.b, plate.h, plate.E and plate.rho; "
            "plate.rho is missing");
}

TEST(SceneFile, PhysicalMotionNeedsAPhysicalPlate) {
  EXPECT_EQ(ErrorOf("[scene]\nkind = translation\n[motion]\nA = 100\n"),
            "motion.A = 100: a physical motion needs a physical plate (plate.a, plate.b, plate.h, plate.E, "
            "plate.rho); give motion.p instead");
  EXPECT_EQ(ErrorOf("[scene]\nkind = rotation\n[motion]\nR = -2\n"),
            "motion.R = -2: a physical motion needs a physical plate (plate.a, plate.b, plate.h, plate.E, "
            "plate.rho); give motion.r instead");
  EXPECT_EQ(ErrorOf("[scene]\nkind = rotation\n[motion]\nOmega = 3\n"),
            "motion.Omega = 3: a physical motion needs a physical plate (plate.a, plate.b, plate.h, plate.E, "
            "plate.rho); give motion.gamma2 instead");
}

TEST(SceneFile, MotionOptionOfAnotherKindIsAnError) {
  EXPECT_EQ(ErrorOf(std::string("[scene]\nkind = rotation\n") + kPanel + "[motion]\nA = 100\n"),
            "motion.A = 100: not an option of a rotation scene (scene.kind = rotation takes motion.r or motion.R, "
            "and motion.gamma2 or motion.Omega)");
  EXPECT_EQ(ErrorOf("[scene]\nkind = translation\n[motion]\nr = 1\n"),
            "motion.r = 1: not an option of a translation scene (scene.kind = translation takes motion.p or "
            "motion.A)");
  EXPECT_EQ(ErrorOf("[motion]\np = 1\n"),
            "motion.p = 1: not an option of a rest scene (scene.kind = rest takes no motion options)");
}

}  // namespace
}  // namespace platebif
