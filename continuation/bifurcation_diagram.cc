#include "continuation/bifurcation_diagram.h"

#include "io/report_format.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace platebif {
namespace {

std::string Report(double value) { return FormatForReport(value, 12); }

using Clock = ReportClock;

// An interrupted branch is not a numerical problem: the summary's status says it.
bool RegularEnd(BranchEnd end) {
  return end == BranchEnd::kParameterBound || end == BranchEnd::kStateNormBound || end == BranchEnd::kNotRun ||
         end == BranchEnd::kConnected || end == BranchEnd::kInterrupted;
}

// Images of a state under the identity and each symmetry.
std::vector<Eigen::VectorXd> Images(const Eigen::VectorXd& state, const std::vector<Symmetry>& symmetries) {
  std::vector<Eigen::VectorXd> images{state};
  for (const Symmetry& symmetry : symmetries) images.push_back(symmetry.signs.cwiseProduct(state));
  return images;
}

// Distance from y to the chord from a to b.
double DistanceToChord(const Eigen::VectorXd& y, const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  const Eigen::VectorXd chord = b - a;
  const double length2 = chord.squaredNorm();
  const double t = length2 > 0.0 ? std::clamp((y - a).dot(chord) / length2, 0.0, 1.0) : 0.0;
  return (y - a - t * chord).norm();
}

}  // namespace

// Splits wall time between phases: each Lap returns the time since the
// previous lap (or the start), so every interval is charged exactly once.
class BifurcationDiagramBuilder::PhaseClock {
 public:
  double Lap() {
    const Clock::time_point now = Clock::now();
    const double seconds = std::chrono::duration<double>(now - mark_).count();
    mark_ = now;
    return seconds;
  }

 private:
  Clock::time_point mark_ = Clock::now();
};

std::string BifurcationDiagramBuilder::ToString(Summary::Status status) { return platebif::ToString(status); }

std::string BifurcationDiagramBuilder::Summary::BriefReport() const {
  std::ostringstream out;
  out << BifurcationDiagramBuilder::ToString(status) << ": " << branches << " branches, " << points << " points, "
      << special_points << " special points in " << Report(seconds_total) << " s";
  return out.str();
}

std::string BifurcationDiagramBuilder::Summary::FullReport() const {
  std::ostringstream out;
  out << "status: " << BifurcationDiagramBuilder::ToString(status) << "\n"
      << "message: " << message << "\n"
      << "branches: " << branches << "\npoints: " << points << "\nspecial points: " << special_points
      << "\ncorrector iterations: " << corrector_iterations << "\nrejected steps: " << rejected_steps
      << "\nlocation eigensolves: " << location_eigensolves << "\ntime [s]: total " << Report(seconds_total)
      << ", continuation " << Report(seconds_continuation) << ", location " << Report(seconds_location)
      << ", switching " << Report(seconds_switching) << "\n";
  return out.str();
}

bool BifurcationDiagramBuilder::Options::IsValid(std::string* error, std::string* field) const {
  if (!continuation.IsValid(error, field)) {
    if (field) *field = "continuation." + *field;
    return false;
  }
  if (!location.IsValid(error, field)) {
    if (field) *field = "location." + *field;
    return false;
  }
  if (!kSwitchAmplitudeRule.Holds(switch_amplitude)) {
    if (error)
      *error = "BifurcationDiagramBuilder::Options::switch_amplitude = " + Report(switch_amplitude) +
               ". Violated: " + kSwitchAmplitudeRule.Statement("switch_amplitude");
    if (field) *field = "switch_amplitude";
    return false;
  }
  if (!kMaxDepthRule.Holds(max_depth)) {
    if (error)
      *error = "BifurcationDiagramBuilder::Options::max_depth = " + std::to_string(max_depth) +
               ". Violated: " + kMaxDepthRule.Statement("max_depth");
    if (field) *field = "max_depth";
    return false;
  }
  return true;
}

