#ifndef PLATEBIF_PROBLEMS_SHAPE_FIELD_H_
#define PLATEBIF_PROBLEMS_SHAPE_FIELD_H_

#include <string>
#include <vector>

#include <Eigen/Dense>

#include "core/ritz/tensor_product_basis.h"
#include "problems/trivial_state_modes.h"

namespace platebif {

// output.grid's bounds and default (DefaultShapeGrid).
inline constexpr int kMinGridPoints = 2;
inline constexpr int kMaxGridPoints = 1001;
inline constexpr int kDefaultGridAlongXi = 41;
inline constexpr double kDefaultGridPerAspect = 40.0;  // 1 + round(40 c) along eta
inline constexpr int kMinDefaultGridAlongEta = 5;
inline constexpr int kMaxDefaultGridAlongEta = 161;

// The sampling grid of a written shape (output.grid = NX, NY): xi_i = i / (NX - 1),
// eta_j = j / (NY - 1), both ends included.
struct ShapeGrid {
  int nx = kDefaultGridAlongXi;  // points along xi (root to tip), 2..1001
  int ny = 21;                   // points along eta, 2..1001
  // Messages name output.grid, the value and the rule.
  bool IsValid(std::string* error) const;
};

// The default grid for aspect ratio c = b / a: 41 points along xi and
// 1 + round(40 c) along eta (square cells), the latter clipped to 5..161.
ShapeGrid DefaultShapeGrid(double aspect_ratio);

// Reads "NX, NY" (two integers, comma or space separated). Returns false and
// says why (naming output.grid) otherwise.
bool ParseShapeGrid(const std::string& text, ShapeGrid* grid, std::string* error);

// W(xi, eta) = sum_k q_k N_k(xi, eta) (docs/model.md 3) on the grid: entry
// (i, j) is W(xi_i, eta_j), in the coefficients' unit (W / h for a state).
// Any basis kind (the tensor part and its corner enrichment). On the clamped
// edge xi = 0 every basis function vanishes, so that row is 0 exactly (the
// corner functions are not evaluated at their singular corner).
// Throws std::invalid_argument when q.size() != basis.Size().
Eigen::MatrixXd EvaluateShape(const TensorProductBasis& basis, const Eigen::VectorXd& q, const ShapeGrid& grid);

// W at one point (xi, eta) of the closed unit square; 0 on xi = 0.
double EvaluateShapeAt(const TensorProductBasis& basis, const Eigen::VectorXd& q, double xi, double eta);

// The character of a mode shape: its parity about eta = 1/2 and its nodal
// lines, counted as sign changes of W along the plate's free edges:
//  - across: sign changes of W(xi, 0) for 0 < xi <= 1 (nodal lines that cross
//    the side edge, roughly parallel to the clamped root: the bending order
//    minus one);
//  - along: sign changes of W(1, eta) for 0 <= eta <= 1 (nodal lines that
//    reach the tip, roughly parallel to the plate's axis: 0 bending, 1 the
//    torsion line eta = 1/2, 2 chordwise bending, ...).
// Values below 1e-3 of max |W| on the edge are skipped (a nodal line through a
// sample point, W ~ xi^2 next to the root, the corner singularity's tiny
// oscillation), so a crossing through one is counted once.
struct ModeCharacter {
  ModeSymmetry symmetry = ModeSymmetry::kMixed;
  int nodal_across = 0;
  int nodal_along = 0;
  // "1st bending", "1st torsion", "2nd bending", "chordwise (0, 2)", ...:
  // bending for (across m - 1, along 0), torsion for an antisymmetric
  // (m - 1, 1), otherwise "<symmetry> (across, along)".
  std::string Name() const;
};

// Samples each edge at 801 points (independent of any output grid).
ModeCharacter CharacterizeMode(const TensorProductBasis& basis, const Eigen::VectorXd& q);

// The same for the columns of `modes` (n x k), for a caller that
// characterizes a set of modes once (`platebif modes`): each edge sample's
// functional is evaluated once and applied to every mode, so the call holds
// 801 x k samples per edge instead of ModeCharacterizer's two 801 x n tables.
// The characters are ModeCharacterizer's.
std::vector<ModeCharacter> CharacterizeModes(const TensorProductBasis& basis,
                                             const Eigen::Ref<const Eigen::MatrixXd>& modes);

// The same for many modes of one basis one after another (the rows of a
// branch): the edge samples' functionals are tabulated once (two 801 x n
// matrices), each mode then costs two products.
class ModeCharacterizer {
 public:
  explicit ModeCharacterizer(const TensorProductBasis& basis);
  ModeCharacter Characterize(const Eigen::VectorXd& q) const;

 private:
  const TensorProductBasis& basis_;
  Eigen::MatrixXd side_;  // rows: W(xi_i, 0), 0 < xi_i <= 1
  Eigen::MatrixXd tip_;   // rows: W(1, eta_j), 0 <= eta_j <= 1
};

}  // namespace platebif

#endif  // PLATEBIF_PROBLEMS_SHAPE_FIELD_H_
