#ifndef PLATEBIF_CORE_RITZ_SUM_FACTORIZED_GRAM_H_
#define PLATEBIF_CORE_RITZ_SUM_FACTORIZED_GRAM_H_

#include <vector>

#include <Eigen/Dense>

#include "core/ritz/tensor_product_basis.h"
#include "core/run_status.h"

namespace platebif {

// H = sum_p [N_x N_y]_p^T S_p [N_x N_y]_p over the points p of a tabulated
// grid (TensorProductBasis::Tabulate or TabulateBlocks), with a symmetric
// 2 x 2 S_p = [s_xx s_xy; s_xy s_yy] per point (weights included): the
// Hessian of an integral of a function of (W_x, W_y), such as the plate's
// quartic membrane energy (docs/model.md 3).
//
// Sum factorization of the tensor part: with N_ij = f_i(x) g_j(y) and the
// points grouped by their x coordinate (a tensor grid, or a union of tensor
// blocks, has few distinct x), the y sums are done first, per group g,
//   T_g^(ab)(j, l) = sum_{p in g} s_ab(p) D_a g_j(y_p) D_b g_l(y_p),
// then the x sums,
//   H_(ij),(kl) = sum_g sum_ab D_a f_i(x_g) D_b f_k(x_g) T_g^(ab)(j, l),
// (D_x f = f', D_x g = g; D_y f = f, D_y g = g'): one product of an
// (nx (nx + 1) / 2) x 4 G and a 4 G x ny^2 matrix, G the number of groups:
// ~4 G n^2 flops instead of the ~2 nq n^2 of the rank update over the points
// (nq / G times fewer for nq points). The enrichment functions (not tensor
// products) are paired with the tensor ones through the same groups and with
// each other pointwise: O(nq ne (ny + ne) + G n ne).
// Immutable after construction; the scratch is the caller's (Workspace).
class SumFactorizedGram {
 public:
  // The grid's points grouped by x, and the 1D functions tabulated per group
  // (f, f') and per point (g, g'). The grid must come from this basis.
  SumFactorizedGram(const TensorProductBasis& basis, const TensorGridTables& grid);

  int GroupCount() const { return static_cast<int>(group_start_.size()) - 1; }
  int PointCount() const { return static_cast<int>(order_.size()); }
  // Whether the sum factorization does fewer flops than the rank update over
  // the points: 4 G < 2 nq (false for a strip, whose groups are single points).
  bool Pays() const { return 2 * GroupCount() < PointCount(); }
  // Whether some selected y function has a nonzero slope at a grid point
  // (false for the strip's constant).
  bool HasYDerivatives() const { return dg_.size() > 0 && dg_.cwiseAbs().maxCoeff() > 0.0; }

  // Scratch of AddLower, reused across calls; one call at a time per workspace.
  struct Workspace {
    Eigen::MatrixXd pairs, products, tensor_block;      // x factors, y sums, their product
    Eigen::MatrixXd scaled;                             // s_ab g or s_ab g' of one group
    Eigen::VectorXd s_xx, s_xy, s_yy;                   // S of one group
    Eigen::MatrixXd y1, y2, grouped1, grouped2;         // S applied to the enrichment's N_x, N_y
    Eigen::MatrixXd sums1, sums2, mixed_block, corner;  // their y sums, x sums and E^T S E
  };

  // lower += H on the lower triangle (diagonal included) of the Size() x
  // Size() matrix `lower`; s_xx, s_xy, s_yy have one entry per grid point in
  // the grid's order, `grid` is the one given to the constructor.
  // interrupt_requested is polled before each block of groups (the one place
  // of the loop over the grid): false when it said stop, lower then unchanged.
  bool AddLower(const Eigen::Ref<const Eigen::VectorXd>& s_xx, const Eigen::Ref<const Eigen::VectorXd>& s_xy,
                const Eigen::Ref<const Eigen::VectorXd>& s_yy, const TensorGridTables& grid,
                Eigen::Ref<Eigen::MatrixXd> lower, Workspace* workspace,
                const InterruptPoll& interrupt_requested = {}) const;

  // w_x = N_x q and w_y = N_y q at every grid point (grid order): per group
  // the x sums first (O(n G + nq ny) instead of O(nq n) for the tensor part).
  void Fields(const Eigen::Ref<const Eigen::VectorXd>& q, const TensorGridTables& grid, Eigen::VectorXd* w_x,
              Eigen::VectorXd* w_y) const;
  // gradient += N_x^T v_x + N_y^T v_y (v one entry per grid point, grid order),
  // the tensor part per group, y sums first.
  void AddTransposed(const Eigen::Ref<const Eigen::VectorXd>& v_x, const Eigen::Ref<const Eigen::VectorXd>& v_y,
                     const TensorGridTables& grid, Eigen::Ref<Eigen::VectorXd> gradient) const;

 private:
  // The y sums of the groups [begin, end) into products (ny^2 x 4 (end - begin))
  // and their x factors into pairs (nx (nx + 1) / 2 x 4 (end - begin)).
  void FillBlock(int begin, int end, const Eigen::Ref<const Eigen::VectorXd>& s_xx,
                 const Eigen::Ref<const Eigen::VectorXd>& s_xy, const Eigen::Ref<const Eigen::VectorXd>& s_yy,
                 Workspace* workspace) const;
  // tensor_block's (i <= k) entries into the lower triangle of the tensor block.
  void ScatterTensorBlock(const Eigen::MatrixXd& tensor_block, Eigen::Ref<Eigen::MatrixXd> lower) const;
  // The enrichment rows (tensor x enrichment and enrichment x enrichment).
  void AddEnrichmentRows(const Eigen::Ref<const Eigen::VectorXd>& s_xx, const Eigen::Ref<const Eigen::VectorXd>& s_xy,
                         const Eigen::Ref<const Eigen::VectorXd>& s_yy, const TensorGridTables& grid,
                         Eigen::Ref<Eigen::MatrixXd> lower, Workspace* workspace) const;

  int nx_ = 0, ny_ = 0, tensor_size_ = 0, enrichment_size_ = 0, max_group_size_ = 0;
  std::vector<int> order_;        // grid rows, grouped by x (ascending), grid order within a group
  std::vector<int> group_start_;  // group g is order_[group_start_[g] .. group_start_[g + 1])
  Eigen::MatrixXd f_, df_;        // nx x G: f_i(x_g), f_i'(x_g)
  Eigen::MatrixXd g_, dg_;        // nq x ny in order_: g_j(y_p), g_j'(y_p) of the selected y functions
};

}  // namespace platebif

#endif  // PLATEBIF_CORE_RITZ_SUM_FACTORIZED_GRAM_H_
