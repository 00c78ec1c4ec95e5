#include "problems/shape_field.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace platebif {
namespace {

constexpr int kEdgeSamples = 801;
// Below this fraction of the edge's max |W| a sample has no sign: rounding
// at a nodal line, the root's W ~ xi^2, and the clamped-free corner's own
// oscillation (Williams: rho^2.07 cos(0.44 ln rho) for nu = 0.3) that the
// enriched basis carries: measured, the square plate's first mode changes
// sign at xi = 0.01 on the edge eta = 0 where |W| = 2.4e-6 of its maximum,
// which is no nodal line (|W| = 2e-3 of the maximum at xi = 0.05).
constexpr double kSignThreshold = 1e-3;

void CheckSize(const TensorProductBasis& basis, const Eigen::VectorXd& q) {
  if (q.size() != basis.Size()) {
    throw std::invalid_argument("EvaluateShape: " + std::to_string(q.size()) + " coefficients for a basis of " +
                                std::to_string(basis.Size()) + ". Violated: equal sizes");
  }
}

int SignChanges(const Eigen::VectorXd& values) {
  const double largest = values.cwiseAbs().maxCoeff();
  int changes = 0, previous = 0;
  for (int i = 0; i < values.size(); ++i) {
    if (!(std::abs(values(i)) > kSignThreshold * largest)) continue;
    const int sign = values(i) > 0.0 ? 1 : -1;
    if (previous != 0 && sign != previous) ++changes;
    previous = sign;
  }
  return changes;
}

// A mode's character from its values on the edge eta = 0 (0 < xi <= 1) and the tip (xi = 1).
ModeCharacter CharacterFromEdges(const TensorProductBasis& basis, const Eigen::VectorXd& q, const Eigen::VectorXd& side,
                                 const Eigen::VectorXd& tip) {
  ModeCharacter character;
  character.symmetry = ClassifyEtaSymmetry(basis, q);
  character.nodal_across = side.cwiseAbs().maxCoeff() > 0.0 ? SignChanges(side) : 0;
  character.nodal_along = tip.cwiseAbs().maxCoeff() > 0.0 ? SignChanges(tip) : 0;
  return character;
}

std::string Ordinal(int k) {
  const int last_two = k % 100, last = k % 10;
  const char* suffix = (last_two >= 11 && last_two <= 13) ? "th"
                       : last == 1                        ? "st"
                       : last == 2                        ? "nd"
                       : last == 3                        ? "rd"
                                                          : "th";
  return std::to_string(k) + suffix;
}

}  // namespace

bool ShapeGrid::IsValid(std::string* error) const {
  if (nx >= kMinGridPoints && nx <= kMaxGridPoints && ny >= kMinGridPoints && ny <= kMaxGridPoints) return true;
  if (error) {
    *error = "output.grid = " + std::to_string(nx) + ", " + std::to_string(ny) + ": NX and NY must be integers with " +
             std::to_string(kMinGridPoints) + " <= NX, NY <= " + std::to_string(kMaxGridPoints);
  }
  return false;
}

ShapeGrid DefaultShapeGrid(double aspect_ratio) {
  ShapeGrid grid;
  grid.nx = kDefaultGridAlongXi;
  const double along =
      std::isfinite(aspect_ratio) ? 1.0 + std::round(kDefaultGridPerAspect * aspect_ratio) : ShapeGrid().ny;
  grid.ny = static_cast<int>(std::clamp<double>(along, kMinDefaultGridAlongEta, kMaxDefaultGridAlongEta));
  return grid;
}

bool ParseShapeGrid(const std::string& text, ShapeGrid* grid, std::string* error) {
  std::string normalized = text;
  std::replace(normalized.begin(), normalized.end(), ',', ' ');
  std::istringstream in(normalized);
  std::string first, second, extra;
  in >> first >> second >> extra;
  long long values[2] = {0, 0};
  const std::string* fields[2] = {&first, &second};
  bool ok = !first.empty() && !second.empty() && extra.empty();
  bool too_long = false;  // an integer of more than 6 digits: beyond the range, whatever its value
  for (int k = 0; ok && k < 2; ++k) {
    ok = !fields[k]->empty() && fields[k]->find_first_not_of("0123456789") == std::string::npos;
    too_long = too_long || (ok && fields[k]->size() > 6);
    if (ok && !too_long) values[k] = std::stoll(*fields[k]);
  }
  if (ok && too_long) {
    if (error) {
      *error = "output.grid = " + text + ": NX and NY must be integers with " + std::to_string(kMinGridPoints) +
               " <= NX, NY <= " + std::to_string(kMaxGridPoints);
    }
    return false;
  }
  if (!ok) {
    if (error) {
      *error = "output.grid = " + text + ": give two integers NX, NY (points along xi and eta), e.g. 41, 21";
    }
    return false;
  }
  ShapeGrid parsed;
  parsed.nx = static_cast<int>(values[0]);
  parsed.ny = static_cast<int>(values[1]);
  if (!parsed.IsValid(error)) return false;
  *grid = parsed;
  return true;
}

