#ifndef PLATEBIF_CORE_RITZ_PROJECTED_ENRICHMENT_H_
#define PLATEBIF_CORE_RITZ_PROJECTED_ENRICHMENT_H_

#include <memory>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "core/linalg/matrix_arena.h"
#include "core/ritz/enrichment_functions.h"
#include "core/ritz/ritz_family.h"
#include "core/ritz/tensor_product_basis.h"

namespace platebif {

// One weighted Gram term of an inner product on the unit square:
// coefficient * int D_a u D_a v (the same derivative on both sides).
struct InnerProductTerm {
  Derivative2D derivative = Derivative2D::kValue;
  double coefficient = 1.0;
};

// An enrichment with the tensor space projected out: function k is
//   E'_k = sum_b V_bk E_b - sum_t C_tk N_t,
// E_b the functions of `base`, N_t the tensor functions f_i(x) g_j(y) of all
// x functions and all y functions (t = i * ny + j). Same span as tensor space
// plus base, so a Ritz value is unchanged in exact arithmetic; what changes is
// rounding. The base functions of a corner enrichment come within ~1e-6
// (relative, L2) of the tensor space at degree 16, so the Gram matrices of
// tensor + base lose definiteness in double precision: their enrichment block
// is a difference of O(1) numbers that should leave O(1e-12). E' is
// evaluated pointwise, where the difference costs only the rounding of one
// value, and its Gram entries are then integrated directly: they keep
// their relative accuracy however close E comes to the tensor space.
//
// Construction, per parity class of the base (the y-parities of tensor and
// base functions; classes never mix, so parities survive): C = A_tt^{-1} A_tb
// (long double Cholesky), A the given inner product's Gram matrix; the
// residual Gram S = A_bb - A_bt C is scaled to unit diagonal and
// eigen-decomposed; directions whose eigenvalue is below drop_tolerance are
// dropped (their residual is below the rounding of the Gram entries: no
// information left), the rest normalized to unit A-norm: V = D^-1/2 U L^-1/2.
class ProjectedEnrichment final : public EnrichmentFunctions {
 public:
  struct Options {
    std::vector<InnerProductTerm> inner_product = {
        {Derivative2D::kValue, 1.0}, {Derivative2D::kXX, 1.0}, {Derivative2D::kXY, 2.0}, {Derivative2D::kYY, 1.0}};
    // Relative residual (squared A-norm, base functions scaled to unit norm)
    // below which a direction is dropped, 0 <= drop_tolerance < 1.
    double drop_tolerance = 1e-13;
  };

  // Throws std::invalid_argument for null arguments, an invalid tolerance, a
  // base function without parity, or a tensor Gram matrix that is not
  // positive definite. arena, if given, holds the projection's nt x nt
  // scratch (the tensor Gram matrix, a term's Kronecker product and the
  // long-double Cholesky factor, core/linalg/matrix_arena.h), for a caller
  // that builds bases of growing size one after another.
  ProjectedEnrichment(std::shared_ptr<const RitzFamily1D> x_family, std::shared_ptr<const RitzFamily1D> y_family,
                      std::shared_ptr<const EnrichmentFunctions> base, const Options& options,
                      MatrixArena* arena = nullptr);

  int Size() const override { return static_cast<int>(parity_.size()); }
  std::string Name() const override { return base_->Name() + " (tensor space projected out)"; }
  void Evaluate(double x, double y, Eigen::Ref<Eigen::MatrixXd> out) const override;
  int Parity(int k) const override { return parity_[k]; }
  BlockQuadrature2D Rule() const override { return base_->Rule(); }
  BlockQuadrature2D QuarticRule() const override { return base_->QuarticRule(); }

  // Relative residual eigenvalues of the kept directions (ascending per
  // parity class): how far the enrichment stands out of the tensor space.
  const std::vector<double>& residuals() const { return residuals_; }
  int dropped() const { return dropped_; }

 private:
  void AddParityClass(ParitySubspace subspace, const Options& options, MatrixArena* arena);

  std::shared_ptr<const RitzFamily1D> x_family_;
  std::shared_ptr<const RitzFamily1D> y_family_;
  std::shared_ptr<const EnrichmentFunctions> base_;
  Eigen::MatrixXd mixing_;        // V: base size x Size()
  Eigen::MatrixXd coefficients_;  // C: (nx ny) x Size(), t = i * ny + j
  std::vector<int> parity_;
  std::vector<double> residuals_;
  int dropped_ = 0;
};

}  // namespace platebif

#endif  // PLATEBIF_CORE_RITZ_PROJECTED_ENRICHMENT_H_
