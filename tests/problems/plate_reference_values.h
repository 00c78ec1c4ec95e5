#ifndef PLATEBIF_TESTS_PROBLEMS_PLATE_REFERENCE_VALUES_H_
#define PLATEBIF_TESTS_PROBLEMS_PLATE_REFERENCE_VALUES_H_

// Independent reference values for the c = 1, nu = 0.3 cantilever plate
// (translation for critical loads, rest for frequencies), computed with the
// graded spline family (ritz.basis = graded, docs/graded_basis.md), a basis
// family independent of the corner-enriched Legendre basis the tests check.
// Every value is a conforming Rayleigh-Ritz value, hence an UPPER bound of the
// exact one; the enriched basis must come out below it (it is more accurate)
// and within the stated distance.

namespace platebif {
namespace plate_reference {

// Symmetric first critical load: graded splines, p = 14..16, sigma =
// 0.7..0.75, n = 1734..3082 (symmetric subspace, buckling solve alone), five
// families agreeing to 2.5e-11 (docs/graded_basis.md, "Reference value"):
// 7.62158561908 +- 2e-11 absolute (2.6e-12 relative).
inline constexpr double kSymmetricCriticalLoad = 7.62158561908;
inline constexpr double kSymmetricCriticalLoadUncertainty = 2e-11;

// Antisymmetric first critical load: the lowest (so the best) of four graded
// discretizations, antisymmetric subspace, buckling solve alone:
//   p 14, sigma 0.7,  36 x 60 (n = 1080): 45.480234280092503
//   p 14, sigma 0.7,  42 x 72 (n = 1512): 45.480234278904057
//   p 14, sigma 0.75, 48 x 84 (n = 2016): 45.480234253601672
//   p 16, sigma 0.7,  46 x 80 (n = 1840): 45.480234238226167
// The graded sequence is still moving by ~1e-9 relative (ritz.nx/ny puts no
// layers at the free-free tip corners xi = 1): an upper bound good to ~2e-9.
inline constexpr double kAntisymmetricCriticalLoadUpperBound = 45.480234238226167;
inline constexpr double kAntisymmetricCriticalLoadGradedError = 2e-9;  // relative

// Frequencies at rest varpi_1..5 (symmetric: 1, 3, 4; antisymmetric: 2, 5):
// graded p = 8, sigma = 0.6, 22 x 34 per parity subspace (n = 374); 18 x 28
// and 20 x 32 give 3.4710023541, 8.5061904854, 21.283895414, 27.198683369,
// 30.954201594 and 3.4710023401, 8.5061904230, 21.283895312, 27.198683230,
// 30.954201289. Larger graded meshes lose the mass matrix's definiteness in
// double precision (22 x 36 symmetric returns varpi_2 = 20.56, 24 x 38 and
// 26 x 40 wrong values), so these are the best upper bounds the graded family
// gives. varpi_1 and varpi_3 converge (graded error ~2e-9 relative); varpi_2,
// varpi_4 and varpi_5 saturate: the graded xi mesh has no layers at the
// free-free tip corners, which these modes load. Per-mode graded error,
// relative, taken as twice the distance to the (lower, hence better)
// enriched 24 x 24 values: the agreement is only that good.
inline constexpr double kVarpiUpperBound[5] = {3.471002336969454, 8.506190420112990, 21.283895304928290,
                                               27.198683222387920, 30.954201277330469};
inline constexpr double kVarpiGradedError[5] = {3e-9, 1.6e-7, 3e-9, 1.7e-7, 4e-7};

// The tip-graded spline family (tests/problems/tip_graded_reference_test.cc,
// DISABLED_Generator prints these): graded splines p = 10, sigma = 0.6, xi with
// 3 uniform spans, 11 root layers and 10 tip layers (truncated powers at the
// free tip, GradedClampedFreeOptions), eta with layers at both free edges,
// 32 x 44 per parity subspace (n = 704), so graded towards all four corners.
// Every value is an upper bound. 30 x 40 (8 tip layers, the same 11 root layers) gives
// the same to 2e-13 relative: the tip is converged; the root layers are not
// (p = 12 at the same mesh is worse, 3e-9 to 1e-9): the symmetric
// p_c is 1.25e-9 above the 5-family reference kSymmetricCriticalLoad, and the
// antisymmetric one 7.4e-10 above the enriched 36 x 36 value. Larger meshes
// lose the frequency solve's definiteness in double precision (36 x 48).
// Four tip layers (p 8, sigma 0.6: 20 x 32 without, 24 x 32 with) lower
// varpi_2, varpi_4, varpi_5 by 7.9e-8, 8.3e-8, 1.9e-7 and the antisymmetric
// p_c by 9.0e-8 (the symmetric p_c, varpi_1, varpi_3 by 1.6e-9, 7.4e-10,
// 1.1e-9): what the tip corners' singularity (m = 2.757,
// problems/williams_corner.h kFreeFree) cost the graded family above.
inline constexpr double kTipGradedSymmetricCriticalLoad = 7.62158562863339;
inline constexpr double kTipGradedAntisymmetricCriticalLoad = 45.4802342388431;
inline constexpr double kTipGradedVarpi[5] = {3.47100233481627, 8.50618974368168, 21.2838952773677, 27.1986809732699,
                                              30.9541952573563};
// Relative, one-sided (the values lie above the exact ones): the measured
// 1.25e-9 of the symmetric p_c, rounded up.
inline constexpr double kTipGradedUncertainty = 2e-9;
// The enriched N x N checked against them (tests/studies/tip_graded_agreement_test.cc):
// coarse enough that the tip-loaded values' errors (antisymmetric p_c, varpi_2,
// varpi_4, varpi_5: 7e-8 .. 2e-7 at 12 x 12, 7e-9 .. 3e-8 at 16 x 16) stand
// well above the reference's.
inline constexpr int kTipGradedCheckedSizes[2] = {12, 16};

// Greenhill's load (9/4) j^2, j the first zero of J_{-1/3} (docs/model.md 7):
// the strip's first critical load, and the plate's for nu = 0 at every c
// (docs/model.md 7: an eta-independent W then satisfies the free-edge
// conditions exactly).
inline constexpr double kGreenhill = 7.837347438943;

}  // namespace plate_reference
}  // namespace platebif

#endif  // PLATEBIF_TESTS_PROBLEMS_PLATE_REFERENCE_VALUES_H_