namespace {

// The location polls the continuation's interrupt too.
BifurcationLocator::Options LocationOptions(const BifurcationDiagramBuilder::Options& options) {
  BifurcationLocator::Options location = options.location;
  if (!location.interrupt_requested) location.interrupt_requested = options.continuation.interrupt_requested;
  return location;
}

// The branch switch's corrector polls inside KINSOL's iterations: its own poll, else the continuation's.
KinsolNewton::Options SwitchNewtonOptions(const BifurcationDiagramBuilder::Options& options) {
  KinsolNewton::Options newton = options.continuation.newton;
  if (!newton.interrupt_requested) newton.interrupt_requested = options.continuation.interrupt_requested;
  return newton;
}

}  // namespace

BifurcationDiagramBuilder::BifurcationDiagramBuilder(const ParameterizedSystem& system, const Options& options)
    : system_(system),
      options_(options),
      continuation_(system, options.continuation),
      locator_(system, options.continuation.newton, LocationOptions(options)),
      corrector_(system, SwitchNewtonOptions(options)) {
  std::string error;
  if (!options_.IsValid(&error)) throw std::invalid_argument(error);
}

BifurcationDiagramBuilder::Summary BifurcationDiagramBuilder::Build(const Eigen::VectorXd& x0, double lambda0,
                                                                    BifurcationDiagram* diagram) {
  const Clock::time_point start_time = Clock::now();
  Summary summary;
  *diagram = BifurcationDiagram();
  std::vector<std::string> problems;
  std::string message;
  if (!TracePrimary(x0, lambda0, diagram, &summary, &problems, &message)) {
    summary.status = Summary::Status::kFailed;
    summary.message = message;
    summary.seconds_total = SecondsSince(start_time);
    return summary;
  }
  // Generation by generation: first every event of every branch of one depth
  // (so a connecting branch of the next depth can recognize where it ends),
  // then the switches at their pitchforks.
  // An interrupt ends the work at the next safe point (between steps, events
  // and switches); everything in the diagram by then is valid and is kept.
  size_t generation_begin = 0;
  while (generation_begin < diagram->branches.size() && !Interrupted()) {
    const size_t generation_end = diagram->branches.size();
    BuildGeneration(generation_begin, generation_end, diagram, &summary, &problems);
    generation_begin = generation_end;
  }
  Finish(*diagram, problems, &summary);
  summary.seconds_total = SecondsSince(start_time);
  return summary;
}

bool BifurcationDiagramBuilder::Interrupted() const { return options_.continuation.InterruptRequested(); }

bool BifurcationDiagramBuilder::TracePrimary(const Eigen::VectorXd& x0, double lambda0, BifurcationDiagram* diagram,
                                             Summary* summary, std::vector<std::string>* problems,
                                             std::string* message) {
  PhaseClock clock;
  BranchPoint start;
  if (!continuation_.MakeStartPoint(x0, lambda0, +1.0, &start, message)) return false;
  std::vector<BranchPoint> forward_points, backward_points;
  const PseudoArclength::Summary forward = continuation_.Trace(start, &forward_points);
  BranchPoint backward_start = start;
  backward_start.tangent = -start.tangent;
  // After an interrupt this returns at once (kInterrupted, the start only).
  const PseudoArclength::Summary backward = continuation_.Trace(backward_start, &backward_points);
  summary->seconds_continuation += clock.Lap();

  Branch primary;
  primary.id = 0;
  primary.label = "primary";
  primary.points = JoinDirections(backward_points, forward_points);
  primary.end_forward = forward.end;
  primary.end_backward = backward.end;
  primary.end_message = "forward: " + forward.message + "; backward: " + backward.message;
  summary->corrector_iterations += forward.corrector_iterations + backward.corrector_iterations;
  summary->rejected_steps += forward.rejected_steps + backward.rejected_steps;
  if (!RegularEnd(forward.end) || !RegularEnd(backward.end)) problems->push_back("primary: " + primary.end_message);
  diagram->branches.push_back(std::move(primary));
  return true;
}

