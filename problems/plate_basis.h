#ifndef PLATEBIF_PROBLEMS_PLATE_BASIS_H_
#define PLATEBIF_PROBLEMS_PLATE_BASIS_H_

#include <string>

#include "core/tensor_product_basis.h"

namespace platebif {

// Which 1D family runs along xi (root to tip).
enum class RitzBasisKind {
  kLegendre,  // clamped-free integrated Legendre in xi (core/ritz_family.h), the default
  kPaper,     // the paper's single assumed mode xi^4 - 4 xi^3 + 6 xi^2 (MODEL.md 4); nx = 1
};
std::string ToString(RitzBasisKind kind);
bool FromString(const std::string& name, RitzBasisKind* kind);

// The Ritz discretization of the plate: W = sum_{i < nx, j in subspace(ny)} q_ij f_i(xi) g_j(eta),
// g_j the free-free Legendre family in eta (g_0 = 1: ny = 1 is the strip).
struct RitzSettings {
  RitzBasisKind basis = RitzBasisKind::kLegendre;
  int nx = 12;  // functions along xi, >= 1 (exactly 1 for the paper basis)
  int ny = 1;   // eta functions before the symmetry selection, >= 1
  ParitySubspace symmetry = ParitySubspace::kAll;
  // Messages name the option (ritz.nx, ...), the value and the rule.
  bool IsValid(std::string* error) const;
  // "legendre 12x1 all (n = 12)".
  std::string Describe() const;
};

// Throws std::invalid_argument when !settings.IsValid().
TensorProductBasis MakePlateBasis(const RitzSettings& settings);

}  // namespace platebif

#endif  // PLATEBIF_PROBLEMS_PLATE_BASIS_H_
