#ifndef PLATEBIF_PROBLEMS_PLATE_MODEL_H_
#define PLATEBIF_PROBLEMS_PLATE_MODEL_H_

#include <memory>
#include <mutex>
#include <optional>
#include <string>

#include <Eigen/Dense>

#include "core/linalg/matrix_arena.h"
#include "core/linalg/symmetric_rank_update.h"
#include "core/ritz/sum_factorized_gram.h"
#include "core/ritz/tensor_product_basis.h"
#include "problems/scene_kind.h"

namespace platebif {

// The admissible Poisson's ratios of an isotropic material: -1 < nu < 1/2
// (positive bulk and shear moduli; docs/model.md 1).
inline constexpr double kMinPoissonRatio = -1.0;
inline constexpr double kMaxPoissonRatio = 0.5;

// The aspect ratios c = b / a a scene may have: kMinAspectRatio < c <
// kMaxAspectRatio. K_b's width terms carry c^-2 and c^-4 (docs/model.md 3):
// below 1e-4 they exceed the beam's terms by more than 1 / eps = 4.5e15, so no
// basis that bends across the width keeps the lowest frequency (c^-4 overflows
// at c = 1e-77); above 1e8 they fall below eps of the beam's, so the plate is
// the strip (plate.model strip) to double precision, and beyond c = 1e77
// their subnormal products make the assembly slow (measured: 19 s at c = 1e308).
inline constexpr double kMinAspectRatio = 1e-4;
inline constexpr double kMaxAspectRatio = 1e8;

// The loads a scene or a load range may reach: |lambda| <= kLargestLoad (and
// |r| for the hub). Beyond it K_T = K_b + lambda G overflows or keeps no digit
// of K_b (its entries are O(1) to O(1e4), docs/model.md 3); no plate is
// meaningful near it.
inline constexpr double kLargestLoad = 1e100;

// Dimensionless plate and motion of docs/model.md 3.
struct PlateModelParameters {
  SceneKind kind = SceneKind::kTranslation;
  double aspect_ratio = 1.0;      // c = b / a, > 0
  double poisson_ratio = 0.3;     // nu, -1 < nu < 1/2
  double hub_radius_ratio = 0.0;  // r = R / a (rotation only), finite
  // Returns false and says why (field, value, rule) when a value is out of range.
  bool IsValid(std::string* error) const;
};

// The linear parts of the Ritz model, each independent of c, nu and r, so
// that a family of models in one of those parameters (a pitchfork locus) is
// assembled in O(n^2) per parameter value.
struct PlateLinearTerms {
  Eigen::MatrixXd xx;                     // int W_xixi^2                   (docs/model.md 3, coefficient 1)
  Eigen::MatrixXd mixed;                  // 2 int W_xixi W_etaeta           (coefficient nu / c^2)
  Eigen::MatrixXd yy;                     // int W_etaeta^2                  (1 / c^4)
  Eigen::MatrixXd twist;                  // int W_xieta^2                   (2 (1 - nu) / c^2)
  Eigen::MatrixXd mass;                   // int W^2
  Eigen::MatrixXd translation_prestress;  // int (xi - 1) W_xi^2
  Eigen::MatrixXd rotation_prestress;     // int (1 - xi^2)/2 W_xi^2
  Eigen::MatrixXd hub_prestress;          // int (1 - xi) W_xi^2  (coefficient r)
  // K_b(c, nu), the Hessian of 1/2 B.
  Eigen::MatrixXd Bending(double c, double nu) const;
  // G(r) of the scene kind (zero at rest).
  Eigen::MatrixXd Load(SceneKind kind, double r) const;
};

// Ritz discretization of PiBar[W] = 1/2 B[W] + 1/2 lambda G[W] + 3/2 Q[W]
// (docs/model.md 3) with W = sum_k q_k N_k(xi, eta). lambda is p (translation) or
// gamma^2 (rotation); the rest scene has G = 0.
//
// Quadrature: the linear terms B, G, M are Kronecker products of 1D Gram
// matrices, each integrated by Gauss-Legendre exact for its polynomial degree;
// the quartic Q is evaluated pointwise on a tensor Gauss grid exact for degree
// 4 * max degree in each direction (its integrand, and that of its first and
// second derivatives, are polynomials of at most that degree), so residual and
// Jacobian are exact up to rounding. A residual costs O(n nq), a Jacobian
// O(n^2 nq); no n^4 tensor is formed. On a plate both are sum-factorized over
// the grid's distinct xi (core/ritz/sum_factorized_gram.h): O(n G + nq ny) and
// O(n^2 G) for G distinct xi (G = 2 nx + 3 on the Gauss grid). The grid is
// tabulated on the first nonlinear evaluation (Energy, Gradient, Hessian,
// QuarticParts at q != 0), so the eigenvalue route (trivial state) never pays
// for it.
// With a corner enrichment (basis().enrichment(), problems/corner_enrichment.h)
// the rows and columns of the enrichment functions in B, G, M come from the
// enrichment's corner-graded rule, and the quartic is integrated on the
// enrichment's QuarticRule() instead of the Gauss grid (its integrand is not
// a polynomial there; docs/graded_basis.md, "Quadrature").
// Immutable after construction (the lazy grid and linear terms are built once,
// thread-safely).
class PlateModel {
 public:
  // arena, if given, holds the construction's n x n scratch (one Gram term at a
  // time, core/linalg/matrix_arena.h): a caller that builds models of growing
  // size one after another (a refinement series) keeps one for all of them.
  PlateModel(const PlateModelParameters& parameters, TensorProductBasis basis, MatrixArena* arena = nullptr);

