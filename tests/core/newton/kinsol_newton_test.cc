#include "core/newton/kinsol_newton.h"

#include <cmath>
#include <functional>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>
#include <Eigen/Dense>

#include "core/newton/nonlinear_system.h"

namespace platebif {
namespace {

using Status = KinsolNewton::Summary::Status;

// F(x, y) = (x^2 + y^2 - 4, x - y): root (sqrt 2, sqrt 2) in the first
// quadrant, regular (det J = -4 sqrt 2 there). Records ||F||_inf at every
// distinct point it is evaluated at, i.e. at every Newton iterate.
class CircleLine final : public NonlinearSystem {
 public:
  int Size() const override { return 2; }
  void Residual(const Eigen::Ref<const Eigen::VectorXd>& y, Eigen::Ref<Eigen::VectorXd> residual) const override {
    residual(0) = y(0) * y(0) + y(1) * y(1) - 4.0;
    residual(1) = y(0) - y(1);
    if (points_.empty() || points_.back() != Eigen::Vector2d(y)) {
      points_.push_back(y);
      norms_.push_back(residual.lpNorm<Eigen::Infinity>());
    }
  }
  void Jacobian(const Eigen::Ref<const Eigen::VectorXd>& y, Eigen::Ref<Eigen::MatrixXd> jacobian) const override {
    jacobian << 2.0 * y(0), 2.0 * y(1), 1.0, -1.0;
  }
  const std::vector<double>& norms() const { return norms_; }

 private:
  mutable std::vector<Eigen::Vector2d> points_;
  mutable std::vector<double> norms_;
};

// A scalar equation f(x) = 0 given by f and f'.
class ScalarEquation final : public NonlinearSystem {
 public:
  ScalarEquation(std::function<double(double)> f, std::function<double(double)> derivative)
      : f_(std::move(f)), derivative_(std::move(derivative)) {}
  int Size() const override { return 1; }
  void Residual(const Eigen::Ref<const Eigen::VectorXd>& y, Eigen::Ref<Eigen::VectorXd> residual) const override {
    ++residual_calls_;
    residual(0) = f_(y(0));
  }
  void Jacobian(const Eigen::Ref<const Eigen::VectorXd>& y, Eigen::Ref<Eigen::MatrixXd> jacobian) const override {
    ++jacobian_calls_;
    jacobian(0, 0) = derivative_(y(0));
  }
  int residual_calls() const { return residual_calls_; }
  int jacobian_calls() const { return jacobian_calls_; }

 private:
  std::function<double(double)> f_;
  std::function<double(double)> derivative_;
  mutable int residual_calls_ = 0;
  mutable int jacobian_calls_ = 0;
};

ScalarEquation Arctangent() {
  return ScalarEquation([](double x) { return std::atan(x); }, [](double x) { return 1.0 / (1.0 + x * x); });
}

struct ResidualError : std::runtime_error {
  using std::runtime_error::runtime_error;
};
struct JacobianError : std::logic_error {
  using std::logic_error::logic_error;
};

// Throws ResidualError on the given call of Residual (1-based); f(x) = x - 1.
class ThrowingSystem final : public NonlinearSystem {
 public:
  ThrowingSystem(int throwing_residual_call, bool throw_in_jacobian)
      : throwing_residual_call_(throwing_residual_call), throw_in_jacobian_(throw_in_jacobian) {}
  int Size() const override { return 1; }
  void Residual(const Eigen::Ref<const Eigen::VectorXd>& y, Eigen::Ref<Eigen::VectorXd> residual) const override {
    if (++calls_ == throwing_residual_call_) throw ResidualError("residual failed");
    residual(0) = y(0) * y(0) - 1.0;
  }
  void Jacobian(const Eigen::Ref<const Eigen::VectorXd>& y, Eigen::Ref<Eigen::MatrixXd> jacobian) const override {
    if (throw_in_jacobian_) throw JacobianError("jacobian failed");
    jacobian(0, 0) = 2.0 * y(0);
  }

