#include "problems/plate_model.h"

#include "io/report_format.h"

#include <cmath>
#include <mutex>
#include <sstream>
#include <stdexcept>
#include <utility>

namespace platebif {
namespace {

// Every digit: a rejected value must read back as itself.
std::string Describe(double value) { return FormatForReport(value, 17); }

double One(double) { return 1.0; }

}  // namespace

bool PlateModelParameters::IsValid(std::string* error) const {
  auto fail = [&](const std::string& message) {
    if (error) *error = message;
    return false;
  };
  if (!(std::isfinite(aspect_ratio) && aspect_ratio > 0.0)) {
    return fail("PlateModelParameters::aspect_ratio = " + Describe(aspect_ratio) + ". Violated: 0 < c < infinity");
  }
  if (!(std::isfinite(poisson_ratio) && poisson_ratio > kMinPoissonRatio && poisson_ratio < kMaxPoissonRatio)) {
    return fail("PlateModelParameters::poisson_ratio = " + Describe(poisson_ratio) + ". Violated: -1 < nu < 0.5");
  }
  if (!std::isfinite(hub_radius_ratio)) {
    return fail("PlateModelParameters::hub_radius_ratio = " + Describe(hub_radius_ratio) + ". Violated: r finite");
  }
  return true;
}

namespace {

// 0.5 (A + A^T) in place: each pair of entries once, the same sums as the
// out-of-place form, without a second n x n matrix.
void Symmetrize(Eigen::MatrixXd* matrix) {
  Eigen::MatrixXd& a = *matrix;
  for (Eigen::Index j = 0; j < a.cols(); ++j) {
    for (Eigen::Index i = j + 1; i < a.rows(); ++i) a(i, j) = a(j, i) = 0.5 * (a(i, j) + a(j, i));
    a(j, j) = 0.5 * (a(j, j) + a(j, j));
  }
}

// The full Gram matrix from its tensor block (Kronecker products of exact 1D
// Gram matrices) and its enrichment columns (all functions x enrichment).
Eigen::MatrixXd Assembled(Eigen::MatrixXd tensor_block, const Eigen::MatrixXd& enrichment_columns) {
  const Eigen::Index nt = tensor_block.rows(), ne = enrichment_columns.cols(), n = nt + ne;
  if (ne == 0) {
    Symmetrize(&tensor_block);
    return tensor_block;
  }
  Eigen::MatrixXd full(n, n);
  full.topLeftCorner(nt, nt) = tensor_block;
  tensor_block.resize(0, 0);  // freed before the next term's block is made
  full.rightCols(ne) = enrichment_columns;
  full.bottomLeftCorner(ne, nt) = enrichment_columns.topRows(nt).transpose();
  Symmetrize(&full);
  return full;
}

PlateLinearTerms ComputeLinearTerms(const TensorProductBasis& basis) {
  const RitzFamily1D& fx = basis.x_family();
  const RitzFamily1D& fy = basis.y_family();
  const Eigen::MatrixXd x00 = GramMatrix(fx, 0, 0, One, 0), x11 = GramMatrix(fx, 1, 1, One, 0);
  const Eigen::MatrixXd x22 = GramMatrix(fx, 2, 2, One, 0), x20 = GramMatrix(fx, 2, 0, One, 0);
  const Eigen::MatrixXd y00 = GramMatrix(fy, 0, 0, One, 0), y11 = GramMatrix(fy, 1, 1, One, 0);
  const Eigen::MatrixXd y22 = GramMatrix(fy, 2, 2, One, 0), y20 = GramMatrix(fy, 2, 0, One, 0);
  const auto translation_weight = [](double x) { return x - 1.0; };
  const auto rotation_weight = [](double x) { return 0.5 * (1.0 - x * x); };
  const auto hub_weight = [](double x) { return 1.0 - x; };
  // The same integrals over the enrichment columns (none without enrichment):
  // xx, mixed (two halves), yy, twist, mass, translation, rotation, hub.
  using D = Derivative2D;
  const std::vector<Eigen::MatrixXd> columns = basis.EnrichmentGram({{D::kXX, D::kXX, One},
                                                                     {D::kXX, D::kYY, One},
                                                                     {D::kYY, D::kXX, One},
                                                                     {D::kYY, D::kYY, One},
                                                                     {D::kXY, D::kXY, One},
                                                                     {D::kValue, D::kValue, One},
                                                                     {D::kX, D::kX, translation_weight},
                                                                     {D::kX, D::kX, rotation_weight},
                                                                     {D::kX, D::kX, hub_weight}});
  PlateLinearTerms terms;
  terms.xx = Assembled(basis.Kronecker(x22, y00), columns[0]);
  Eigen::MatrixXd mixed = basis.Kronecker(x20, y20.transpose());
  mixed += basis.Kronecker(x20.transpose(), y20);
  terms.mixed = Assembled(std::move(mixed), columns[1] + columns[2]);
  terms.yy = Assembled(basis.Kronecker(x00, y22), columns[3]);
  terms.twist = Assembled(basis.Kronecker(x11, y11), columns[4]);
  terms.mass = Assembled(basis.Kronecker(x00, y00), columns[5]);
  terms.translation_prestress =
      Assembled(basis.Kronecker(GramMatrix(fx, 1, 1, translation_weight, 1), y00), columns[6]);
  terms.rotation_prestress = Assembled(basis.Kronecker(GramMatrix(fx, 1, 1, rotation_weight, 2), y00), columns[7]);
  terms.hub_prestress = Assembled(basis.Kronecker(GramMatrix(fx, 1, 1, hub_weight, 1), y00), columns[8]);
  return terms;
}

}  // namespace

Eigen::MatrixXd PlateLinearTerms::Bending(double c, double nu) const {
  // docs/model.md 3, B[W] expanded: W_xx^2 + 2 nu/c^2 W_xx W_yy + W_yy^2/c^4 + 2 (1 - nu)/c^2 W_xy^2.
  const double c2 = c * c;
  return xx + (nu / c2) * mixed + (1.0 / (c2 * c2)) * yy + (2.0 * (1.0 - nu) / c2) * twist;
}

Eigen::MatrixXd PlateLinearTerms::Load(SceneKind kind, double r) const {
  switch (kind) {
    case SceneKind::kRest: return Eigen::MatrixXd::Zero(mass.rows(), mass.cols());
    case SceneKind::kTranslation:
      // docs/model.md 3: G[W] = int (xi - 1) W_xi^2 (axial prestress of the accelerated plate).
      return translation_prestress;
    case SceneKind::kRotation:
      // docs/model.md 3: G[W] = int [(1 - xi^2)/2 + r (1 - xi)] W_xi^2 - W^2 (centrifugal
      // prestress minus the centrifugal softening of the in-plane deflection).
      return rotation_prestress + r * hub_prestress - mass;
  }
  return translation_prestress;
}

PlateModel::PlateModel(const PlateModelParameters& parameters, TensorProductBasis basis)
    : parameters_(parameters), basis_(std::move(basis)) {
  std::string error;
  if (!parameters_.IsValid(&error)) throw std::invalid_argument(error);
  terms_ = ComputeLinearTerms(basis_);
  bending_matrix_ = terms_.Bending(parameters_.aspect_ratio, parameters_.poisson_ratio);
  load_matrix_ = terms_.Load(parameters_.kind, parameters_.hub_radius_ratio);
  mass_matrix_ = terms_.mass;
  tip_functional_ = basis_.PointFunctional(1.0, 0.5, 0, 0);
  quartic_ = std::make_shared<QuarticGrid>();
}

const PlateModel::QuarticGrid& PlateModel::Quartic() const {
  // Built on first use: the linear (eigenvalue) route never needs it, and it
  // is the largest table of the model (nq x n, twice).
  std::call_once(quartic_->once, [this] {
    // With corner functions the integrand ~ rho^(4 Re s) is not a polynomial:
    // their corner-graded quartic rule (docs/graded_basis.md).
    quartic_->tables = basis_.enrichment()
                           ? basis_.TabulateBlocks(basis_.enrichment()->QuarticRule())
                           : basis_.Tabulate(basis_.x_family().ExactRule(4, 0), basis_.y_family().ExactRule(4, 0));
    quartic_->has_eta_derivatives = quartic_->tables.d_y.cwiseAbs().maxCoeff() > 0.0;
    if (quartic_->has_eta_derivatives) {
      SumFactorizedGram factorized(basis_, quartic_->tables);
      if (factorized.Pays()) quartic_->sum_factorized.emplace(std::move(factorized));
    }
  });
  return *quartic_;
}

Eigen::Vector3d PlateModel::QuarticParts(const Eigen::Ref<const Eigen::VectorXd>& q) const {
  const TensorGridTables& grid = Quartic().tables;
  const Eigen::VectorXd w_xi = grid.d_x * q, w_eta = grid.d_y * q;
  const Eigen::ArrayXd xi2 = w_xi.array().square(), eta2 = w_eta.array().square();
  return Eigen::Vector3d(grid.weights.dot((xi2 * xi2).matrix()), grid.weights.dot((xi2 * eta2).matrix()),
                         grid.weights.dot((eta2 * eta2).matrix()));
}

void PlateModel::MembraneFields(const Eigen::Ref<const Eigen::VectorXd>& q, Eigen::VectorXd* w_xi,
                                Eigen::VectorXd* w_eta, Eigen::VectorXd* a) const {
  const double inverse_c2 = 1.0 / (parameters_.aspect_ratio * parameters_.aspect_ratio);
  const TensorGridTables& grid = Quartic().tables;
  if (Quartic().sum_factorized) {
    Quartic().sum_factorized->Fields(q, grid, w_xi, w_eta);
  } else {
    w_xi->noalias() = grid.d_x * q;
    w_eta->noalias() = grid.d_y * q;
  }
  *a = w_xi->array().square() + inverse_c2 * w_eta->array().square();
}

double PlateModel::Energy(const Eigen::Ref<const Eigen::VectorXd>& q, double lambda) const {
  Eigen::VectorXd w_xi, w_eta, a;
  MembraneFields(q, &w_xi, &w_eta, &a);
  return 0.5 * q.dot(bending_matrix_ * q) + 0.5 * lambda * q.dot(load_matrix_ * q) +
         1.5 * Quartic().tables.weights.dot(a.cwiseProduct(a));
}

Eigen::VectorXd PlateModel::Gradient(const Eigen::Ref<const Eigen::VectorXd>& q, double lambda) const {
  Eigen::VectorXd gradient(Size());
  Workspace workspace;
  Gradient(q, lambda, gradient, &workspace);
  return gradient;
}

void PlateModel::Gradient(const Eigen::Ref<const Eigen::VectorXd>& q, double lambda,
                          Eigen::Ref<Eigen::VectorXd> gradient, Workspace* workspace) const {
  gradient = bending_matrix_ * q + lambda * (load_matrix_ * q);
  // The quartic's gradient vanishes at W = 0: the trivial branch pays only O(n^2).
  if (q.cwiseAbs().maxCoeff() == 0.0) return;
  const TensorGridTables& grid = Quartic().tables;
  const bool has_eta_derivatives = Quartic().has_eta_derivatives;
  Eigen::VectorXd& w_xi = workspace->w_xi;
  Eigen::VectorXd& w_eta = workspace->w_eta;
  Eigen::VectorXd& a = workspace->a;
  MembraneFields(q, &w_xi, &w_eta, &a);
  const double inverse_c2 = 1.0 / (parameters_.aspect_ratio * parameters_.aspect_ratio);
  // d(3/2 Q)/dq = 6 int a (W_xi dN/dxi + W_eta dN/deta / c^2).
  Eigen::VectorXd& weighted_a = workspace->weighted_a;
  weighted_a = 6.0 * grid.weights.cwiseProduct(a);
  if (Quartic().sum_factorized) {
    Quartic().sum_factorized->AddTransposed(weighted_a.cwiseProduct(w_xi), inverse_c2 * weighted_a.cwiseProduct(w_eta),
                                            grid, gradient);
    return;
  }
  gradient.noalias() += grid.d_x.transpose() * weighted_a.cwiseProduct(w_xi);
  if (has_eta_derivatives) {
    gradient.noalias() += grid.d_y.transpose() * (inverse_c2 * weighted_a.cwiseProduct(w_eta));
  }
}

Eigen::MatrixXd PlateModel::Hessian(const Eigen::Ref<const Eigen::VectorXd>& q, double lambda) const {
  Eigen::MatrixXd hessian(Size(), Size());
  Workspace workspace;
  Hessian(q, lambda, hessian, &workspace);
  return hessian;
}

bool PlateModel::Hessian(const Eigen::Ref<const Eigen::VectorXd>& q, double lambda, Eigen::Ref<Eigen::MatrixXd> hessian,
                         Workspace* workspace, const InterruptPoll& interrupt_requested,
                         QuarticAssembly assembly) const {
  hessian = bending_matrix_ + lambda * load_matrix_;
  // The quartic's Hessian vanishes at W = 0: the trivial branch pays only O(n^2).
  if (q.cwiseAbs().maxCoeff() == 0.0) return true;
  const TensorGridTables& grid = Quartic().tables;
  const bool has_eta_derivatives = Quartic().has_eta_derivatives;
  const Eigen::VectorXd& w_xi = workspace->w_xi;
  const Eigen::VectorXd& w_eta = workspace->w_eta;
  const Eigen::VectorXd& a = workspace->a;
  MembraneFields(q, &workspace->w_xi, &workspace->w_eta, &workspace->a);
  const double inverse_c2 = 1.0 / (parameters_.aspect_ratio * parameters_.aspect_ratio);
  // d^2(3/2 Q)/dq^2 = 12 int g g^T + 6 int a (N_xi N_xi^T + N_eta N_eta^T / c^2),
  // g = W_xi N_xi + W_eta N_eta / c^2 (half the gradient of a). At a Gauss
  // point with weight w this is [N_xi N_eta] S [N_xi N_eta]^T with the 2 x 2
  // positive semidefinite
  //   S = w (12 u u^T + 6 a diag(1, 1/c^2)),   u = (W_xi, W_eta / c^2),
  // so with S = R R^T (Cholesky, R lower) it is r1 r1^T + r2 r2^T,
  //   r1 = R11 N_xi + R21 N_eta,   r2 = R22 N_eta:
  // one symmetric rank update X^T X with 2 nq rows (three blocks of nq, one
  // per term, cost 3/2 the flops). A strip, whose N_eta vanish, has
  // S11 = 18 w W_xi^2 and needs only the r1 block: half the flops of the
  // n = 128 strip's Jacobian (bench/RESULTS.md table 3). A plate sums the
  // same products by xi groups instead (SumFactorizedGram::AddLower, ~nq / G
  // times fewer flops; the rank update stays its kDirect reference).
  const Eigen::Index nq = grid.weights.size();
  const Eigen::ArrayXd w = grid.weights.array();
  Eigen::MatrixXd& stacked = workspace->stacked;
  if (!has_eta_derivatives) {
    stacked.resize(nq, Size());
    stacked.noalias() = (std::sqrt(18.0) * w.sqrt() * w_xi.array()).matrix().asDiagonal() * grid.d_x;
    if (!workspace->rank_update.Apply(stacked, hessian, interrupt_requested)) return false;
    hessian.triangularView<Eigen::StrictlyUpper>() = hessian.transpose();
    return true;
  }
  const Eigen::ArrayXd u_eta = inverse_c2 * w_eta.array();
  const Eigen::ArrayXd s11 = w * (12.0 * w_xi.array().square() + 6.0 * a.array());
  const Eigen::ArrayXd s21 = w * (12.0 * w_xi.array() * u_eta);
  const Eigen::ArrayXd s22 = w * (12.0 * u_eta.square() + 6.0 * inverse_c2 * a.array());
  const std::optional<SumFactorizedGram>& factorized = Quartic().sum_factorized;
  if (assembly == QuarticAssembly::kAuto && factorized) {
    if (!factorized->AddLower(s11.matrix(), s21.matrix(), s22.matrix(), grid, hessian, &workspace->sum_factorized,
                              interrupt_requested)) {
      return false;
    }
    hessian.triangularView<Eigen::StrictlyUpper>() = hessian.transpose();
    return true;
  }
  // s11 = 0 only where W_xi = W_eta = 0, i.e. S = 0 there.
  const Eigen::ArrayXd r11 = s11.sqrt();
  const Eigen::ArrayXd r21 = (s11 > 0.0).select(s21 / r11, 0.0);
  // S is positive semidefinite; rounding may leave s22 - r21^2 a few ulps below 0.
  const Eigen::ArrayXd r22 = (s22 - r21.square()).max(0.0).sqrt();
  stacked.resize(2 * nq, Size());
  auto first = stacked.topRows(nq);
  first.noalias() = r11.matrix().asDiagonal() * grid.d_x;
  first.noalias() += r21.matrix().asDiagonal() * grid.d_y;
  stacked.bottomRows(nq).noalias() = r22.matrix().asDiagonal() * grid.d_y;
  if (!workspace->rank_update.Apply(stacked, hessian, interrupt_requested)) return false;
  hessian.triangularView<Eigen::StrictlyUpper>() = hessian.transpose();
  return true;
}

Eigen::VectorXd PlateModel::LoadDerivative(const Eigen::Ref<const Eigen::VectorXd>& q) const {
  return load_matrix_ * q;
}

Eigen::VectorXd PlateModel::EtaReflectionSigns() const {
  Eigen::VectorXd signs(Size());
  for (int k = 0; k < Size(); ++k) {
    const int parity = basis_.YParity(k);
    if (parity == 0) return Eigen::VectorXd::Zero(Size());
    signs(k) = parity;
  }
  return signs;
}

}  // namespace platebif
