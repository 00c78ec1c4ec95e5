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
void Symmetrize(Eigen::Ref<Eigen::MatrixXd> a) {
  for (Eigen::Index j = 0; j < a.cols(); ++j) {
    for (Eigen::Index i = j + 1; i < a.rows(); ++i) a(i, j) = a(j, i) = 0.5 * (a(i, j) + a(j, i));
    a(j, j) = 0.5 * (a(j, j) + a(j, j));
  }
}

// The Gram matrices of the linear terms (docs/model.md 3), PlateLinearTerms' fields.
enum class LinearTerm { kXX, kMixed, kYY, kTwist, kMass, kTranslation, kRotation, kHub };
constexpr int kLinearTermCount = 8;

// The arena's slots of the construction's scratch.
enum ArenaSlot { kTermSlot = 0, kSecondKroneckerSlot = 1 };

double TranslationWeight(double x) { return x - 1.0; }
double RotationWeight(double x) { return 0.5 * (1.0 - x * x); }
double HubWeight(double x) { return 1.0 - x; }

// Builds the terms one at a time into storage the caller gives: the tensor
// block from Kronecker products of exact 1D Gram matrices, the enrichment
// rows and columns from the enrichment's rule (none without enrichment).
class LinearTermAssembler {
 public:
  // Only the enrichment columns of `terms` are integrated.
  LinearTermAssembler(const TensorProductBasis& basis, const std::vector<LinearTerm>& terms, MatrixArena* arena)
      : basis_(basis), arena_(arena) {
    const RitzFamily1D& fx = basis.x_family();
    const RitzFamily1D& fy = basis.y_family();
    x00_ = GramMatrix(fx, 0, 0, One, 0), x11_ = GramMatrix(fx, 1, 1, One, 0);
    x22_ = GramMatrix(fx, 2, 2, One, 0), x20_ = GramMatrix(fx, 2, 0, One, 0);
    y00_ = GramMatrix(fy, 0, 0, One, 0), y11_ = GramMatrix(fy, 1, 1, One, 0);
    y22_ = GramMatrix(fy, 2, 2, One, 0), y20_ = GramMatrix(fy, 2, 0, One, 0);
    IntegrateEnrichmentColumns(terms);
  }

  // Term `term`'s full symmetric Size() x Size() matrix into `full`.
  void Assemble(LinearTerm term, Eigen::Ref<Eigen::MatrixXd> full) const {
    const Eigen::Index nt = basis_.TensorSize(), ne = basis_.EnrichmentSize();
    auto block = full.topLeftCorner(nt, nt);
    const RitzFamily1D& fx = basis_.x_family();
    switch (term) {
      case LinearTerm::kXX: basis_.Kronecker(x22_, y00_, block); break;
      case LinearTerm::kMixed: {
        basis_.Kronecker(x20_, y20_.transpose(), block);
        Eigen::Map<Eigen::MatrixXd> second = arena_->Matrix(kSecondKroneckerSlot, nt, nt);
        basis_.Kronecker(x20_.transpose(), y20_, second);
        block += second;
        break;
      }
      case LinearTerm::kYY: basis_.Kronecker(x00_, y22_, block); break;
      case LinearTerm::kTwist: basis_.Kronecker(x11_, y11_, block); break;
      case LinearTerm::kMass: basis_.Kronecker(x00_, y00_, block); break;
      case LinearTerm::kTranslation: basis_.Kronecker(GramMatrix(fx, 1, 1, TranslationWeight, 1), y00_, block); break;
      case LinearTerm::kRotation: basis_.Kronecker(GramMatrix(fx, 1, 1, RotationWeight, 2), y00_, block); break;
      case LinearTerm::kHub: basis_.Kronecker(GramMatrix(fx, 1, 1, HubWeight, 1), y00_, block); break;
    }
    if (ne > 0) {
      const Eigen::MatrixXd& columns = columns_[static_cast<int>(term)];
      full.rightCols(ne) = columns;
      full.bottomLeftCorner(ne, nt) = columns.topRows(nt).transpose();
    }
    Symmetrize(full);
  }

