#ifndef PLATEBIF_OUTPUT_SHAPE_SETS_H_
#define PLATEBIF_OUTPUT_SHAPE_SETS_H_

#include <vector>

#include "continuation/bifurcation_diagram.h"
#include "output/shape_files.h"
#include "problems/plate_model.h"
#include "problems/trivial_state_modes.h"

namespace platebif {

// The shapes `platebif modes --shapes` writes: the vibration modes of the
// trivial state at `load` ("vibration_01", ...) and the critical modes of
// the straight plate ("critical_01", ...), in the order of `modes`.
std::vector<ShapeRecord> StraightPlateShapes(const TrivialStateModes& modes, double load);

// The shapes `platebif trace --shapes` writes (docs/shapes.md):
//  - every special point's critical mode (its null vector): "sp01_pitchfork_mode";
//  - every converged user point's state and its lowest `mode_count`
//    vibration modes (K_T(q, lambda) phi = varpi^2 M phi, docs/model.md 3):
//    "user01_b0_primary_state", "user01_b0_primary_vib01", ...;
//  - the same at each branch's last point ("end_b1_bif1p_...") and at the
//    primary branch's first point ("start_b0_primary_...").
// A vibration solve that fails leaves that point's modes out (the state is
// still written); so does one whose K_T assembly interrupt_requested stopped
// (PlateModel::Hessian): the caller that polls knows why.
std::vector<ShapeRecord> DiagramShapes(const PlateModel& model, const BifurcationDiagram& diagram, int mode_count,
                                       const InterruptPoll& interrupt_requested = {});

// The lowest `count` vibration modes of K_T(q, lambda) against M as records
// named <stem>_vib01, ...; empty if the eigensolve fails or
// interrupt_requested stopped the assembly of K_T.
std::vector<ShapeRecord> VibrationModeShapes(const PlateModel& model, const Eigen::VectorXd& state, double lambda,
                                             int count, const ShapeRecord& like, const std::string& stem,
                                             const InterruptPoll& interrupt_requested = {});

}  // namespace platebif

#endif  // PLATEBIF_OUTPUT_SHAPE_SETS_H_
