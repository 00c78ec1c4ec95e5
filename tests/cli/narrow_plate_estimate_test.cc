// Narrow plates just above the narrow-plate refusal (c = 0.0185 and 0.0235,
// translation at rest, nu = 0.3): every value `modes` certifies lies within
// its printed estimate of an independent reference, and every run refused
// names plate.c. The reference is the lower of two converged runs of other
// families, the graded 24 x 24 and the enriched 28 x 28 bases, which must agree
// to 1e-7: a Ritz value is an upper bound of the plate's (nested spaces,
// docs/model.md 3), so a value above the reference by more than its estimate
// is wrong by at least that much. Measured before the enriched runs' narrow
// plate rule (studies/estimated_modes.cc): enriched 12 x 12 at c = 0.0185 and
// 16 x 16 at c = 0.0114 printed estimates 2.4 to 3.6 and 1.4 to 1.8 times
// below their errors.

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "io/json_reader.h"
#include "tests/cli/cli_test_support.h"

namespace platebif {
namespace {

using testing_cli::CliTest;
using testing_cli::RunResult;

// varpi_1^2 at zero load or the first critical load of one run.
struct FirstValue {
  double value = std::nan("");
  bool certified = false;
  double estimate = std::nan("");
  std::string reason;
};

struct NarrowRun {
  int exit_code = -1;
  std::string err;
  FirstValue frequency, critical_load;
};

FirstValue ReadFirst(const JsonValue& document, const std::string& list, const std::string& key) {
  FirstValue first;
  const JsonValue* values = document.Find(list);
  if (values == nullptr || values->Elements().empty()) return first;
  const JsonValue& entry = values->Elements().front();
  first.value = entry.Find(key)->AsNumber(std::nan(""));
  first.certified = entry.Find("certified")->AsBool();
  first.estimate = entry.Find("error_estimate")->AsNumber(std::nan(""));
  if (const JsonValue* reason = entry.Find("error_reason")) first.reason = reason->AsString();
  return first;
}

class NarrowPlateEstimates : public CliTest {
 protected:
  NarrowRun Modes(double c, const std::string& basis, int n) const {
    const RunResult result =
        Run("modes --json --scene.kind translation --plate.c " + std::to_string(c) + " --ritz.basis " + basis +
            " --ritz.nx " + std::to_string(n) + " --ritz.ny " + std::to_string(n) + " --modes.count 1");
    NarrowRun run;
    run.exit_code = result.exit_code;
    run.err = result.err;
    if (result.exit_code != 0) return run;
    JsonValue document;
    std::string error;
    EXPECT_TRUE(ParseJson(result.out, &document, &error)) << error;
    run.frequency = ReadFirst(document, "frequencies", "varpi2");
    run.critical_load = ReadFirst(document, "critical_loads", "lambda");
    return run;
  }
};

// A certified value within its estimate of the reference (the reference's
// own estimate, below 5e-9 relative, is the 1e-8 slack).
void ExpectCovered(const FirstValue& value, double reference, const std::string& what) {
  if (!value.certified) {
    EXPECT_FALSE(value.reason.empty()) << what;
    return;
  }
  EXPECT_LE(std::abs(value.value - reference), value.estimate * std::abs(value.value) + 1e-8 * reference)
      << what << " = " << value.value << ", estimate " << value.estimate << ", reference " << reference;
}

TEST_F(NarrowPlateEstimates, EveryCertifiedValueIsWithinItsEstimateOfTheReference) {
  struct Case {
    const char* basis;
    int n;
  };
  const std::vector<Case> cases = {{"enriched", 12}, {"enriched", 16}, {"enriched", 20}, {"graded", 16},
                                   {"graded", 20},   {"legendre", 16}, {"legendre", 24}};
  for (const double c : {0.0185, 0.0235}) {
    const NarrowRun graded = Modes(c, "graded", 24), enriched = Modes(c, "enriched", 28);
    ASSERT_EQ(graded.exit_code, 0) << graded.err;
    ASSERT_EQ(enriched.exit_code, 0) << "c = " << c << ": " << enriched.err;
    const double frequency = std::min(graded.frequency.value, enriched.frequency.value);
    const double load = std::min(graded.critical_load.value, enriched.critical_load.value);
    ASSERT_NEAR(graded.frequency.value, enriched.frequency.value, 1e-7 * frequency) << "c = " << c;
    ASSERT_NEAR(graded.critical_load.value, enriched.critical_load.value, 1e-7 * load) << "c = " << c;
    for (const Case& one : cases) {
      const std::string what = "c = " + std::to_string(c) + ", " + one.basis + " " + std::to_string(one.n);
      const NarrowRun run = Modes(c, one.basis, one.n);
      if (run.exit_code != 0) {
        EXPECT_EQ(run.exit_code, 3) << what << ": " << run.err;
        EXPECT_NE(run.err.find("plate.c = "), std::string::npos) << what << ": " << run.err;
        continue;
      }
      ExpectCovered(run.frequency, frequency, what + " varpi_1^2");
      ExpectCovered(run.critical_load, load, what + " p_c");
    }
    // The default choice (no ritz options: the cheapest run that holds 1e-8).
    const RunResult chosen =
        Run("modes --json --scene.kind translation --plate.c " + std::to_string(c) + " --modes.count 1");
    ASSERT_EQ(chosen.exit_code, 0) << chosen.err;
    JsonValue document;
    std::string error;
    ASSERT_TRUE(ParseJson(chosen.out, &document, &error)) << error;
    ExpectCovered(ReadFirst(document, "frequencies", "varpi2"), frequency, "default varpi_1^2");
    ExpectCovered(ReadFirst(document, "critical_loads", "lambda"), load, "default p_c");
  }
}

// trace's first critical load and frequency (summary.json "accuracy") at
// c = 0.0185: the same rule as modes (the enriched 12 x 12 basis not
// certified, naming plate.c), the graded and Legendre 16 x 16 bases within
// their estimates of the reference (the default choice is checked by modes:
// its trace at n = 640 takes minutes).
TEST_F(NarrowPlateEstimates, TraceCertifiesOnlyWhatItsEstimateCovers) {
  const double c = 0.0185;
  const NarrowRun graded = Modes(c, "graded", 24), enriched = Modes(c, "enriched", 28);
  ASSERT_EQ(graded.exit_code, 0) << graded.err;
  ASSERT_EQ(enriched.exit_code, 0) << enriched.err;
  const double frequency = std::min(graded.frequency.value, enriched.frequency.value);
  const double load = std::min(graded.critical_load.value, enriched.critical_load.value);
  for (const std::string& ritz : {std::string(" --ritz.basis enriched --ritz.nx 12 --ritz.ny 12"),
                                  std::string(" --ritz.basis graded --ritz.nx 16 --ritz.ny 16"),
                                  std::string(" --ritz.basis legendre --ritz.nx 16 --ritz.ny 16")}) {
    const std::string out = Path("out");
    const RunResult result =
        Run("trace --scene.kind translation --plate.c 0.0185 --continuation.to 8 --out '" + out + "' --force" + ritz);
    ASSERT_EQ(result.exit_code, 0) << ritz << ": " << result.err;
    JsonValue document;
    std::string error;
    ASSERT_TRUE(ParseJson(testing_cli::ReadFile(out + "/summary.json"), &document, &error)) << error;
    const JsonValue* accuracy = document.Find("accuracy");
    ASSERT_NE(accuracy, nullptr);
    const FirstValue first_load = ReadFirst(*accuracy, "critical_loads", "value");
    const FirstValue first_frequency = ReadFirst(*accuracy, "frequencies_varpi2", "value");
    if (ritz.find("enriched") != std::string::npos) {
      EXPECT_FALSE(first_load.certified);
      EXPECT_NE(first_load.reason.find("plate.c = 0.0185 is narrow for the enriched runs"), std::string::npos)
          << first_load.reason;
      EXPECT_NE(result.out.find("p not certified"), std::string::npos) << result.out;
      continue;
    }
    EXPECT_TRUE(first_load.certified) << ritz << ": " << first_load.reason;
    ExpectCovered(first_load, load, "trace" + ritz + " p_c");
    ExpectCovered(first_frequency, frequency, "trace" + ritz + " varpi_1^2");
  }
}

// The two cases whose estimates fell short (above): not certified now, and
// the reason names plate.c and the remedy.
TEST_F(NarrowPlateEstimates, TheEnrichedRunsThatMissedTheirErrorAreNotCertified) {
  struct Case {
    double c;
    const char* shown;  // as the message prints it
    int n;
  };
  for (const Case& one : {Case{0.0185, "0.0185", 12}, Case{0.0114, "0.0114", 16}}) {
    const NarrowRun run = Modes(one.c, "enriched", one.n);
    ASSERT_EQ(run.exit_code, 0) << run.err;
    for (const FirstValue* value : {&run.frequency, &run.critical_load}) {
      EXPECT_FALSE(value->certified) << "c = " << one.c << ", n = " << one.n << ": estimate " << value->estimate;
      EXPECT_NE(value->reason.find(std::string("plate.c = ") + one.shown + " is narrow for the enriched runs"),
                std::string::npos)
          << value->reason;
    }
  }
}

// A basis past double precision for the plate is refused naming plate.c
// (problems/trivial_state_modes.cc). Legendre 24 x 24 at c = 0.007 gave
// varpi_1^2 = 11.73 inside the strip bounds [11.2498, 12.3624] of
// docs/model.md 7 (exit 0, the converged value is 11.2613, graded 20 x 20 to
// 4e-6): above 11.2761, its own 24 x 3 subspace's value, which no larger basis
// can exceed. The rounding of a basis past double precision depends on
// Eigen's code path: the portable (SSE2) build of the sanitizer pass gives
// 10.7461 for the same basis, below the strip's lower bound and refused by
// that check instead. Either refusal is right; a value printed with exit 0
// is not.
TEST_F(NarrowPlateEstimates, ARunPastDoublePrecisionIsRefusedNamingPlateC) {
  const NarrowRun run = Modes(0.007, "legendre", 24);
  EXPECT_EQ(run.exit_code, 3) << run.err;
  EXPECT_NE(run.err.find("internal consistency failure: varpi_1^2 at zero load = "), std::string::npos) << run.err;
  const bool above_its_subspace =
      run.err.find("= 11.73") != std::string::npos && run.err.find("lies above 11.276") != std::string::npos;
  const bool outside_the_strip_bounds = run.err.find("lies outside [11.2498, 12.3624]") != std::string::npos;
  EXPECT_TRUE(above_its_subspace || outside_the_strip_bounds)
      << "expected 11.73 above its 24 x 3 subspace's 11.276, or a value outside the strip bounds: " << run.err;
  EXPECT_NE(run.err.find("plate.c = 0.007"), std::string::npos) << run.err;
  const RunResult trace =
      Run("trace --scene.kind translation --plate.c 0.007 --ritz.nx 24 --ritz.ny 24 --continuation.to 8 --out '" +
          Path("out") + "'");
  EXPECT_EQ(trace.exit_code, 3) << trace.err;
  EXPECT_NE(trace.err.find("plate.c = 0.007"), std::string::npos) << trace.err;
}

}  // namespace
}  // namespace platebif
