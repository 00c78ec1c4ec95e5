#ifndef PLATEBIF_CONTINUATION_EIGENVALUE_LOCUS_H_
#define PLATEBIF_CONTINUATION_EIGENVALUE_LOCUS_H_

#include <functional>
#include <limits>
#include <string>

#include <vector>
#include "core/run_status.h"

#include <Eigen/Dense>

#include "continuation/location_status.h"
#include "continuation/pencil_family.h"
#include "continuation/pseudo_arclength.h"

namespace platebif {

// The k-th critical load of a known trivial branch followed in a second
// parameter mu: a two-parameter (codimension-one) continuation on the
// extended system
//   (sigma A(mu) + B(mu)) v = 0,   (v^T v - 1) / 2 = 0,
// in the unknowns (v, sigma), sigma = 1 / lambda, with the pseudo-arclength
// driver in the parameter mu. Writing the load as sigma keeps the system
// regular where lambda_c runs to infinity: sigma passes through zero, which
// is where the softening region ends (a finite critical load ceases to exist).
struct LocusPoint {
  static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  double mu = kNaN;
  double sigma = kNaN;   // 1 / lambda_c
  double lambda = kNaN;  // lambda_c; NaN where sigma <= 0 (no positive critical load)
  Eigen::VectorXd mode;  // v, unit 2-norm
  int rank = 0;          // the tracked load is the rank-th positive one (1-based); 0 if sigma <= 0
  double kappa = kNaN;   // post-buckling coefficient, if the caller gives one
  int iterations = 0;
  double arclength = 0.0;
};

enum class LocusEventType {
  kModeInteraction,  // the tracked load crosses another one: a double eigenvalue
  kThreshold,        // sigma = 0: lambda_c -> infinity, the softening region ends
  kKappaSignChange,  // the pitchfork turns from super- to subcritical or back
};
std::string ToString(LocusEventType type);

struct LocusEvent {
  static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  LocusEventType type = LocusEventType::kThreshold;
  double mu = kNaN;
  double lambda = kNaN;  // NaN at a threshold
  double sigma = kNaN;
  double bracket_low = kNaN;  // mu bracket
  double bracket_high = kNaN;
  double precision = kNaN;  // relative width of the mu bracket
  bool converged = false;
  LocationStatus status = LocationStatus::kNotRun;
  std::string message;  // "converged" or why not
  int point_before = -1;
};

class EigenvalueLocus {
 public:
  struct Options {
    PseudoArclength::Options continuation;  // parameter_min/max: the mu range
    int mode = 1;                           // k: which positive critical load at the start, >= 1
    double tolerance = 1e-12;               // relative mu tolerance of events, in [1e-14, 1e-2]
    int max_location_iterations = 60;
    // kappa(v, lambda, mu): the pitchfork's post-buckling coefficient; may be empty.
    std::function<double(const Eigen::VectorXd&, double, double)> kappa;
    // *field (if not null) names the failing field ("mode", "continuation.ds_min").
    bool IsValid(std::string* error, std::string* field = nullptr) const;
    static constexpr ValueRule kModeRule = AtLeast(1);  // the option layer states it (io/value_rule.h)
  };

  struct Summary {
    using Status = RunStatus;  // core/run_status.h
    Status status = Status::kNotRun;
    std::string message = "not run";
    int points = 0;
    int corrector_iterations = 0;
    double seconds_total = 0.0;
    double seconds_trace = 0.0;
    double seconds_events = 0.0;
    bool IsUsable() const { return HasResult(status); }
    std::string BriefReport() const;
  };
  static std::string ToString(Summary::Status status);

  struct Result {
    std::vector<LocusPoint> points;  // ordered by mu along the locus
    std::vector<LocusEvent> events;
    Summary summary;
  };

  EigenvalueLocus(const PencilFamily& family, const Options& options);
  // From the options' mode-th positive critical load at mu0, both ways to the bounds.
  Result Trace(double mu0);

 private:
  // (v, sigma) of the options' mode-th positive critical load at mu0; false
  // (summary failed, with the reason) if the pencil has fewer.
  bool StartVector(double mu0, Eigen::VectorXd* x0, Summary* summary) const;
  // A locus point from (v, sigma) at mu: lambda, the load's rank, kappa.
  void Describe(const Eigen::VectorXd& x, double mu, LocusPoint* point) const;
  // Thresholds, mode interactions and kappa sign changes between the branch's
  // points (result->points describe them), each located to the tolerance.
  void LocateEvents(const ParameterizedSystem& system, const std::vector<BranchPoint>& branch, Result* result,
                    std::vector<std::string>* problems) const;
  // Points, status and message.
  void Finish(const std::vector<std::string>& problems, bool interrupted, Result* result) const;

  const PencilFamily& family_;
  Options options_;
};

}  // namespace platebif

#endif  // PLATEBIF_CONTINUATION_EIGENVALUE_LOCUS_H_