 private:
  void IntegrateEnrichmentColumns(const std::vector<LinearTerm>& terms) {
    using D = Derivative2D;
    std::vector<GramTerm> integrals;
    for (const LinearTerm term : terms) {
      switch (term) {
        case LinearTerm::kXX: integrals.push_back({D::kXX, D::kXX, One}); break;
        case LinearTerm::kMixed:  // its two halves
          integrals.push_back({D::kXX, D::kYY, One});
          integrals.push_back({D::kYY, D::kXX, One});
          break;
        case LinearTerm::kYY: integrals.push_back({D::kYY, D::kYY, One}); break;
        case LinearTerm::kTwist: integrals.push_back({D::kXY, D::kXY, One}); break;
        case LinearTerm::kMass: integrals.push_back({D::kValue, D::kValue, One}); break;
        case LinearTerm::kTranslation: integrals.push_back({D::kX, D::kX, TranslationWeight}); break;
        case LinearTerm::kRotation: integrals.push_back({D::kX, D::kX, RotationWeight}); break;
        case LinearTerm::kHub: integrals.push_back({D::kX, D::kX, HubWeight}); break;
      }
    }
    const std::vector<Eigen::MatrixXd> columns = basis_.EnrichmentGram(integrals);
    size_t next = 0;
    for (const LinearTerm term : terms) {
      Eigen::MatrixXd& target = columns_[static_cast<int>(term)];
      target = columns[next++];
      if (term == LinearTerm::kMixed) target += columns[next++];
    }
  }

  const TensorProductBasis& basis_;
  MatrixArena* arena_;
  Eigen::MatrixXd x00_, x11_, x22_, x20_, y00_, y11_, y22_, y20_;
  Eigen::MatrixXd columns_[kLinearTermCount];
};

PlateLinearTerms ComputeLinearTerms(const TensorProductBasis& basis) {
  using T = LinearTerm;
  MatrixArena arena;
  const LinearTermAssembler assembler(
      basis, {T::kXX, T::kMixed, T::kYY, T::kTwist, T::kMass, T::kTranslation, T::kRotation, T::kHub}, &arena);
  const int n = basis.Size();
  PlateLinearTerms terms;
  const auto assemble = [&](LinearTerm term, Eigen::MatrixXd* matrix) {
    matrix->resize(n, n);
    assembler.Assemble(term, *matrix);
  };
  assemble(T::kXX, &terms.xx);
  assemble(T::kMixed, &terms.mixed);
  assemble(T::kYY, &terms.yy);
  assemble(T::kTwist, &terms.twist);
  assemble(T::kMass, &terms.mass);
  assemble(T::kTranslation, &terms.translation_prestress);
  assemble(T::kRotation, &terms.rotation_prestress);
  assemble(T::kHub, &terms.hub_prestress);
  return terms;
}

// One term of K_b or G with its weight: the matrix is sum weight * term.
struct WeightedTerm {
  LinearTerm term;
  double weight;
};

// docs/model.md 3, B[W] expanded: W_xx^2 + 2 nu/c^2 W_xx W_yy + W_yy^2/c^4 + 2 (1 - nu)/c^2 W_xy^2.
// The one statement of K_b's weights: PlateLinearTerms::Bending and the
// model's own K_b both sum them, in this order.
std::vector<WeightedTerm> BendingWeights(double c, double nu) {
  const double c2 = c * c;
  return {{LinearTerm::kXX, 1.0},
          {LinearTerm::kMixed, nu / c2},
          {LinearTerm::kYY, 1.0 / (c2 * c2)},
          {LinearTerm::kTwist, 2.0 * (1.0 - nu) / c2}};
}

