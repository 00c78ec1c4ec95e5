#ifndef PLATEBIF_PROBLEMS_PLATE_OBSERVABLES_H_
#define PLATEBIF_PROBLEMS_PLATE_OBSERVABLES_H_

#include <string>
#include <vector>

#include <Eigen/Dense>

#include "continuation/diagram_writer.h"
#include "problems/plate_model.h"

namespace platebif {

// Scalar measures of a state W = sum q_k N_k (W / h, docs/model.md 3), each a
// column of every branch CSV; output.observable picks the diagram's ordinate.
enum class PlateObservable {
  kTip,            // "tip": W(1, 1/2), the middle of the free edge (zero for an eta-antisymmetric state)
  kCorner,         // "corner": W(1, 0), the free corner (nonzero for both parities): the default
  kMaxAbs,         // "max_abs_w": max |W| on a 41 x (1 + 40 c) grid (W and -W alike)
  kL2Norm,         // "l2_norm": sqrt(int int W^2 dxi deta) = sqrt(q^T M q)
  kModeAmplitude,  // "mode_amplitude": v^T M q / v^T M v, v the first critical mode, max |v| = 1
};
std::string ToString(PlateObservable observable);  // the column name
bool FromString(const std::string& name, PlateObservable* observable);
inline constexpr PlateObservable kDefaultObservable = PlateObservable::kCorner;
// The axis label of an observable column ("tip deflection W/h (middle of the
// free edge)", ...): fixed text only ("observable" for an unknown column).
std::string ObservableLabel(const std::string& column);

// The columns after `tip` (corner, max_abs_w, l2_norm, mode_amplitude), in
// that order. `critical_mode` (the first critical mode of the trivial branch,
// Ritz coefficients) may be empty: mode_amplitude is then NaN.
std::vector<ExtraColumn> PlateObservableColumns(const PlateModel& model, const Eigen::VectorXd& critical_mode);

// The character of the lowest `count` vibration modes at each point
// (problems/shape_field.h), as numeric columns parity_k (+1 symmetric, -1
// antisymmetric, 0 mixed), across_k and along_k (nodal-line counts), k = 1..count:
// the modes of K_T(q, lambda) phi = varpi^2 M phi, computed once per point
// (the columns share the solve). NaN where the eigensolve fails, and where
// interrupt_requested (polled inside each row's K_T assembly,
// PlateModel::Hessian) said stop.
std::vector<ExtraColumn> PlateModeCharacterColumns(const PlateModel& model, int count,
                                                   const InterruptPoll& interrupt_requested = {});

}  // namespace platebif

#endif  // PLATEBIF_PROBLEMS_PLATE_OBSERVABLES_H_
