#ifndef PLATEBIF_CORE_RITZ_TENSOR_PRODUCT_BASIS_H_
#define PLATEBIF_CORE_RITZ_TENSOR_PRODUCT_BASIS_H_

#include <functional>
#include <memory>
#include <vector>

#include <Eigen/Dense>

#include "core/ritz/enrichment_functions.h"
#include "core/ritz/ritz_family.h"

namespace platebif {

// Which functions of the second (y) family enter a tensor-product basis, by
// their parity about y = 1/2. A problem with a y-reflection symmetry keeps its
// symmetric and antisymmetric solutions apart, so either subspace alone is an
// exact invariant subspace and costs a fraction of the full basis.
enum class ParitySubspace { kAll, kSymmetric, kAntisymmetric };
std::string ToString(ParitySubspace subspace);
// Returns false for an unknown name.
bool FromString(const std::string& name, ParitySubspace* subspace);

// 1D Gram matrix G_ij = int_0^1 weight(x) f_i^(a)(x) f_j^(b)(x) dx, with the
// weight a polynomial of degree <= weight_degree, integrated exactly.
Eigen::MatrixXd GramMatrix(const RitzFamily1D& family, int derivative_a, int derivative_b,
                           const std::function<double(double)>& weight, int weight_degree);

// Tabulated values of a tensor-product basis on a tensor quadrature grid:
// row p is grid point p, column k basis function k.
struct TensorGridTables {
  Eigen::VectorXd weights;  // product weights, one per grid point
  Eigen::MatrixXd d_x;      // d/dx of each basis function (TableColumns)
  Eigen::MatrixXd d_y;      // d/dy of each basis function (TableColumns)
  Eigen::VectorXd x, y;     // coordinates of each grid point (sum factorization)
};

// One Gram matrix int w(x) D_a N_i D_b N_j over the unit square (EnrichmentGram).
struct GramTerm {
  Derivative2D a = Derivative2D::kValue;                                // on the row function N_i
  Derivative2D b = Derivative2D::kValue;                                // on the column function N_j
  std::function<double(double)> x_weight = [](double) { return 1.0; };  // w(x)
};

// Basis functions N_k(x, y) = f_i(x) g_j(y) on the unit square, with i over the
// whole x family and j over the selected y functions, k = i * ny_selected + jj
// (the tensor part, k < TensorSize()); then, optionally, the selected
// functions of an enrichment (core/ritz/enrichment_functions.h),
// k = TensorSize() + kk: those of the subspace's parity (all for kAll).
class TensorProductBasis {
 public:
  // Throws std::invalid_argument if the selection leaves no y function, or if
  // a symmetric/antisymmetric subspace is asked of an enrichment whose
  // functions lack a parity.
  TensorProductBasis(std::shared_ptr<const RitzFamily1D> x_family, std::shared_ptr<const RitzFamily1D> y_family,
                     ParitySubspace subspace, std::shared_ptr<const EnrichmentFunctions> enrichment = nullptr);

  int Size() const { return TensorSize() + EnrichmentSize(); }
  int TensorSize() const { return x_size() * y_selected_size(); }
  int EnrichmentSize() const { return static_cast<int>(enrichment_indices_.size()); }
  int x_size() const { return x_family_->Size(); }
  int y_selected_size() const { return static_cast<int>(y_indices_.size()); }
  const std::vector<int>& y_indices() const { return y_indices_; }
  ParitySubspace subspace() const { return subspace_; }
  const RitzFamily1D& x_family() const { return *x_family_; }
  const RitzFamily1D& y_family() const { return *y_family_; }
  // Null without enrichment.
  const EnrichmentFunctions* enrichment() const { return enrichment_.get(); }
  // The enrichment's own index of this basis's enrichment function kk.
  int EnrichmentIndex(int kk) const { return enrichment_indices_[kk]; }

  // A (x) B restricted to the selected y functions; A is x_size^2, B is the
  // full y-family square matrix: the tensor block (TensorSize()^2) of a Gram matrix.
  Eigen::MatrixXd Kronecker(const Eigen::MatrixXd& x_matrix, const Eigen::MatrixXd& y_matrix) const;
  // The same into `result` (TensorSize() x TensorSize(), e.g. a block of
  // caller-owned storage).
  void Kronecker(const Eigen::MatrixXd& x_matrix, const Eigen::MatrixXd& y_matrix,
                 Eigen::Ref<Eigen::MatrixXd> result) const;

  // The enrichment columns of Gram matrices: entry (i, kk) of result t is
  // int w_t(x) D_a N_i D_b N_{TensorSize() + kk} for all Size() functions i,
  // by the enrichment's rule (sum-factorized over its tensor blocks; a
  // lower-half rule uses the parities). Empty matrices (Size() x 0) without
  // enrichment. The tensor block itself comes from Kronecker products of
  // exact 1D Gram matrices.
  std::vector<Eigen::MatrixXd> EnrichmentGram(const std::vector<GramTerm>& terms) const;

  // Row vector of d^(ox+oy) N_k / dx^ox dy^oy at (x, y): a linear functional
  // on the coefficient vector.
  Eigen::VectorXd PointFunctional(double x, double y, int x_order, int y_order) const;

  // Parity of basis function k under y -> 1 - y (+1, -1 or 0).
  int YParity(int k) const;

  // First derivatives on the tensor grid of the given 1D rules (enrichment
  // functions included, evaluated pointwise).
  // kEnrichment tables only the enrichment functions' columns in d_x and d_y
  // (nq x EnrichmentSize()): all that a sum factorization over the grid reads
  // (core/ritz/sum_factorized_gram.h), which does the tensor part from 1D tables.
  enum class TableColumns { kAll, kEnrichment };
  TensorGridTables Tabulate(const QuadratureRule& x_rule, const QuadratureRule& y_rule,
                            TableColumns columns = TableColumns::kAll) const;
  // The same on the points of a block rule. A lower-half rule is unfolded:
  // mirrored to y > 1/2 for the full basis, or its weights doubled in a
  // parity subspace, where every integrand built from products of an even
  // number of y-derivatives of same-parity functions (the quartic's, its
  // gradient's and Hessian's) is even about y = 1/2.
  TensorGridTables TabulateBlocks(const BlockQuadrature2D& rule, TableColumns columns = TableColumns::kAll) const;

 private:
  std::shared_ptr<const RitzFamily1D> x_family_;
  std::shared_ptr<const RitzFamily1D> y_family_;
  ParitySubspace subspace_;
  std::vector<int> y_indices_;
  std::shared_ptr<const EnrichmentFunctions> enrichment_;
  std::vector<int> enrichment_indices_;
};

}  // namespace platebif

#endif  // PLATEBIF_CORE_RITZ_TENSOR_PRODUCT_BASIS_H_