  int Size() const { return basis_.Size(); }
  const PlateModelParameters& parameters() const { return parameters_; }
  const TensorProductBasis& basis() const { return basis_; }

  // PiBar(q, lambda).
  double Energy(const Eigen::Ref<const Eigen::VectorXd>& q, double lambda) const;
  // Scratch of Gradient and Hessian, reused across calls by a caller that
  // evaluates often (problems/plate_system.h): the Hessian's 2 nq x n rank-update
  // factor is the model's largest temporary (1.2 MB at n = 96), and a fresh one
  // per call costs page faults under the C library's default heap settings
  // (bench/RESULTS.md, "Heap settings"). One evaluation at a time per workspace.
  struct Workspace {
    Eigen::VectorXd w_xi, w_eta, a, weighted_a;
    Eigen::MatrixXd stacked;
    SymmetricRankUpdate rank_update;
    SumFactorizedGram::Workspace sum_factorized;
  };
  // How Hessian integrates the quartic's part: kAuto sum-factorizes it over
  // the tensor grid (core/ritz/sum_factorized_gram.h) where that does fewer
  // flops (every plate), kDirect is the rank update over every grid point
  // (the strip's path, and the reference the sum factorization is tested on).
  enum class QuarticAssembly { kAuto, kDirect };

  // F = dPiBar/dq.
  Eigen::VectorXd Gradient(const Eigen::Ref<const Eigen::VectorXd>& q, double lambda) const;
  void Gradient(const Eigen::Ref<const Eigen::VectorXd>& q, double lambda, Eigen::Ref<Eigen::VectorXd> gradient,
                Workspace* workspace) const;
  // K_T = d^2 PiBar / dq^2 (symmetric).
  Eigen::MatrixXd Hessian(const Eigen::Ref<const Eigen::VectorXd>& q, double lambda) const;
  // interrupt_requested, if given, is polled between the quartic's blocks
  // (the rank update's, core/linalg/symmetric_rank_update.h, or the sum
  // factorization's groups of xi, core/ritz/sum_factorized_gram.h): false
  // when it said stop, the hessian then partial.
  bool Hessian(const Eigen::Ref<const Eigen::VectorXd>& q, double lambda, Eigen::Ref<Eigen::MatrixXd> hessian,
               Workspace* workspace, const InterruptPoll& interrupt_requested = {},
               QuarticAssembly assembly = QuarticAssembly::kAuto) const;
  // dF/dlambda = G q.
  Eigen::VectorXd LoadDerivative(const Eigen::Ref<const Eigen::VectorXd>& q) const;