 private:
  int throwing_residual_call_;
  bool throw_in_jacobian_;
  mutable int calls_ = 0;
};

std::string InvalidOptionsMessage(const KinsolNewton::Options& options) {
  try {
    KinsolNewton solver(1, options);
  } catch (const std::invalid_argument& error) {
    return error.what();
  }
  return "no exception";
}

TEST(KinsolNewton, CircleLineConvergesQuadratically) {
  CircleLine system;
  KinsolNewton::Options options;
  // 1e-13 asks for a residual near rounding (|F| ~ 4 eps) so the value check
  // below can hold to 1e-12: |dy| <= ||J^{-1}|| |F| with ||J^{-1}|| ~ 1.
  options.residual_tolerance = 1e-13;
  KinsolNewton solver(2, options);
  Eigen::VectorXd y(2);
  y << 2.0, 1.0;
  const KinsolNewton::Summary summary = solver.Solve(system, &y);
  ASSERT_EQ(summary.status, Status::kConverged) << "expected converged, got " << summary.FullReport();
  EXPECT_TRUE(summary.IsUsable()) << "expected a converged summary to be usable";
  const double root = std::sqrt(2.0);
  // 1e-12: see residual_tolerance above.
  EXPECT_NEAR(y(0), root, 1e-12) << "expected x = sqrt(2), got " << y(0);
  EXPECT_NEAR(y(1), root, 1e-12) << "expected y = sqrt(2), got " << y(1);
  EXPECT_LE(summary.residual_norm, 1e-13) << "expected ||F||_inf <= 1e-13, got " << summary.residual_norm;
  // The summary's residual is F at the returned y, bit for bit (callers reuse it).
  Eigen::VectorXd residual_at_y(2);
  system.Residual(y, residual_at_y);
  ASSERT_EQ(summary.residual.size(), 2);
  EXPECT_EQ(summary.residual, residual_at_y)
      << "expected F(y) = " << residual_at_y.transpose() << ", got " << summary.residual.transpose();
  // Exact Newton from ||F|| = 1 needs ~5 iterations (1, 0.5, 1e-2, 1e-5, 1e-11, eps).
  EXPECT_LE(summary.iterations, 6) << "expected <= 6 iterations, got " << summary.iterations;
  EXPECT_GE(summary.iterations, 1) << "expected at least one iteration";
  EXPECT_EQ(summary.jacobian_evaluations, summary.iterations)
      << "expected one Jacobian per iteration (exact Newton), got " << summary.jacobian_evaluations << " for "
      << summary.iterations << " iterations";

  // Quadratic rate: r_{k+1} <= C r_k^2 once in the basin. For this F,
  // C = ||F''|| ||J^{-1}||^2 / 2 ~ 0.1; 1 leaves a wide margin yet fails any
  // linear rate (a modified Newton would give r_{k+1} ~ r_k / 10).
  const std::vector<double>& norms = system.norms();
  int quadratic_steps = 0;
  for (std::size_t k = 0; k + 1 < norms.size(); ++k) {
    // Below 1e-14 rounding dominates and no rate can be seen.
    if (norms[k] < 0.1 && norms[k + 1] > 1e-14) {
      ++quadratic_steps;
      EXPECT_LE(norms[k + 1], 1.0 * norms[k] * norms[k])
          << "expected quadratic decrease from " << norms[k] << ", got " << norms[k + 1];
    }
  }
  EXPECT_GE(quadratic_steps, 2) << "expected at least 2 steps in the quadratic regime, got " << quadratic_steps;
}

TEST(KinsolNewton, SolvedInitialGuessConvergesWithZeroIterations) {
  CircleLine system;
  KinsolNewton solver(2, KinsolNewton::Options());
  Eigen::VectorXd y(2);
  y << std::sqrt(2.0), std::sqrt(2.0);
  const Eigen::VectorXd initial = y;
  const KinsolNewton::Summary summary = solver.Solve(system, &y);
  EXPECT_EQ(summary.status, Status::kConverged) << "expected converged, got " << summary.FullReport();
  EXPECT_EQ(summary.iterations, 0) << "expected 0 iterations, got " << summary.iterations;
  EXPECT_EQ(summary.residual_evaluations, 1) << "expected only the initial check, got " << summary.residual_evaluations;
  EXPECT_EQ(y, initial) << "expected y unchanged, got " << y.transpose();
}

TEST(KinsolNewton, NoRealRootEndsUnusableWithinMaxIterations) {
  // x^2 + 1 = 0 has no real root: Newton wanders chaotically.
  for (const bool line_search : {false, true}) {
    ScalarEquation system([](double x) { return x * x + 1.0; }, [](double x) { return 2.0 * x; });
    KinsolNewton::Options options;
    options.line_search = line_search;
    KinsolNewton solver(1, options);
    Eigen::VectorXd y(1);
    y << 0.5;
    testing::internal::CaptureStderr();
    const KinsolNewton::Summary summary = solver.Solve(system, &y);
    const std::string printed = testing::internal::GetCapturedStderr();
    EXPECT_FALSE(summary.IsUsable()) << "line_search = " << line_search << ": expected unusable, got "
                                     << summary.FullReport();
    EXPECT_NE(summary.status, Status::kConverged) << "line_search = " << line_search;
    EXPECT_NE(summary.status, Status::kNotRun) << "line_search = " << line_search;
    EXPECT_LE(summary.iterations, options.max_iterations)
        << "line_search = " << line_search << ": expected <= " << options.max_iterations << " iterations, got "
        << summary.iterations;
    EXPECT_EQ(summary.residual_evaluations, system.residual_calls()) << "expected every residual call counted";
    EXPECT_EQ(summary.jacobian_evaluations, system.jacobian_calls()) << "expected every Jacobian call counted";
    EXPECT_EQ(printed, "") << "expected KINSOL's messages captured, not printed; got " << printed;
    EXPECT_NE(summary.message.find("KINSOL"), std::string::npos)
        << "expected KINSOL's own message in the summary, got " << summary.message;
  }
}

TEST(KinsolNewton, LineSearchRescuesNewtonOvershoot) {
  // atan(x) = 0 from x0 = 2 > 1.39: each full Newton step overshoots farther
  // (2, -3.5, 14, -279, ...) until KINSOL's step cap stops it as diverging.
  KinsolNewton::Options options;
  options.max_iterations = 30;
  {
    ScalarEquation system = Arctangent();
    KinsolNewton plain(1, options);
    Eigen::VectorXd y(1);
    y << 2.0;
    const KinsolNewton::Summary summary = plain.Solve(system, &y);
    EXPECT_FALSE(summary.IsUsable()) << "expected plain Newton to fail, got " << summary.FullReport();
    EXPECT_GT(std::abs(y(0)), 2.0) << "expected plain Newton to move away from the root, got " << y(0);
  }
  {
    ScalarEquation system = Arctangent();
    options.line_search = true;
    KinsolNewton damped(1, options);
    Eigen::VectorXd y(1);
    y << 2.0;
    const KinsolNewton::Summary summary = damped.Solve(system, &y);
    ASSERT_EQ(summary.status, Status::kConverged) << "expected converged, got " << summary.FullReport();
    // 1e-10: |x| = |atan(x)| near 0, bounded by residual_tolerance.
    EXPECT_NEAR(y(0), 0.0, 1e-10) << "expected root 0, got " << y(0);
  }
}

TEST(KinsolNewton, ExceptionInResidualPropagatesWithItsType) {
  KinsolNewton solver(1, KinsolNewton::Options());
  // Call 1 is the wrapper's own check, 2 is KINSOL's initial evaluation,
  // 3 is inside KINSOL's first Newton step: both of the latter unwind via
  // the callback, not through C frames.
  for (const int throwing_call : {1, 2, 3}) {
    ThrowingSystem system(throwing_call, false);
    Eigen::VectorXd y(1);
    y << 3.0;
    EXPECT_THROW(solver.Solve(system, &y), ResidualError)
        << "expected ResidualError from residual call " << throwing_call;
  }
  // The solver stays usable after an exception.
  ThrowingSystem healthy(-1, false);
  Eigen::VectorXd y(1);
  y << 3.0;
  const KinsolNewton::Summary summary = solver.Solve(healthy, &y);
  EXPECT_EQ(summary.status, Status::kConverged)
      << "expected converged after an exception, got " << summary.FullReport();
  // 1e-10: residual_tolerance on x^2 - 1 near x = 1 (slope 2).
  EXPECT_NEAR(y(0), 1.0, 1e-10) << "expected root 1, got " << y(0);
}

TEST(KinsolNewton, ExceptionInJacobianPropagatesWithItsType) {
  KinsolNewton solver(1, KinsolNewton::Options());
  ThrowingSystem system(-1, true);
  Eigen::VectorXd y(1);
  y << 3.0;
  EXPECT_THROW(solver.Solve(system, &y), JacobianError) << "expected JacobianError";
}

TEST(KinsolNewton, StallBelowStepToleranceIsNotConvergence) {
  // 1e-300 is unreachable: Newton reaches rounding (~1e-16), its steps fall
  // below step_tolerance and KINSOL returns the positive KIN_STEP_LT_STPTOL.
  CircleLine system;
  KinsolNewton::Options options;
  options.residual_tolerance = 1e-300;
  options.max_iterations = 50;
  KinsolNewton solver(2, options);
  Eigen::VectorXd y(2);
  y << 2.0, 1.0;
  const KinsolNewton::Summary summary = solver.Solve(system, &y);
  EXPECT_EQ(summary.status, Status::kStalled) << "expected stalled, got " << summary.FullReport();
  EXPECT_FALSE(summary.IsUsable()) << "expected a stalled solve to be unusable";
  EXPECT_NE(summary.message.find("KIN_STEP_LT_STPTOL"), std::string::npos)
      << "expected the flag name in the message, got " << summary.message;
}

TEST(KinsolNewton, SingularJacobianReportsLinearSolverFailure) {
  // f(x) = x^2 - 1 at x0 = 0: f'(0) = 0, the Newton system is singular.
  ScalarEquation system([](double x) { return x * x - 1.0; }, [](double x) { return 2.0 * x; });
  KinsolNewton solver(1, KinsolNewton::Options());
  Eigen::VectorXd y = Eigen::VectorXd::Zero(1);
  const KinsolNewton::Summary summary = solver.Solve(system, &y);
  EXPECT_EQ(summary.status, Status::kLinearSolverFailed)
      << "expected linear_solver_failed, got " << summary.FullReport();
}

TEST(KinsolNewton, NonFiniteResidualShortensStep) {
  // log(x) from x0 = 3: the full step lands at x = 3 - 3 log 3 < 0, where the
  // residual is NaN; the wrapper reports it as recoverable and KINSOL halves
  // the step instead of iterating on NaN.
  ScalarEquation system([](double x) { return std::log(x); }, [](double x) { return 1.0 / x; });
  KinsolNewton solver(1, KinsolNewton::Options());
  Eigen::VectorXd y(1);
  y << 3.0;
  const KinsolNewton::Summary summary = solver.Solve(system, &y);
  ASSERT_EQ(summary.status, Status::kConverged) << "expected converged, got " << summary.FullReport();
  // 1e-10: |x - 1| ~ |log x| <= residual_tolerance.
  EXPECT_NEAR(y(0), 1.0, 1e-10) << "expected root 1, got " << y(0);
}

TEST(KinsolNewton, NonFiniteInitialResidualIsCallbackFailure) {
  ScalarEquation system([](double x) { return std::log(x); }, [](double x) { return 1.0 / x; });
  KinsolNewton solver(1, KinsolNewton::Options());
  Eigen::VectorXd y(1);
  y << -1.0;
  const KinsolNewton::Summary summary = solver.Solve(system, &y);
  EXPECT_EQ(summary.status, Status::kCallbackFailed) << "expected callback_failed, got " << summary.FullReport();
  EXPECT_TRUE(std::isnan(summary.residual_norm)) << "expected NaN residual norm, got " << summary.residual_norm;
}

TEST(KinsolNewton, DefaultStepCapFromZeroGuessAndLargerMaxNewtonStep) {
  // x - 100 = 0 from 0: KINSOL's default cap max(1000 ||y0||, 1) = 1 allows
  // only unit steps, five in a row stop it as diverging. A larger cap lets
  // the one exact Newton step through.
  ScalarEquation system([](double x) { return x - 100.0; }, [](double) { return 1.0; });
  {
    KinsolNewton capped(1, KinsolNewton::Options());
    Eigen::VectorXd y = Eigen::VectorXd::Zero(1);
    const KinsolNewton::Summary summary = capped.Solve(system, &y);
    EXPECT_EQ(summary.status, Status::kFailed) << "expected failed (diverging), got " << summary.FullReport();
    // 1e-12: five unit steps of a linear problem are exact.
    EXPECT_NEAR(y(0), 5.0, 1e-12) << "expected five unit steps to x = 5, got " << y(0);
  }
  {
    KinsolNewton::Options options;
    options.max_newton_step = 1e6;
    KinsolNewton uncapped(1, options);
    Eigen::VectorXd y = Eigen::VectorXd::Zero(1);
    const KinsolNewton::Summary summary = uncapped.Solve(system, &y);
    EXPECT_EQ(summary.status, Status::kConverged) << "expected converged, got " << summary.FullReport();
    EXPECT_EQ(summary.iterations, 1) << "expected 1 iteration, got " << summary.iterations;
  }
}

TEST(KinsolNewton, RepeatedSolvesReportPerSolveCounts) {
  CircleLine system;
  KinsolNewton solver(2, KinsolNewton::Options());
  Eigen::VectorXd first(2);
  first << 2.0, 1.0;
  const KinsolNewton::Summary first_summary = solver.Solve(system, &first);
  Eigen::VectorXd second(2);
  second << 2.0, 1.0;
  const KinsolNewton::Summary second_summary = solver.Solve(system, &second);
  EXPECT_EQ(second_summary.iterations, first_summary.iterations)
      << "expected equal counts, got " << first_summary.iterations << " then " << second_summary.iterations;
  EXPECT_EQ(second_summary.residual_evaluations, first_summary.residual_evaluations)
      << "expected equal counts, got " << first_summary.residual_evaluations << " then "
      << second_summary.residual_evaluations;
  EXPECT_EQ(second, first) << "expected identical solutions";
}

TEST(KinsolNewton, MovedSolverStillSolves) {
  CircleLine system;
  KinsolNewton original(2, KinsolNewton::Options());
  KinsolNewton moved(std::move(original));
  Eigen::VectorXd y(2);
  y << 2.0, 1.0;
  EXPECT_EQ(moved.Solve(system, &y).status, Status::kConverged) << "expected the moved-to solver to converge";
  KinsolNewton assigned(1, KinsolNewton::Options());
  assigned = std::move(moved);
  EXPECT_EQ(assigned.Size(), 2) << "expected size 2 after move assignment";
  y << 2.0, 1.0;
  EXPECT_EQ(assigned.Solve(system, &y).status, Status::kConverged) << "expected the move-assigned solver to converge";
}

TEST(KinsolNewton, SizeMismatchThrows) {
  CircleLine system;
  KinsolNewton solver(3, KinsolNewton::Options());
  Eigen::VectorXd y = Eigen::VectorXd::Zero(3);
  try {
    solver.Solve(system, &y);
    FAIL() << "expected std::invalid_argument, got no exception";
  } catch (const std::invalid_argument& error) {
    EXPECT_EQ(std::string(error.what()),
              "KinsolNewton::Solve: solver size = 3, system.Size() = 2, y->size() = 3. "
              "Violated: system.Size() == y->size() == solver size");
  }
  EXPECT_THROW(solver.Solve(system, nullptr), std::invalid_argument) << "expected a throw for null y";
}

TEST(KinsolNewton, InvalidOptionsThrowNamingFieldValueAndRule) {
  KinsolNewton::Options options;
  options.residual_tolerance = 0.0;
  EXPECT_EQ(InvalidOptionsMessage(options),
            "KinsolNewton::Options::residual_tolerance = 0. Violated: residual_tolerance > 0");
  options = KinsolNewton::Options();
  options.step_tolerance = -1e-3;
  EXPECT_EQ(InvalidOptionsMessage(options),
            "KinsolNewton::Options::step_tolerance = -0.001. Violated: step_tolerance > 0");
  options = KinsolNewton::Options();
  options.residual_tolerance = std::numeric_limits<double>::infinity();
  EXPECT_EQ(InvalidOptionsMessage(options),
            "KinsolNewton::Options::residual_tolerance = inf. Violated: residual_tolerance "
            "finite");
  options = KinsolNewton::Options();
  options.max_iterations = 0;
  EXPECT_EQ(InvalidOptionsMessage(options), "KinsolNewton::Options::max_iterations = 0. Violated: max_iterations >= 1");
  options = KinsolNewton::Options();
  options.max_newton_step = -2.5;
  EXPECT_EQ(InvalidOptionsMessage(options),
            "KinsolNewton::Options::max_newton_step = -2.5. Violated: max_newton_step >= 0");
  std::string error = "untouched";
  EXPECT_TRUE(KinsolNewton::Options().IsValid(&error)) << "expected defaults valid, got " << error;
  EXPECT_EQ(error, "untouched") << "expected no message for valid options";
}

TEST(KinsolNewton, InvalidSizeThrows) {
  try {
    KinsolNewton solver(0, KinsolNewton::Options());
    FAIL() << "expected std::invalid_argument, got no exception";
  } catch (const std::invalid_argument& error) {
    EXPECT_EQ(std::string(error.what()), "KinsolNewton: size = 0. Violated: size >= 1");
  }
}

// The interrupt poll inside KINSOL's iterations: atan(x) = 0 from x = 1.3
// converges in ~5 Newton iterations (each residual cubes the previous one);
// a poll that says stop from its `stop_at`-th call ends the solve at that
// callback with kInterrupted and no further evaluations, whichever callback
// (residual or Jacobian) it comes in, and a later solve with the poll quiet
// converges as if nothing happened.
TEST(KinsolNewton, AnInterruptInsideTheIterationsEndsItAtOnce) {
  for (int stop_at = 1; stop_at <= 4; ++stop_at) {
    ScalarEquation system = Arctangent();
    int polls = 0;
    bool quiet = false;
    KinsolNewton::Options options;
    options.interrupt_requested = [&] { return !quiet && ++polls >= stop_at; };
    KinsolNewton solver(1, options);
    Eigen::VectorXd y(1);
    y << 1.3;
    const KinsolNewton::Summary summary = solver.Solve(system, &y);
    EXPECT_EQ(summary.status, Status::kInterrupted) << "stop at poll " << stop_at << ": " << summary.FullReport();
    EXPECT_EQ(summary.message, "interrupted");
    EXPECT_FALSE(summary.IsUsable());
    EXPECT_EQ(polls, stop_at) << "no poll after the one that said stop";
    // The wrapper's own two evaluations (initial guess, returned y) and one per callback before the stop.
    EXPECT_LE(system.residual_calls() + system.jacobian_calls(), stop_at + 2);
    quiet = true;
    y << 1.3;
    const KinsolNewton::Summary again = solver.Solve(system, &y);
    EXPECT_EQ(again.status, Status::kConverged) << again.FullReport();
    EXPECT_NEAR(y(0), 0.0, 1e-10) << "the root of atan";
  }
}

TEST(KinsolNewton, SummaryStartsNotRunAndStatusNamesRoundTrip) {
  const KinsolNewton::Summary summary;
  EXPECT_EQ(summary.status, Status::kNotRun) << "expected kNotRun";
  EXPECT_EQ(summary.message, "not run");
  EXPECT_FALSE(summary.IsUsable()) << "expected a not-run summary to be unusable";
  EXPECT_TRUE(std::isnan(summary.residual_norm)) << "expected NaN, got " << summary.residual_norm;
  EXPECT_EQ(summary.BriefReport(), "KinsolNewton: not_run, 0 iterations, 0 residual evaluations, ||F||_inf = nan");
  for (const Status status :
       {Status::kNotRun, Status::kConverged, Status::kMaxIterations, Status::kLineSearchFailed, Status::kStalled,
        Status::kLinearSolverFailed, Status::kCallbackFailed, Status::kFailed, Status::kInterrupted}) {
    Status parsed = Status::kNotRun;
    const std::string name = KinsolNewton::ToString(status);
    ASSERT_TRUE(KinsolNewton::FromString(name, &parsed)) << "expected to parse " << name;
    EXPECT_EQ(parsed, status) << "expected " << name << " to round-trip";
  }
  Status untouched = Status::kStalled;
  EXPECT_FALSE(KinsolNewton::FromString("convergd", &untouched)) << "expected a typo rejected";
  EXPECT_EQ(untouched, Status::kStalled) << "expected status untouched on failure";
}

}  // namespace
}  // namespace platebif
