#ifndef PLATEBIF_STUDIES_TRIVIAL_BRANCH_ESTIMATE_H_
#define PLATEBIF_STUDIES_TRIVIAL_BRANCH_ESTIMATE_H_

#include <vector>

#include <Eigen/Dense>

#include "core/run_status.h"
#include "settings/scene_file.h"
#include "studies/buckled_state_estimate.h"

namespace platebif {

// The discretization error of the trivial state's reported frequencies at
// each of `loads` (docs/accuracy.md, "Along the branches"): varpi^2 of
// (K_b + lambda G) phi = varpi^2 M phi on the scene's own family ending at
// its discretization (FamilyEndingAt, the scene's subspace), four runs,
// EstimateRefinementError with decreasing = the family's nestedness (the
// k-th Ritz value of a nested family is an upper bound that cannot rise:
// the min-max principle holds for the pencil with M positive definite at any
// lambda). `varpi2[i]` are the trace's own values at loads[i] (the finest run
// must reproduce them to 1e-6 of the largest |varpi^2|, else not certified).
// The tip of the trivial state is zero exactly (W = 0): certified, error 0.
// Not certified: bases too small for three smaller runs, runs below the
// family's asymptotic range, the paper basis, a failed solve.
// interrupt_requested is polled before every run (kInterruptedMessage).
std::vector<StateErrorEstimate> EstimateTrivialStates(const SceneSetup& setup, const std::vector<double>& loads,
                                                      const std::vector<Eigen::VectorXd>& varpi2,
                                                      const InterruptPoll& interrupt_requested = {});

}  // namespace platebif

#endif  // PLATEBIF_STUDIES_TRIVIAL_BRANCH_ESTIMATE_H_