// G(r) of the scene kind, docs/model.md 3 (none at rest): translation
// G[W] = int (xi - 1) W_xi^2 (axial prestress of the accelerated plate);
// rotation G[W] = int [(1 - xi^2)/2 + r (1 - xi)] W_xi^2 - W^2 (centrifugal
// prestress minus the centrifugal softening of the in-plane deflection).
std::vector<WeightedTerm> LoadWeights(SceneKind kind, double r) {
  switch (kind) {
    case SceneKind::kRest: return {};
    case SceneKind::kTranslation: return {{LinearTerm::kTranslation, 1.0}};
    case SceneKind::kRotation: return {{LinearTerm::kRotation, 1.0}, {LinearTerm::kHub, r}, {LinearTerm::kMass, -1.0}};
  }
  return {};
}

// sum weight * term(term) into *sum (n x n; zero for no terms). The first
// term's weight is 1 in every table, so the sum is that of the expression
// written out (a + w b + ...) bit for bit.
template <typename TermOf>
void SumWeighted(const std::vector<WeightedTerm>& weights, int n, const TermOf& term_of, Eigen::MatrixXd* sum) {
  if (weights.empty()) {
    sum->setZero(n, n);
    return;
  }
  *sum = weights.front().weight * term_of(weights.front().term);
  for (size_t i = 1; i < weights.size(); ++i) *sum += weights[i].weight * term_of(weights[i].term);
}

const Eigen::MatrixXd& TermOf(const PlateLinearTerms& terms, LinearTerm term) {
  switch (term) {
    case LinearTerm::kXX: return terms.xx;
    case LinearTerm::kMixed: return terms.mixed;
    case LinearTerm::kYY: return terms.yy;
    case LinearTerm::kTwist: return terms.twist;
    case LinearTerm::kMass: return terms.mass;
    case LinearTerm::kTranslation: return terms.translation_prestress;
    case LinearTerm::kRotation: return terms.rotation_prestress;
    case LinearTerm::kHub: return terms.hub_prestress;
  }
  return terms.mass;
}

}  // namespace

Eigen::MatrixXd PlateLinearTerms::Bending(double c, double nu) const {
  Eigen::MatrixXd sum;
  SumWeighted(
      BendingWeights(c, nu), mass.rows(),
      [this](LinearTerm term) -> const Eigen::MatrixXd& { return TermOf(*this, term); }, &sum);
  return sum;
}

Eigen::MatrixXd PlateLinearTerms::Load(SceneKind kind, double r) const {
  Eigen::MatrixXd sum;
  SumWeighted(
      LoadWeights(kind, r), mass.rows(),
      [this](LinearTerm term) -> const Eigen::MatrixXd& { return TermOf(*this, term); }, &sum);
  return sum;
}

PlateModel::PlateModel(const PlateModelParameters& parameters, TensorProductBasis basis, MatrixArena* arena)
    : parameters_(parameters), basis_(std::move(basis)) {
  std::string error;
  if (!parameters_.IsValid(&error)) throw std::invalid_argument(error);
  MatrixArena own;
  MatrixArena& scratch = arena != nullptr ? *arena : own;
  AssembleLinearMatrices(&scratch);
  tip_functional_ = basis_.PointFunctional(1.0, 0.5, 0, 0);
  quartic_ = std::make_shared<QuarticGrid>();
  linear_terms_ = std::make_shared<LinearTermsCache>();
}

void PlateModel::AssembleLinearMatrices(MatrixArena* arena) {
  // Only K_b, G and M are kept (the weights of PlateLinearTerms::Bending and
  // Load at this model's c, nu, r): each term is built into the arena's
  // scratch and added in; G's M is the kept one.
  const std::vector<WeightedTerm> bending = BendingWeights(parameters_.aspect_ratio, parameters_.poisson_ratio);
  const std::vector<WeightedTerm> load = LoadWeights(parameters_.kind, parameters_.hub_radius_ratio);
  std::vector<LinearTerm> terms = {LinearTerm::kMass};
  for (const std::vector<WeightedTerm>* table : {&bending, &load}) {
    for (const WeightedTerm& weighted : *table) {
      if (weighted.term != LinearTerm::kMass) terms.push_back(weighted.term);
    }
  }
  const LinearTermAssembler assembler(basis_, terms, arena);
  const int n = Size();
  Eigen::Map<Eigen::MatrixXd> scratch = arena->Matrix(kTermSlot, n, n);
  assembler.Assemble(LinearTerm::kMass, scratch);
  mass_matrix_ = scratch;
  const auto term_of = [&](LinearTerm term) -> Eigen::Ref<const Eigen::MatrixXd> {
    if (term == LinearTerm::kMass) return mass_matrix_;
    assembler.Assemble(term, scratch);
    return scratch;
  };
  SumWeighted(bending, n, term_of, &bending_matrix_);
  SumWeighted(load, n, term_of, &load_matrix_);
}

