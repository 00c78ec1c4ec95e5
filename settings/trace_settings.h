#ifndef PLATEBIF_SETTINGS_TRACE_SETTINGS_H_
#define PLATEBIF_SETTINGS_TRACE_SETTINGS_H_

#include <string>
#include <vector>

#include "continuation/bifurcation_diagram.h"
#include "problems/plate_observables.h"
#include "problems/scene.h"
#include "problems/shape_field.h"

namespace platebif {

// Which load the user continues in (continuation.parameter). The engine always
// continues in the dimensionless lambda; the physical choice only sets the
// units of continuation.from / continuation.to.
enum class LoadParameter { kP, kA, kGamma2, kOmega };
std::string ToString(LoadParameter parameter);  // "p", "A", "gamma2", "Omega"
bool FromString(const std::string& name, LoadParameter* parameter);

// The engine's builder options with a trace's own bound: continuation.max_points
// = 2000 accepted points per branch and direction. A branch that crosses the
// load range needs far fewer at ds_max = range / 20; the bound ends one that
// winds on, before its files grow past what a diagram plots.
BifurcationDiagramBuilder::Options TraceBuilderDefaults();
inline constexpr int kTraceMaxPoints = 2000;

// The defaults a trace derives from its load range and the trivial branch
// (settings/trace_options.cc), stated once for the reader and for --help.
inline constexpr double kStepsPerRangeInitial = 50.0;  // continuation.ds = (lambda_to - lambda_from) / 50
inline constexpr double kStepsPerRangeMax = 20.0;      // continuation.ds_max = (lambda_to - lambda_from) / 20
// continuation.max_steps = 20 x max_points: far more than the ~log2(ds_max /
// ds_min) halvings a hard point needs.
inline constexpr int kStepsPerPoint = 20;
inline constexpr double kRangeOverFirstCriticalLoad = 2.0;  // continuation.to = 2 x the first critical load
inline constexpr double kLambdaToWithoutCriticalLoad = 100.0;

// The continuation and output sections of a scene (continuation.*, output.*),
// resolved against the scene: lambda bounds are dimensionless. A default-
// constructed TraceSettings holds the options' defaults (settings/option_table.h
// reads them from it).
struct TraceSettings {
  LoadParameter parameter = LoadParameter::kP;
  double from = 0.0;         // continuation.from, in the parameter's units
  double to = 0.0;           // continuation.to, in the parameter's units
  double lambda_from = 0.0;  // the same in lambda
  double lambda_to = 0.0;
  double lambda_start = 0.0;  // the scene's load, clipped into [lambda_from, lambda_to]
  bool to_defaulted = false;  // continuation.to was not given: 2 x the first critical load
  int frequency_count = 5;    // varpi columns per point (modes.count)
  BifurcationDiagramBuilder::Options builder = TraceBuilderDefaults();  // steps, tolerances, depth, mirror
  // continuation.at: loads at which every crossing branch's state is solved
  // exactly (in the parameter's units, and the same in lambda), ascending, distinct.
  std::vector<double> at;
  std::vector<double> at_lambda;
  ShapeGrid shape_grid;  // output.grid (default: DefaultShapeGrid(c))
  // output.observable: the branch CSV column the diagram plots (problems/plate_observables.h).
  std::string observable = ToString(kDefaultObservable);
  std::string Describe() const;
};

}  // namespace platebif

#endif  // PLATEBIF_SETTINGS_TRACE_SETTINGS_H_
