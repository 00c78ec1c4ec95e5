#include "problems/plate_observables.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>

#include "core/linalg/bunch_kaufman.h"
#include "core/linalg/generalized_eigen.h"
#include "core/linalg/lowest_eigenpairs.h"
#include "problems/shape_field.h"

namespace platebif {

std::string ToString(PlateObservable observable) {
  switch (observable) {
    case PlateObservable::kTip: return "tip";
    case PlateObservable::kCorner: return "corner";
    case PlateObservable::kMaxAbs: return "max_abs_w";
    case PlateObservable::kL2Norm: return "l2_norm";
    case PlateObservable::kModeAmplitude: return "mode_amplitude";
  }
  return "unknown";
}

bool FromString(const std::string& name, PlateObservable* observable) {
  for (const PlateObservable candidate : {PlateObservable::kTip, PlateObservable::kCorner, PlateObservable::kMaxAbs,
                                          PlateObservable::kL2Norm, PlateObservable::kModeAmplitude}) {
    if (name == ToString(candidate)) {
      *observable = candidate;
      return true;
    }
  }
  return false;
}

std::string ObservableLabel(const std::string& column) {
  if (column == "tip") return "tip deflection W/h (middle of the free edge)";
  if (column == "corner") return "free corner deflection W(1, 0)/h";
  if (column == "max_abs_w") return "max |W|/h over the plate";
  if (column == "l2_norm") return "L2 norm of W/h";
  if (column == "mode_amplitude") return "amplitude of the first critical mode (W/h)";
  return "observable";  // never the file's own text: it goes into a gnuplot script
}

std::vector<ExtraColumn> PlateObservableColumns(const PlateModel& model, const Eigen::VectorXd& critical_mode) {
  const TensorProductBasis& basis = model.basis();
  const Eigen::VectorXd corner = basis.PointFunctional(1.0, 0.0, 0, 0);
  // Rows: the point functionals of the grid (the clamped row xi = 0 is 0 and left out).
  const ShapeGrid grid = DefaultShapeGrid(model.parameters().aspect_ratio);
  auto sampling = std::make_shared<Eigen::MatrixXd>((grid.nx - 1) * grid.ny, model.Size());
  for (int i = 1; i < grid.nx; ++i) {
    for (int j = 0; j < grid.ny; ++j) {
      sampling->row((i - 1) * grid.ny + j) =
          basis.PointFunctional(static_cast<double>(i) / (grid.nx - 1), static_cast<double>(j) / (grid.ny - 1), 0, 0);
    }
  }
  const Eigen::MatrixXd& mass = model.MassMatrix();
  Eigen::VectorXd projector;  // M v / (v^T M v), v scaled to max |v| = 1, positive there
  if (critical_mode.size() == model.Size()) {
    const Eigen::VectorXd values = *sampling * critical_mode;
    Eigen::Index at = 0;
    const double largest = values.cwiseAbs().maxCoeff(&at);
    if (largest > 0.0) {
      const Eigen::VectorXd v = critical_mode * ((values(at) > 0.0 ? 1.0 : -1.0) / largest);
      projector = mass * v / v.dot(mass * v);
    }
  }
  std::vector<ExtraColumn> columns;
  columns.push_back({"corner", [corner](const Eigen::VectorXd& q, double) { return corner.dot(q); }});
  columns.push_back(
      {"max_abs_w", [sampling](const Eigen::VectorXd& q, double) { return (*sampling * q).cwiseAbs().maxCoeff(); }});
  columns.push_back(
      {"l2_norm", [mass](const Eigen::VectorXd& q, double) { return std::sqrt(std::max(0.0, q.dot(mass * q))); }});
  columns.push_back({"mode_amplitude", [projector](const Eigen::VectorXd& q, double) {
                       return projector.size() == q.size() ? projector.dot(q)
                                                           : std::numeric_limits<double>::quiet_NaN();
                     }});
  return columns;
}

namespace {

// The last point's characters: the columns of one CSV row read the same state in turn.
struct CharacterCache {
  Eigen::VectorXd state;
  double parameter = std::numeric_limits<double>::quiet_NaN();
  std::vector<ModeCharacter> characters;
  bool valid = false;
  // The previous row's Ritz vectors: the rows follow a branch, so they start
  // the next row's subspace iteration a few iterations from convergence.
  Eigen::MatrixXd warm_basis;
  // Every row's Hessian and its factorization, kept between rows: fresh ones
  // of a few MB per row cost page faults under the C library's default heap
  // settings (bench/RESULTS.md, "Heap settings"); the same numbers either way.
  PlateModel::Workspace workspace;
  Eigen::MatrixXd hessian;
  BunchKaufman factorization;
  LowestEigenpairsWorkspace lowest_workspace;
  GeneralizedEigenWorkspace dense_workspace;
};

// True when every wanted Ritz pair (theta_k, v_k) has a relative residual
// ||H v - theta M v|| <= 1e-10 |theta|_max ||M v||: the subspace iteration
// stops on its values, which converge twice as fast as its vectors, and a
// character needs the vector (ClassifyEtaSymmetry's off-parity tolerance is
// 1e-8; the vector's error is the residual over the gap to the next mode).
bool RitzVectorsConverged(const Eigen::MatrixXd& hessian, const Eigen::MatrixXd& mass, const LowestEigenpairs& lowest,
                          int count) {
  const double scale = lowest.eigenvalues.head(count).cwiseAbs().maxCoeff();
  for (int k = 0; k < count; ++k) {
    const Eigen::VectorXd mv = mass.selfadjointView<Eigen::Lower>() * lowest.basis.col(k);
    const Eigen::VectorXd residual =
        hessian.selfadjointView<Eigen::Lower>() * lowest.basis.col(k) - lowest.eigenvalues(k) * mv;
    if (!(residual.norm() <= 1e-10 * scale * mv.norm())) return false;
  }
  return true;
}

// The lowest `count` modes of the pencil (H, M) at one row. The per-point
// subspace iteration of the stability monitor (core/linalg/lowest_eigenpairs.h,
// certified by the inertia of H), continued from its own basis until the
// vectors converge too, where it applies: a full dense solve with every
// eigenvector cost 0.23 s CPU a row at n = 784, 70% of a short trace
// (measured with perf); the dense solve where it cannot certify its result.
void CharacterizeLowestModes(const PlateModel& plate, const ModeCharacterizer& characterizer, int count,
                             const InterruptPoll& interrupt_requested, CharacterCache* cache) {
  cache->hessian.resize(plate.Size(), plate.Size());
  if (!plate.Hessian(cache->state, cache->parameter, cache->hessian, &cache->workspace, interrupt_requested)) return;
  const Eigen::MatrixXd& hessian = cache->hessian;
  const Eigen::MatrixXd& mass = plate.MassMatrix();
  if (hessian.rows() >= LowestEigenpairsOptions().min_size) {
    cache->factorization.Compute(hessian);
    const BunchKaufman& factorization = cache->factorization;
    constexpr int kMaxRefinements = 6;  // each at least two more iterations of the subspace iteration
    for (int refinement = 0; refinement < kMaxRefinements; ++refinement) {
      const LowestEigenpairs lowest = ComputeLowestEigenpairs(hessian, mass, count, cache->warm_basis, {},
                                                              &factorization, &cache->lowest_workspace);
      if (!lowest.success || lowest.basis.cols() < count || lowest.eigenvalues.size() < count) break;
      cache->warm_basis = lowest.basis;
      if (!RitzVectorsConverged(hessian, mass, lowest, count)) continue;
      for (int k = 0; k < count; ++k) cache->characters.push_back(characterizer.Characterize(lowest.basis.col(k)));
      return;
    }
  }
  cache->warm_basis.resize(0, 0);
  const SymmetricEigenResult eigen = SolveGeneralizedSymmetric(
      hessian, mass, true, std::numeric_limits<double>::quiet_NaN(), 0, {}, &cache->dense_workspace);
  if (!eigen.success) return;
  for (int k = 0; k < count && k < eigen.eigenvalues.size(); ++k) {
    cache->characters.push_back(characterizer.Characterize(eigen.eigenvectors.col(k)));
  }
}

}  // namespace

std::vector<ExtraColumn> PlateModeCharacterColumns(const PlateModel& model, int count,
                                                   const InterruptPoll& interrupt_requested) {
  auto cache = std::make_shared<CharacterCache>();
  const PlateModel* plate = &model;
  auto characterizer = std::make_shared<const ModeCharacterizer>(model.basis());
  auto characters = [cache, plate, count, characterizer, interrupt_requested](const Eigen::VectorXd& q,
                                                                              double lambda) -> const CharacterCache& {
    if (cache->valid && cache->parameter == lambda && cache->state.size() == q.size() && cache->state == q) {
      return *cache;
    }
    cache->state = q;
    cache->parameter = lambda;
    cache->characters.clear();
    cache->valid = true;
    CharacterizeLowestModes(*plate, *characterizer, count, interrupt_requested, cache.get());
    return *cache;
  };
  std::vector<ExtraColumn> columns;
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  for (int k = 0; k < count; ++k) {
    const std::string index = std::to_string(k + 1);
    columns.push_back(
        {"parity_" + index, [characters, k](const Eigen::VectorXd& q, double lambda) {
           const CharacterCache& c = characters(q, lambda);
           if (k >= static_cast<int>(c.characters.size())) return kNaN;
           const ModeSymmetry symmetry = c.characters[k].symmetry;
           return symmetry == ModeSymmetry::kSymmetric ? 1.0 : symmetry == ModeSymmetry::kAntisymmetric ? -1.0 : 0.0;
         }});
    columns.push_back({"across_" + index, [characters, k](const Eigen::VectorXd& q, double lambda) {
                         const CharacterCache& c = characters(q, lambda);
                         return k < static_cast<int>(c.characters.size()) ? c.characters[k].nodal_across : kNaN;
                       }});
    columns.push_back({"along_" + index, [characters, k](const Eigen::VectorXd& q, double lambda) {
                         const CharacterCache& c = characters(q, lambda);
                         return k < static_cast<int>(c.characters.size()) ? c.characters[k].nodal_along : kNaN;
                       }});
  }
  return columns;
}

}  // namespace platebif
