#include "problems/plate_basis.h"

#include <memory>
#include <stdexcept>

namespace platebif {

std::string ToString(RitzBasisKind kind) {
  switch (kind) {
    case RitzBasisKind::kLegendre: return "legendre";
    case RitzBasisKind::kPaper: return "paper";
  }
  return "unknown";
}

bool FromString(const std::string& name, RitzBasisKind* kind) {
  for (const RitzBasisKind candidate : {RitzBasisKind::kLegendre, RitzBasisKind::kPaper}) {
    if (name == ToString(candidate)) {
      *kind = candidate;
      return true;
    }
  }
  return false;
}

bool RitzSettings::IsValid(std::string* error) const {
  auto fail = [&](const std::string& message) {
    if (error) *error = message;
    return false;
  };
  if (nx < 1) return fail("ritz.nx = " + std::to_string(nx) + ": must be an integer >= 1");
  if (ny < 1) return fail("ritz.ny = " + std::to_string(ny) + ": must be an integer >= 1");
  if (nx > 200) return fail("ritz.nx = " + std::to_string(nx) + ": must be <= 200");
  if (ny > 200) return fail("ritz.ny = " + std::to_string(ny) + ": must be <= 200");
  if (basis == RitzBasisKind::kPaper && nx != 1) {
    return fail("ritz.nx = " + std::to_string(nx) +
                ": the paper basis is the single assumed mode, so ritz.nx must be 1");
  }
  if (symmetry == ParitySubspace::kAntisymmetric && ny < 2) {
    return fail("ritz.ny = " + std::to_string(ny) +
                ": the antisymmetric subspace needs ritz.ny >= 2 (g_1 is the first odd eta function)");
  }
  return true;
}

std::string RitzSettings::Describe() const {
  int selected = 0;
  for (int j = 0; j < ny; ++j) {
    if (symmetry == ParitySubspace::kAll || (symmetry == ParitySubspace::kSymmetric) == (j % 2 == 0)) {
      ++selected;
    }
  }
  return ToString(basis) + " " + std::to_string(nx) + "x" + std::to_string(ny) + " " +
         ToString(symmetry) + " (n = " + std::to_string(nx * selected) + ")";
}

TensorProductBasis MakePlateBasis(const RitzSettings& settings) {
  std::string error;
  if (!settings.IsValid(&error)) throw std::invalid_argument(error);
  std::shared_ptr<const RitzFamily1D> x_family;
  if (settings.basis == RitzBasisKind::kPaper) {
    x_family = std::make_shared<PolynomialFamily>(PaperAssumedModeFamily());
  } else {
    x_family = std::make_shared<PolynomialFamily>(ClampedFreeLegendreFamily(settings.nx));
  }
  auto y_family = std::make_shared<PolynomialFamily>(FreeFreeLegendreFamily(settings.ny));
  return TensorProductBasis(x_family, y_family, settings.symmetry);
}

}  // namespace platebif