void BifurcationDiagramBuilder::BuildGeneration(size_t begin, size_t end, BifurcationDiagram* diagram, Summary* summary,
                                                std::vector<std::string>* problems) {
  const size_t first_new = diagram->special_points.size();
  PhaseClock clock;
  for (size_t branch = begin; branch < end && !Interrupted(); ++branch) {
    if (!diagram->branches[branch].mirrored) LocateEvents(static_cast<int>(branch), diagram, summary, problems);
  }
  summary->seconds_location += clock.Lap();
  const size_t last_new = diagram->special_points.size();
  for (size_t special = first_new; special < last_new && !Interrupted(); ++special) {
    const SpecialPoint& point = diagram->special_points[special];
    if (point.type != SpecialPointType::kPitchfork || point.same_as >= 0 ||
        diagram->branches[point.branch].depth >= options_.max_depth) {
      continue;
    }
    clock.Lap();
    SwitchAt(static_cast<int>(special), diagram, summary, problems, &clock);
    summary->seconds_switching += clock.Lap();
  }
}

void BifurcationDiagramBuilder::Finish(const BifurcationDiagram& diagram, const std::vector<std::string>& problems,
                                       Summary* summary) const {
  summary->branches = static_cast<int>(diagram.branches.size());
  for (const Branch& branch : diagram.branches) summary->points += static_cast<int>(branch.points.size());
  summary->special_points = static_cast<int>(diagram.special_points.size());
  summary->status = problems.empty() ? Summary::Status::kCompleted : Summary::Status::kIncomplete;
  if (Interrupted()) {
    summary->status = Summary::Status::kInterrupted;
    summary->message = "interrupted: the diagram holds the branches and special points found until then";
    for (const std::string& problem : problems) summary->message += "; " + problem;
  } else if (problems.empty()) {
    summary->message = "every branch reached the end of the parameter range";
  } else {
    summary->message.clear();
    for (const std::string& problem : problems) summary->message += (summary->message.empty() ? "" : "; ") + problem;
  }
}

int BifurcationDiagramBuilder::KnownSpecialPoint(const BifurcationDiagram& diagram, const SpecialPoint& point,
                                                 int exclude) const {
  const std::vector<Symmetry> symmetries = system_.Symmetries();
  for (size_t j = 0; j < diagram.special_points.size(); ++j) {
    const SpecialPoint& known = diagram.special_points[j];
    if (static_cast<int>(j) == exclude || known.same_as >= 0) continue;
    if (std::abs(known.parameter - point.parameter) > 1e-8 * std::max(std::abs(point.parameter), 1.0)) continue;
    for (const Eigen::VectorXd& image : Images(known.state, symmetries)) {
      if ((image - point.state).norm() <= 1e-6 * (1.0 + point.state.norm())) return static_cast<int>(j);
    }
  }
  return -1;
}

namespace {
// A switched branch reaches a known special point when its own point nearest
// to it lies within this fraction of the step (ConnectionStop).
constexpr double kConnectionFractionOfStep = 1e-2;
}  // namespace

PseudoArclength::StopCondition BifurcationDiagramBuilder::ConnectionStop(const BifurcationDiagram& diagram,
                                                                         int origin) {
  // A switched branch that runs into a special point known from elsewhere
  // (a connecting branch) stops there instead of retracing known branches.
  // No eigenvalue count change is required: a branch crossing a pitchfork's
  // bifurcating pair sees an eigenvalue touch zero without changing sign.
  const int n = system_.Dimension();
  return [this, &diagram, origin, n](const BranchPoint& previous,
                                     const BranchPoint& current) -> PseudoArclength::StopDecision {
    const Eigen::VectorXd a = StackedState(previous), b = StackedState(current);
    const double reach = 0.25 * (b - a).norm() + 1e-8 * (1.0 + a.norm());
    for (size_t j = 0; j < diagram.special_points.size(); ++j) {
      const SpecialPoint& known = diagram.special_points[j];
      if (static_cast<int>(j) == origin || known.same_as >= 0) continue;
      const std::vector<Eigen::VectorXd> images = Images(known.state, system_.Symmetries());
      for (size_t k = 0; k < images.size(); ++k) {
        const Eigen::VectorXd& image = images[k];
        Eigen::VectorXd y(n + 1);
        y << image, known.parameter;
        if (DistanceToChord(y, a, b) > reach) continue;
        // Close to the chord: the branch's own point on the hyperplane through
        // y orthogonal to the tangent decides (it is y if the branch passes there).
        // A special point is a singular point of F, where a residual below the
        // corrector's tolerance leaves the point a power of it away (F grows
        // like the square or the cube of the distance at a pitchfork: 2e-5 for
        // a residual of 1e-10 on the analytic connection of
        // tests/continuation/continuation_step_test.cc), so "there" is measured
        // against the step: a branch that misses y passes it at a distance of
        // the order of the step, one that runs through it far closer.
        Eigen::VectorXd on_branch = b;
        const KinsolNewton::Summary summary = corrector_.Correct(previous.tangent, y, &on_branch);
        const double there = std::max(1e-6 * (1.0 + y.norm()), kConnectionFractionOfStep * (b - a).norm());
        if (summary.IsUsable() && (on_branch - y).norm() <= there) {
          PseudoArclength::StopDecision reached;
          reached.reason = "reached special point " + std::to_string(j) + " (" + platebif::ToString(known.type) +
                           " at lambda = " + Report(known.parameter) + ") of branch " + std::to_string(known.branch);
          reached.special_point = static_cast<int>(j);
          reached.image = static_cast<int>(k);
          return reached;
        }
      }
    }
    return {};
  };
}

