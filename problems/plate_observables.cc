#include "problems/plate_observables.h"

#include <cmath>
#include <limits>
#include <memory>

#include "core/linalg/generalized_eigen.h"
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
};

}  // namespace

std::vector<ExtraColumn> PlateModeCharacterColumns(const PlateModel& model, int count) {
  auto cache = std::make_shared<CharacterCache>();
  const PlateModel* plate = &model;
  auto characterizer = std::make_shared<const ModeCharacterizer>(model.basis());
  auto characters = [cache, plate, count, characterizer](const Eigen::VectorXd& q,
                                                         double lambda) -> const CharacterCache& {
    if (cache->valid && cache->parameter == lambda && cache->state.size() == q.size() && cache->state == q) {
      return *cache;
    }
    cache->state = q;
    cache->parameter = lambda;
    cache->characters.clear();
    const SymmetricEigenResult eigen = SolveGeneralizedSymmetric(plate->Hessian(q, lambda), plate->MassMatrix(), true);
    cache->valid = true;
    if (!eigen.success) return *cache;
    for (int k = 0; k < count && k < eigen.eigenvalues.size(); ++k) {
      cache->characters.push_back(characterizer->Characterize(eigen.eigenvectors.col(k)));
    }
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
