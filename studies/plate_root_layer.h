#ifndef PLATEBIF_STUDIES_PLATE_ROOT_LAYER_H_
#define PLATEBIF_STUDIES_PLATE_ROOT_LAYER_H_

#include <string>
#include <vector>

#include "core/run_status.h"
#include "problems/plate_basis.h"
#include "settings/scene_file.h"
#include "studies/estimated_modes.h"
#include "studies/refinement_error.h"

namespace platebif {

// The rotating plate on a small internal hub, -kPlateRootLayerLargestRadius
// < r < 0 (docs/model.md 6). Its first critical mode is the strip's
// (studies/root_layer_series.h): the rigid rotation W = xi, nearly uniform
// across eta, with a clamp layer of width ~|r|; gamma_c^2 ~ 2 / r^2. Near the
// free edges that layer has a corner zone about |r| wide along eta as well,
// which makes the plate's critical speed lower than the strip's by about
// 0.13 / |r| at c = 1, nu = 0.3 (measured: 13.31 of 20405 at r = -0.01,
// 130.5 of 2004005 at r = -0.001). The plate families of the refinement
// (enriched and Legendre, nx <= 40) do not resolve it: they miss the speed or
// place it up to 5e-5 too high with estimates far below that error.
//
// The corner-graded splines (ritz.basis = graded, grading 0.6) resolve both
// layers at modest cost, geometric meshes reaching below |r| / 20 at the
// root and along both free edges. Measured at c = 1, nu = 0.3, the symmetric
// subspace, nx as below:
//   - along eta, ny = 30, 34, 38, 42 converge geometrically (degree 8:
//     changes 6.0, 0.61, 0.038 at r = -0.001; 1.8e-3, 7.4e-5, 1.3e-5 at
//     r = -0.01); ny = 46 loses definiteness in double precision;
//   - along xi, more root layers change nothing beyond 5e-10, but the
//     coarse spans towards the tip hold the value above the converged one
//     by an amount that depends on the degree (8, 10, 12: 7.6e-8, 2.5e-8,
//     2.0e-9 at r = -0.02; 4.8e-8, 5.7e-8, 2.0e-8 at r = -0.01; 1.1e-7 at
//     -0.001 for degree 8) and is the same for the plate as for the strip,
//     whose critical mode is the plate's eta-uniform part.
// So the reported value is the graded plate's less the graded strip's error
// at the same xi mesh (the strip converged by its Legendre root-layer
// series to 1e-10, or by its expansion where that series is clipped), and
// its estimate is the eta refinement's plus twice the change of the corrected
// value from degree 10 to degree 8, plus the strip's own estimate. Against
// the enriched basis refined to 48 x 56 (r = -0.02) and 64 x 64 (r = -0.01)
// (tests/studies/plate_root_layer_test.cc) the corrected values are within
// 2.5e-9 and 2.6e-9 (estimates 4.7e-9 and 2.7e-9); uncorrected, 8e-8 and
// 5e-8. Towards r = 0 the free edges' layer needs more eta layers than the
// graded basis holds definite (ny = 46 fails at degree 10): the estimate
// grows to 5e-8 at r = -5e-4, and at r = -1e-4 the eta runs show no regime,
// so the value is not certified (the strip's speed, an upper bound, is said).
inline constexpr double kPlateRootLayerLargestRadius = 0.03;
bool HasPlateRootLayer(const SceneSetup& setup);

// The graded runs of one spline degree: symmetric subspace,
// nx = degree - 1 + L with 0.6^L <= |r| / 50 (L root layers, at most 26),
// at least 20,
// ny = 30, 34, 38, 42. The reported runs are of kPlateRootLayerDegree; the
// refinement family of these (RefinementFamilies, "graded root-layer")
// estimates along eta and corrects by PlateRootLayerCorrection.
inline constexpr int kPlateRootLayerDegree = 10;
std::vector<RitzSettings> PlateRootLayerRuns(double hub_radius_ratio, int degree = kPlateRootLayerDegree);

// The correction of a graded run's first critical speed: less its xi mesh's
// error on the strip (the graded strip of the same xi mesh against the strip
// converged by its root-layer series), with the error it leaves: twice the
// change of the corrected value to degree 8, plus the strip's own estimate.
CriticalLoadCorrector PlateRootLayerCorrection(const SceneSetup& setup);

// The plate's first critical speed at a small internal hub, with its estimate
// (relative): the "graded root-layer" family of RefinementFamilies, all its
// runs (EstimateFamilyCriticalLoad). found = false when a run has no critical
// speed or fails (message says which); interrupted when interrupt_requested
// said stop.
struct PlateRootLayerSpeed {
  bool found = false;
  bool interrupted = false;
  std::string message;
  RitzSettings ritz;         // the finest run (degree 10)
  double uncorrected = 0.0;  // gamma_c^2 of the finest run
  double value = 0.0;        // less the xi mesh's error on the strip
  RefinementError error;     // its estimate (value, relative error, method)
  int solves = 0;
};
PlateRootLayerSpeed ComputePlateRootLayerSpeed(const SceneSetup& setup, const InterruptPoll& interrupt_requested = {});

// The strip's first critical speed where its root-layer series is clipped
// (-1/2500 < r < 0): the expansion gamma_c^2 = 2 / r^2 + 4 / |r| + 5 + 4 |r|
// + O(r^2), whose remainder against the 50-digit ODE reference is -3.5e-5 at
// r = -0.01 and -2.6e-10 at r = -0.001 (about -0.3 r^2;
// tests/problems/strip_ode_reference.h), so within r^2 absolute; the error
// bound r^4 / 2 is that, relative.
double StripSmallHubExpansion(double hub_radius_ratio);
double StripSmallHubExpansionError(double hub_radius_ratio);

}  // namespace platebif

#endif  // PLATEBIF_STUDIES_PLATE_ROOT_LAYER_H_