  // K_b: Hessian of 1/2 B (docs/model.md 3), symmetric positive definite.
  const Eigen::MatrixXd& BendingMatrix() const { return bending_matrix_; }
  // G: Hessian of 1/2 G[W]; dK_T/dlambda.
  const Eigen::MatrixXd& LoadMatrix() const { return load_matrix_; }
  // M: Gram matrix of int W^2 (Leissa's frequency form, docs/model.md 3).
  const Eigen::MatrixXd& MassMatrix() const { return mass_matrix_; }

  // W(1, 1/2): tip deflection in thicknesses at the middle of the free edge.
  double TipDeflection(const Eigen::Ref<const Eigen::VectorXd>& q) const { return tip_functional_.dot(q); }
  const Eigen::VectorXd& TipFunctional() const { return tip_functional_; }

  // Built on first use (a locus's parameter family, the softening threshold):
  // the model itself keeps only K_b, G and M.
  const PlateLinearTerms& linear_terms() const;
  // (int W_xi^4, int W_xi^2 W_eta^2, int W_eta^4), so that
  // Q[W] = Q0 + 2 Q1 / c^2 + Q2 / c^4 for any aspect ratio c.
  Eigen::Vector3d QuarticParts(const Eigen::Ref<const Eigen::VectorXd>& q) const;

  // Sign of each coefficient under eta -> 1 - eta (all +1 for a symmetric
  // subspace); the zero vector if some basis function has no parity.
  Eigen::VectorXd EtaReflectionSigns() const;

 private:
  // Pointwise membrane quantities: W_xi, W_eta / c^2 and a = W_xi^2 + W_eta^2 / c^2.
  void MembraneFields(const Eigen::Ref<const Eigen::VectorXd>& q, Eigen::VectorXd* w_xi, Eigen::VectorXd* w_eta,
                      Eigen::VectorXd* a) const;

  PlateModelParameters parameters_;
  TensorProductBasis basis_;
  Eigen::MatrixXd bending_matrix_;
  Eigen::MatrixXd load_matrix_;
  Eigen::MatrixXd mass_matrix_;
  Eigen::VectorXd tip_functional_;
  // The quartic's grid, tabulated on first use (Quartic()); shared by copies
  // of the model, which have the same basis.
  struct QuarticGrid {
    std::once_flag once;
    // Only the enrichment's columns where sum_factorized is set.
    TensorGridTables tables;
    bool has_eta_derivatives = true;                  // false for the strip (ny = 1): N_eta = 0
    std::optional<SumFactorizedGram> sum_factorized;  // where it pays (SumFactorizedGram::Pays)
    std::once_flag direct_once;
    TensorGridTables direct_tables;  // every column, for kDirect and QuarticParts beside sum_factorized
  };
  TensorGridTables TabulateQuartic(TensorProductBasis::TableColumns columns) const;
  const QuarticGrid& Quartic() const;
  // The grid's tables with every column (DirectTables().weights are Quartic().tables.weights).
  const TensorGridTables& DirectTables() const;
  std::shared_ptr<QuarticGrid> quartic_;
  struct LinearTermsCache {
    std::once_flag once;
    PlateLinearTerms terms;
  };
  std::shared_ptr<LinearTermsCache> linear_terms_;  // shared by copies, as the grid
  void AssembleLinearMatrices(MatrixArena* arena);
};

}  // namespace platebif

#endif  // PLATEBIF_PROBLEMS_PLATE_MODEL_H_