void BifurcationDiagramBuilder::LocateEvents(int branch_index, BifurcationDiagram* diagram, Summary* summary,
                                             std::vector<std::string>* problems) {
  const Branch& branch = diagram->branches[branch_index];
  for (size_t i = 1; i < branch.points.size(); ++i) {
    const BranchPoint& before = branch.points[i - 1];
    const BranchPoint& after = branch.points[i];
    if (before.morse_index == after.morse_index) continue;
    SpecialPoint point = locator_.Locate(before, after);
    // A location stopped midway is no special point: the diagram keeps only what was found.
    if (Interrupted()) return;
    point.branch = branch_index;
    point.point_before = static_cast<int>(i - 1);
    point.same_as = KnownSpecialPoint(*diagram, point, branch.origin_special_point);
    summary->location_eigensolves += point.evaluations;
    if (!point.converged) {
      problems->push_back(branch.label + ": " + platebif::ToString(point.type) +
                          " near lambda = " + Report(point.parameter) + " not converged: " + point.message);
    }
    if (point.type == SpecialPointType::kPitchfork && point.null_vector.size() > 0) {
      const Eigen::VectorXd tangent = (before.tangent + after.tangent).normalized();
      const BranchPointNormalForm form = locator_.NormalFormAt(point, tangent);
      if (form.success) {
        const double observable = system_.Observable(point.null_vector);
        const bool by_observable = std::abs(observable) > 1e-8;
        point.kappa = by_observable ? form.kappa / (observable * observable) : form.kappa;
        point.kappa_normalization = by_observable ? KappaNormalization::kObservable : KappaNormalization::kNorm;
        // Supercritical: the new branches lie on the side where the primary
        // branch has gained the negative eigenvalue.
        const double unstable_side = (after.morse_index - before.morse_index) * (after.parameter - before.parameter);
        point.criticality = form.kappa == 0.0                  ? Criticality::kDegenerate
                            : form.kappa * unstable_side > 0.0 ? Criticality::kSupercritical
                                                               : Criticality::kSubcritical;
      }
    }
    diagram->special_points.push_back(std::move(point));
  }
}