const PlateLinearTerms& PlateModel::linear_terms() const {
  std::call_once(linear_terms_->once, [this] { linear_terms_->terms = ComputeLinearTerms(basis_); });
  return linear_terms_->terms;
}

TensorGridTables PlateModel::TabulateQuartic(TensorProductBasis::TableColumns columns) const {
  // With corner functions the integrand ~ rho^(4 Re s) is not a polynomial:
  // their corner-graded quartic rule (docs/graded_basis.md).
  return basis_.enrichment()
             ? basis_.TabulateBlocks(basis_.enrichment()->QuarticRule(), columns)
             : basis_.Tabulate(basis_.x_family().ExactRule(4, 0), basis_.y_family().ExactRule(4, 0), columns);
}

const PlateModel::QuarticGrid& PlateModel::Quartic() const {
  // Built on first use: the linear (eigenvalue) route never needs it.
  std::call_once(quartic_->once, [this] {
    // Where the sum factorization pays (every plate) it reads only the
    // enrichment's columns of the nq x n tables, the largest of the model
    // (core/ritz/sum_factorized_gram.h): the rest are not made.
    using Columns = TensorProductBasis::TableColumns;
    quartic_->tables = TabulateQuartic(Columns::kEnrichment);
    SumFactorizedGram factorized(basis_, quartic_->tables);
    const bool enrichment_has_eta = quartic_->tables.d_y.size() > 0 && quartic_->tables.d_y.cwiseAbs().maxCoeff() > 0.0;
    if (factorized.Pays() && (factorized.HasYDerivatives() || enrichment_has_eta)) {
      quartic_->sum_factorized.emplace(std::move(factorized));
      return;
    }
    quartic_->tables = TabulateQuartic(Columns::kAll);
    quartic_->has_eta_derivatives = quartic_->tables.d_y.cwiseAbs().maxCoeff() > 0.0;
  });
  return *quartic_;
}

const TensorGridTables& PlateModel::DirectTables() const {
  const QuarticGrid& grid = Quartic();
  if (!grid.sum_factorized) return grid.tables;
  std::call_once(quartic_->direct_once,
                 [this] { quartic_->direct_tables = TabulateQuartic(TensorProductBasis::TableColumns::kAll); });
  return quartic_->direct_tables;
}

Eigen::Vector3d PlateModel::QuarticParts(const Eigen::Ref<const Eigen::VectorXd>& q) const {
  const TensorGridTables& grid = DirectTables();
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
  const TensorGridTables& direct = DirectTables();  // every column: the rank update reads them all
  // s11 = 0 only where W_xi = W_eta = 0, i.e. S = 0 there.
  const Eigen::ArrayXd r11 = s11.sqrt();
  const Eigen::ArrayXd r21 = (s11 > 0.0).select(s21 / r11, 0.0);
  // S is positive semidefinite; rounding may leave s22 - r21^2 a few ulps below 0.
  const Eigen::ArrayXd r22 = (s22 - r21.square()).max(0.0).sqrt();
  stacked.resize(2 * nq, Size());
  auto first = stacked.topRows(nq);
  first.noalias() = r11.matrix().asDiagonal() * direct.d_x;
  first.noalias() += r21.matrix().asDiagonal() * direct.d_y;
  stacked.bottomRows(nq).noalias() = r22.matrix().asDiagonal() * direct.d_y;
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