double EvaluateShapeAt(const TensorProductBasis& basis, const Eigen::VectorXd& q, double xi, double eta) {
  CheckSize(basis, q);
  // docs/model.md 1: the root is clamped, so every admissible function is 0 there.
  if (xi <= 0.0) return 0.0;
  return basis.PointFunctional(xi, eta, 0, 0).dot(q);
}

Eigen::MatrixXd EvaluateShape(const TensorProductBasis& basis, const Eigen::VectorXd& q, const ShapeGrid& grid) {
  std::string error;
  if (!grid.IsValid(&error)) throw std::invalid_argument("EvaluateShape: " + error);
  CheckSize(basis, q);
  Eigen::MatrixXd values(grid.nx, grid.ny);
  for (int i = 0; i < grid.nx; ++i) {
    const double xi = static_cast<double>(i) / (grid.nx - 1);
    for (int j = 0; j < grid.ny; ++j) {
      values(i, j) = EvaluateShapeAt(basis, q, xi, static_cast<double>(j) / (grid.ny - 1));
    }
  }
  return values;
}

std::string ModeCharacter::Name() const {
  if (nodal_along == 0 && symmetry != ModeSymmetry::kAntisymmetric) return Ordinal(nodal_across + 1) + " bending";
  if (nodal_along == 1 && symmetry == ModeSymmetry::kAntisymmetric) return Ordinal(nodal_across + 1) + " torsion";
  return ToString(symmetry) + " (" + std::to_string(nodal_across) + ", " + std::to_string(nodal_along) + ")";
}

ModeCharacterizer::ModeCharacterizer(const TensorProductBasis& basis)
    : basis_(basis), side_(kEdgeSamples - 1, basis.Size()), tip_(kEdgeSamples, basis.Size()) {
  for (int i = 1; i < kEdgeSamples; ++i) {
    side_.row(i - 1) = basis.PointFunctional(static_cast<double>(i) / (kEdgeSamples - 1), 0.0, 0, 0);
  }
  for (int j = 0; j < kEdgeSamples; ++j) {
    tip_.row(j) = basis.PointFunctional(1.0, static_cast<double>(j) / (kEdgeSamples - 1), 0, 0);
  }
}

ModeCharacter ModeCharacterizer::Characterize(const Eigen::VectorXd& q) const {
  CheckSize(basis_, q);
  return CharacterFromEdges(basis_, q, side_ * q, tip_ * q);
}

std::vector<ModeCharacter> CharacterizeModes(const TensorProductBasis& basis,
                                             const Eigen::Ref<const Eigen::MatrixXd>& modes) {
  if (modes.rows() != basis.Size()) {
    throw std::invalid_argument("CharacterizeModes: " + std::to_string(modes.rows()) +
                                " coefficients per mode for a basis of " + std::to_string(basis.Size()) +
                                ". Violated: equal sizes");
  }
  // Rows: the samples of ModeCharacterizer's side and tip tables; columns: the modes.
  Eigen::MatrixXd side(kEdgeSamples - 1, modes.cols()), tip(kEdgeSamples, modes.cols());
  for (int i = 1; i < kEdgeSamples; ++i) {
    side.row(i - 1) = basis.PointFunctional(static_cast<double>(i) / (kEdgeSamples - 1), 0.0, 0, 0).transpose() * modes;
  }
  for (int j = 0; j < kEdgeSamples; ++j) {
    tip.row(j) = basis.PointFunctional(1.0, static_cast<double>(j) / (kEdgeSamples - 1), 0, 0).transpose() * modes;
  }
  std::vector<ModeCharacter> characters;
  for (Eigen::Index k = 0; k < modes.cols(); ++k) {
    characters.push_back(CharacterFromEdges(basis, modes.col(k), side.col(k), tip.col(k)));
  }
  return characters;
}

ModeCharacter CharacterizeMode(const TensorProductBasis& basis, const Eigen::VectorXd& q) {
  return ModeCharacterizer(basis).Characterize(q);
}

}  // namespace platebif
