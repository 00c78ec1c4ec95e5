#ifndef PLATEBIF_TESTS_PROBLEMS_RITZ_SETTINGS_FOR_TESTS_H_
#define PLATEBIF_TESTS_PROBLEMS_RITZ_SETTINGS_FOR_TESTS_H_

#include "problems/plate_basis.h"

namespace platebif {
namespace testing_plate {

// A discretization of the given kind and size, other settings at their defaults.
inline RitzSettings MakeRitz(RitzBasisKind basis, int nx, int ny, ParitySubspace symmetry) {
  RitzSettings ritz;
  ritz.basis = basis;
  ritz.nx = nx;
  ritz.ny = ny;
  ritz.symmetry = symmetry;
  return ritz;
}

}  // namespace testing_plate
}  // namespace platebif

#endif  // PLATEBIF_TESTS_PROBLEMS_RITZ_SETTINGS_FOR_TESTS_H_