bool BifurcationDiagramBuilder::StartOnBifurcatingBranch(const SpecialPoint& point, const BranchPointNormalForm& form,
                                                         double sign, BranchPoint* start, std::string* message) {
  const int n = system_.Dimension();
  const Eigen::VectorXd& v = point.null_vector;
  const Eigen::VectorXd& w = form.second_order;
  ArclengthCorrector& corrector = corrector_;
  double amplitude = options_.switch_amplitude;
  for (int attempt = 0; attempt < 6; ++attempt, amplitude *= 0.5) {
    const double eps = sign * amplitude;
    // Normal-form predictor: x_c + eps v + eps^2 w, lambda_c + kappa eps^2.
    Eigen::VectorXd predicted(n + 1);
    predicted << point.state + eps * v + eps * eps * w, point.parameter + form.kappa * eps * eps;
    Eigen::VectorXd direction(n + 1);
    direction << v + 2.0 * eps * w, 2.0 * form.kappa * eps;
    direction *= sign / direction.norm();
    Eigen::VectorXd y = predicted;
    const KinsolNewton::Summary summary = corrector.Correct(direction, predicted, &y);
    if (summary.status == KinsolNewton::Summary::Status::kInterrupted) {
      *message = "interrupted while switching branches";
      return false;
    }
    if (!summary.IsUsable()) {
      *message = "corrector failed on the bifurcating branch at eps = " + Report(eps) + ": " + summary.message;
      continue;
    }
    // A first point beyond the load range would be reported as a branch point
    // there: a smaller eps starts nearer the pitchfork (lambda_c + kappa eps^2).
    if (y(n) > options_.continuation.parameter_max || y(n) < options_.continuation.parameter_min) {
      *message = "the first point on the bifurcating branch lies outside the load range (lambda = " + Report(y(n)) +
                 ") at eps = " + Report(eps);
      continue;
    }
    // It must not have fallen back onto the primary branch.
    if (sign * v.dot(y.head(n) - point.state) < 0.5 * amplitude) {
      *message = "the corrected point fell back onto the primary branch at eps = " + Report(eps);
      continue;
    }
    Eigen::VectorXd tangent;
    if (!corrector.Tangent(y, direction, &tangent)) {
      *message = "singular tangent on the bifurcating branch at eps = " + Report(eps);
      continue;
    }
    start->state = y.head(n);
    start->parameter = y(n);
    start->tangent = tangent;
    start->iterations = summary.iterations;
    continuation_.Analyze(y, start);
    return true;
  }
  return false;
}

bool BifurcationDiagramBuilder::Mirror(const Branch& source, const Symmetry& symmetry, Branch* mirror) const {
  const int n = system_.Dimension();
  *mirror = source;
  mirror->mirrored = true;
  mirror->mirror_of = source.id;
  mirror->mirror_symmetry = symmetry.name;
  double largest = 0.0;
  Eigen::VectorXd residual(n);
  for (BranchPoint& point : mirror->points) {
    point.state = symmetry.signs.cwiseProduct(point.state);
    point.tangent.head(n) = symmetry.signs.cwiseProduct(point.tangent.head(n));
    system_.Residual(point.state, point.parameter, residual);
    point.residual_norm =
        residual.allFinite() ? residual.cwiseAbs().maxCoeff() : std::numeric_limits<double>::infinity();
    largest = std::max(largest, point.residual_norm);
  }
  mirror->mirror_max_residual = largest;
  // The image of a converged point converges to the same tolerance.
  return largest <= 10.0 * options_.continuation.newton.residual_tolerance;
}

bool BifurcationDiagramBuilder::AddMirrorHalf(int special_index, int traced_half, const Branch& half,
                                              BifurcationDiagram* diagram) const {
  const SpecialPoint& point = diagram->special_points[special_index];
  for (const Symmetry& symmetry : system_.Symmetries()) {
    if (symmetry.name != point.broken_symmetry) continue;
    Branch mirror;
    if (!Mirror(diagram->branches[traced_half], symmetry, &mirror)) continue;
    mirror.id = half.id;
    mirror.label = half.label;
    diagram->branches.push_back(std::move(mirror));
    diagram->special_points[special_index].child_branches.push_back(half.id);
    return true;
  }
  return false;
}

int BifurcationDiagramBuilder::KnownHalf(const BifurcationDiagram& diagram, int special_index, double sign) const {
  // A connecting branch that already ran into this point along this half is
  // this half, traced from its other end: do not compute it twice.
  const SpecialPoint& point = diagram.special_points[special_index];
  int known_half = -1;
  for (const Branch& existing : diagram.branches) {
    if (existing.connects_to != special_index || existing.connects_image != 0 || existing.points.size() < 2) continue;
    const BranchPoint& arriving = existing.points[existing.points.size() - 2];
    if (sign * point.null_vector.dot(arriving.state - point.state) > 0.0) known_half = existing.id;
  }
  return known_half;
}

void BifurcationDiagramBuilder::EndOnKnownPoint(const BifurcationDiagram& diagram,
                                                const PseudoArclength::StopDecision& stop, BranchPoint* last) {
  // The step that reached the special point ended next to it, often past it
  // on the branch's continuation beyond: the branch ends on the point itself
  // (its image under the symmetry it was reached in), as located.
  const SpecialPoint& known = diagram.special_points[stop.special_point];
  const std::vector<Eigen::VectorXd> images = Images(known.state, system_.Symmetries());
  BranchPoint end;
  end.state = images[stop.image];
  end.parameter = known.parameter;
  continuation_.Analyze(StackedState(end), &end);
  // J is singular there, so its count is decided by rounding: keep the
  // arriving branch's own, as at the origin of a switched branch.
  end.morse_index = last->morse_index;
  end.tangent = last->tangent;
  *last = std::move(end);
}

void BifurcationDiagramBuilder::SwitchAt(int special_index, BifurcationDiagram* diagram, Summary* summary,
                                         std::vector<std::string>* problems, PhaseClock* clock) {
  const SpecialPoint point = diagram->special_points[special_index];
  const Branch& parent = diagram->branches[point.branch];
  const int parent_id = parent.id, depth = parent.depth + 1;
  const std::string base =
      (parent.depth == 0 ? std::string("bif") : parent.label + ".") + std::to_string(special_index + 1);
  const BranchPoint& before = parent.points[point.point_before];
  const BranchPoint& after = parent.points[point.point_before + 1];
  const Eigen::VectorXd tangent = (before.tangent + after.tangent).normalized();
  const BranchPointNormalForm form = locator_.NormalFormAt(point, tangent);
  if (!form.success) {
    problems->push_back("no branch switch at lambda = " + Report(point.parameter) + ": " + form.message);
    return;
  }
  // The bifurcation point itself opens each half.
  BranchPoint origin;
  origin.state = point.state;
  origin.parameter = point.parameter;
  continuation_.Analyze(StackedState(origin), &origin);

  int traced_half = -1;
  for (const double sign : {+1.0, -1.0}) {
    Branch half;
    half.id = static_cast<int>(diagram->branches.size());
    half.label = base + (sign > 0 ? "+" : "-");
    half.parent_branch = parent_id;
    half.origin_special_point = special_index;
    half.depth = depth;
    if (sign < 0 && traced_half >= 0 && options_.mirror_symmetric_halves && !point.broken_symmetry.empty() &&
        AddMirrorHalf(special_index, traced_half, half, diagram)) {
      return;
    }
    const int known_half = KnownHalf(*diagram, special_index, sign);
    if (known_half >= 0) {
      diagram->special_points[special_index].child_branches.push_back(known_half);
      continue;
    }
    BranchPoint start;
    std::string message;
    if (!StartOnBifurcatingBranch(point, form, sign, &start, &message)) {
      problems->push_back("branch " + half.label + " not started: " + message);
      continue;
    }
    origin.tangent = start.tangent;
    // J is singular at the origin, so its count is decided by rounding: take
    // the branch's own, so that the origin raises no event of its own.
    origin.morse_index = start.morse_index;
    summary->seconds_switching += clock->Lap();
    std::vector<BranchPoint> traced_points;
    const PseudoArclength::Summary traced =
        continuation_.Trace(start, &traced_points, ConnectionStop(*diagram, special_index));
    summary->seconds_continuation += clock->Lap();
    summary->corrector_iterations += traced.corrector_iterations;
    summary->rejected_steps += traced.rejected_steps;
    half.points.push_back(origin);
    half.points.insert(half.points.end(), traced_points.begin(), traced_points.end());
    half.end_forward = traced.end;
    half.end_message = traced.message;
    if (traced.end == BranchEnd::kConnected) {
      half.connects_to = traced.stop.special_point;
      half.connects_image = traced.stop.image;
      EndOnKnownPoint(*diagram, traced.stop, &half.points.back());
    }
    RecomputeArclength(&half.points);
    if (!RegularEnd(traced.end)) problems->push_back(half.label + ": " + traced.message);
    traced_half = half.id;
    diagram->special_points[special_index].child_branches.push_back(half.id);
    diagram->branches.push_back(std::move(half));
  }
}

}  // namespace platebif
