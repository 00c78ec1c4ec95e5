#include "core/newton/kinsol_newton.h"

#include "io/report_format.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <exception>
#include <limits>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <type_traits>

// The only file that sees SUNDIALS: its API changed in version 7 (SUNContext
// creation, error handling), so a port touches this file alone.
#include <kinsol/kinsol.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sundials/sundials_linearsolver.h>
#include <sunmatrix/sunmatrix_dense.h>

namespace platebif {

namespace {

std::string ReturnFlagName(int flag) {
  // KINGetReturnFlagName mallocs its answer.
  char* name = KINGetReturnFlagName(flag);
  std::string result = name != nullptr ? name : "KIN_UNKNOWN_FLAG";
  std::free(name);
  return result;
}

double MaxNormOrNaN(const Eigen::VectorXd& v) {
  if (!v.allFinite()) return std::numeric_limits<double>::quiet_NaN();
  return v.size() == 0 ? 0.0 : v.lpNorm<Eigen::Infinity>();
}

struct ContextDeleter {
  void operator()(SUNContext context) const { SUNContext_Free(&context); }
};
struct VectorDeleter {
  void operator()(N_Vector vector) const { N_VDestroy(vector); }
};
struct MatrixDeleter {
  void operator()(SUNMatrix matrix) const { SUNMatDestroy(matrix); }
};
struct LinearSolverDeleter {
  void operator()(SUNLinearSolver solver) const { SUNLinSolFree(solver); }
};
struct KinsolDeleter {
  void operator()(void* memory) const { KINFree(&memory); }
};

int ZeroDenseMatrix(SUNMatrix matrix) {
  std::fill_n(SUNDenseMatrix_Data(matrix), SUNDenseMatrix_LData(matrix), 0.0);
  return SUNMAT_SUCCESS;
}

// KINSOL's linear solver: Eigen's blocked partial-pivoting LU on the dense
// SUNMatrix, as a SUNDIALS "direct" linear solver. SUNLinSol_Dense factors
// with an unblocked column loop (SUNDlsMat_denseGETRF), which was 36% of a
// whole n = 128 strip trace (bench/RESULTS.md); Eigen's blocked LU is ~5x
// faster there and equal at n = 16. Same mathematics (Gaussian elimination
// with row pivoting), same contract: an exactly zero or non-finite pivot is
// the recoverable SUNLS_LUFACT_FAIL, with lastflag = its 1-based column, as
// SUNDIALS' own dense solver reports it (Eigen's LU would otherwise return
// finite garbage for a singular matrix).
struct EigenLuContent {
  Eigen::PartialPivLU<Eigen::MatrixXd> lu;
  sunindextype last_flag = 0;
};

EigenLuContent* LuContent(SUNLinearSolver solver) { return static_cast<EigenLuContent*>(solver->content); }

SUNLinearSolver_Type EigenLuType(SUNLinearSolver /*solver*/) { return SUNLINEARSOLVER_DIRECT; }
SUNLinearSolver_ID EigenLuId(SUNLinearSolver /*solver*/) { return SUNLINEARSOLVER_CUSTOM; }
int EigenLuInitialize(SUNLinearSolver solver) {
  LuContent(solver)->last_flag = 0;
  return SUNLS_SUCCESS;
}

int EigenLuSetup(SUNLinearSolver solver, SUNMatrix matrix) {
  EigenLuContent* content = LuContent(solver);
  const sunindextype rows = SUNDenseMatrix_Rows(matrix);
  if (rows != SUNDenseMatrix_Columns(matrix)) return SUNLS_ILL_INPUT;
  try {
    content->lu.compute(Eigen::Map<const Eigen::MatrixXd>(SUNDenseMatrix_Data(matrix), rows, rows));
  } catch (...) {
    return SUNLS_MEM_FAIL;  // std::bad_alloc: nothing else in Eigen's LU throws
  }
  const auto& factors = content->lu.matrixLU();
  for (sunindextype k = 0; k < rows; ++k) {
    const double pivot = factors(k, k);
    if (pivot == 0.0 || !std::isfinite(pivot)) {
      content->last_flag = k + 1;
      return SUNLS_LUFACT_FAIL;
    }
  }
  content->last_flag = 0;
  return SUNLS_SUCCESS;
}

int EigenLuSolve(SUNLinearSolver solver, SUNMatrix matrix, N_Vector x, N_Vector b, realtype /*tolerance*/) {
  const sunindextype rows = SUNDenseMatrix_Rows(matrix);
  Eigen::Map<Eigen::VectorXd> solution(N_VGetArrayPointer(x), rows);
  const Eigen::Map<const Eigen::VectorXd> right_side(N_VGetArrayPointer(b), rows);
  // x and b may be the same vector: solve into a temporary (no aliasing).
  solution = LuContent(solver)->lu.solve(right_side).eval();
  LuContent(solver)->last_flag = 0;
  return SUNLS_SUCCESS;
}

sunindextype EigenLuLastFlag(SUNLinearSolver solver) { return LuContent(solver)->last_flag; }

int EigenLuFree(SUNLinearSolver solver) {
  if (solver == nullptr) return SUNLS_SUCCESS;
  delete LuContent(solver);
  solver->content = nullptr;
  SUNLinSolFreeEmpty(solver);
  return SUNLS_SUCCESS;
}

// nullptr if SUNDIALS cannot allocate the shell.
SUNLinearSolver NewEigenLuSolver(SUNContext context) {
  auto content = std::make_unique<EigenLuContent>();
  SUNLinearSolver solver = SUNLinSolNewEmpty(context);
  if (solver == nullptr) return nullptr;
  solver->ops->gettype = EigenLuType;
  solver->ops->getid = EigenLuId;
  solver->ops->initialize = EigenLuInitialize;
  solver->ops->setup = EigenLuSetup;
  solver->ops->solve = EigenLuSolve;
  solver->ops->lastflag = EigenLuLastFlag;
  solver->ops->free = EigenLuFree;
  solver->content = content.release();
  return solver;
}

using ContextHandle = std::unique_ptr<std::remove_pointer_t<SUNContext>, ContextDeleter>;
using VectorHandle = std::unique_ptr<std::remove_pointer_t<N_Vector>, VectorDeleter>;
using MatrixHandle = std::unique_ptr<std::remove_pointer_t<SUNMatrix>, MatrixDeleter>;
using LinearSolverHandle = std::unique_ptr<std::remove_pointer_t<SUNLinearSolver>, LinearSolverDeleter>;
using KinsolHandle = std::unique_ptr<void, KinsolDeleter>;

}  // namespace

struct KinsolNewton::Impl {
  int size = 0;
  Options options;

  // Declaration order is construction order; members are destroyed in
  // reverse, i.e. KINSOL memory, linear solver, matrix, vectors, context, as
  // SUNDIALS requires (each object refers to the ones declared above it).
  ContextHandle context;
  VectorHandle solution;
  VectorHandle unit_scale;
  MatrixHandle jacobian;
  LinearSolverHandle linear_solver;
  KinsolHandle kinsol;

  // State of the Solve in progress. The callbacks receive `this` as user
  // data; Impl lives on the heap, so the pointer survives moves of the
  // KinsolNewton that owns it.
  const NonlinearSystem* system = nullptr;
  std::exception_ptr pending_exception;
  std::string last_kinsol_message;
  int nonfinite_residuals = 0;
  int nonfinite_jacobians = 0;
  // Options::interrupt_requested said stop in a callback.
  bool interrupted = false;
  long jacobian_evaluations = 0;
  Eigen::VectorXd residual;
  // The last residual evaluated and where. KINSOL's first evaluation is at
  // the initial guess the wrapper has just checked, its last at the iterate
  // it returns, which the wrapper checks again: both come from here, two
  // residual calls fewer per corrector call.
  Eigen::VectorXd last_evaluated_at;
  Eigen::VectorXd last_residual;
  bool has_last_residual = false;
  int residual_evaluations = 0;

  // F(y) into f, from the cache when y is bit for bit where F was last evaluated.
  void EvaluateResidual(const Eigen::Ref<const Eigen::VectorXd>& y, Eigen::Ref<Eigen::VectorXd> f) {
    if (has_last_residual && last_evaluated_at == y) {
      f = last_residual;
      return;
    }
    system->Residual(y, f);
    ++residual_evaluations;
    last_evaluated_at = y;
    last_residual = f;
    has_last_residual = true;
  }

  // Parts of Solve (defined after the class).
  bool SettledAtInitialGuess(const Eigen::VectorXd& y, KinsolNewton::Summary* summary);
  int RunKinsol(Eigen::VectorXd* y, KinsolNewton::Summary* summary);
  void RecordResidual(KinsolNewton::Summary* summary) const;

  void ResetSolveState(const NonlinearSystem* new_system) {
    system = new_system;
    pending_exception = nullptr;
    last_kinsol_message.clear();
    nonfinite_residuals = 0;
    nonfinite_jacobians = 0;
    interrupted = false;
    jacobian_evaluations = 0;
    has_last_residual = false;
    residual_evaluations = 0;
  }

  void Check(int flag, const char* call) const {
    if (flag < 0) {
      throw std::runtime_error(std::string("KinsolNewton: ") + call + " failed with " + ReturnFlagName(flag) +
                               (last_kinsol_message.empty() ? "" : ": " + last_kinsol_message));
    }
  }

  // The interrupt poll, remembered: a negative return then means "stop", not a bad residual.
  bool StopRequestedNow() {
    if (!interrupted && StopRequested(options.interrupt_requested)) interrupted = true;
    return interrupted;
  }

  // A C++ exception must not unwind through KINSOL's C frames, so the
  // callbacks catch everything, park it and return a negative
  // (unrecoverable) code; Solve rethrows once KINSol has returned.
  static int ResidualCallback(N_Vector y, N_Vector f, void* user_data) {
    Impl* impl = static_cast<Impl*>(user_data);
    if (impl->pending_exception || impl->StopRequestedNow()) return -1;
    try {
      const Eigen::Map<const Eigen::VectorXd> y_view(N_VGetArrayPointer(y), impl->size);
      Eigen::Map<Eigen::VectorXd> f_view(N_VGetArrayPointer(f), impl->size);
      impl->EvaluateResidual(y_view, f_view);
      if (!f_view.allFinite()) {
        // Recoverable: in a full Newton step KINSOL halves the step and
        // retries (up to 5 times) instead of iterating on NaN.
        ++impl->nonfinite_residuals;
        return 1;
      }
      return 0;
    } catch (...) {
      impl->pending_exception = std::current_exception();
      return -1;
    }
  }

  static int JacobianCallback(N_Vector y, N_Vector /*f*/, SUNMatrix jacobian, void* user_data, N_Vector /*work1*/,
                              N_Vector /*work2*/) {
    Impl* impl = static_cast<Impl*>(user_data);
    if (impl->pending_exception || impl->StopRequestedNow()) return -1;
    try {
      ++impl->jacobian_evaluations;
      const Eigen::Map<const Eigen::VectorXd> y_view(N_VGetArrayPointer(y), impl->size);
      // Dense SUNDIALS storage is one column-major block with leading
      // dimension = rows, exactly Eigen's default layout: no copy needed.
      Eigen::Map<Eigen::MatrixXd> jacobian_view(SUNDenseMatrix_Data(jacobian), impl->size, impl->size);
      // KINSOL has zeroed the buffer (ZeroDenseMatrix): an entry the system
      // does not write is a zero, not the previous Jacobian's.
      impl->system->Jacobian(y_view, jacobian_view);
      if (!jacobian_view.allFinite()) {
        ++impl->nonfinite_jacobians;
        return 1;
      }
      return 0;
    } catch (...) {
      impl->pending_exception = std::current_exception();
      return -1;
    }
  }

  // Replaces KINSOL's default handler, which prints to stderr: the message
  // belongs in the Summary. Must not throw (called from C).
  static void ErrorHandler(int /*error_code*/, const char* module, const char* function, char* message,
                           void* user_data) {
    Impl* impl = static_cast<Impl*>(user_data);
    try {
      impl->last_kinsol_message = std::string(module != nullptr ? module : "") +
                                  "::" + (function != nullptr ? function : "") + ": " +
                                  (message != nullptr ? message : "");
    } catch (...) {
    }
  }
};

bool KinsolNewton::Options::IsValid(std::string* error, std::string* field) const {
  std::string problem, failed;
  const auto positive_finite = [&problem, &failed](const char* name, double value) {
    if (!problem.empty()) return;
    const std::string prefix = std::string("KinsolNewton::Options::") + name + " = " + FormatShortest(value) + ". ";
    failed = name;
    if (value > 0.0 && !std::isfinite(value)) {
      problem = prefix + "Violated: " + name + " finite";
    } else if (!kToleranceRule.Holds(value)) {
      problem = prefix + "Violated: " + kToleranceRule.Statement(name);
    } else {
      failed.clear();
    }
  };
  positive_finite("residual_tolerance", residual_tolerance);
  positive_finite("step_tolerance", step_tolerance);
  if (problem.empty() && !kMaxIterationsRule.Holds(max_iterations)) {
    failed = "max_iterations";
    problem = "KinsolNewton::Options::max_iterations = " + std::to_string(max_iterations) +
              ". Violated: " + kMaxIterationsRule.Statement("max_iterations");
  }
  if (problem.empty()) {
    const std::string prefix = "KinsolNewton::Options::max_newton_step = " + FormatShortest(max_newton_step) + ". ";
    failed = "max_newton_step";
    if (!(max_newton_step >= 0.0)) {
      problem = prefix + "Violated: max_newton_step >= 0";
    } else if (!std::isfinite(max_newton_step)) {
      problem = prefix + "Violated: max_newton_step finite";
    }
  }
  if (problem.empty()) return true;
  if (error != nullptr) *error = problem;
  if (field != nullptr) *field = failed;
  return false;
}

std::string KinsolNewton::ToString(Summary::Status status) {
  switch (status) {
    case Summary::Status::kNotRun: return "not_run";
    case Summary::Status::kConverged: return "converged";
    case Summary::Status::kMaxIterations: return "max_iterations";
    case Summary::Status::kLineSearchFailed: return "line_search_failed";
    case Summary::Status::kStalled: return "stalled";
    case Summary::Status::kLinearSolverFailed: return "linear_solver_failed";
    case Summary::Status::kCallbackFailed: return "callback_failed";
    case Summary::Status::kFailed: return "failed";
    case Summary::Status::kInterrupted: return "interrupted";
  }
  return "unknown";
}

bool KinsolNewton::FromString(const std::string& name, Summary::Status* status) {
  using Status = Summary::Status;
  for (Status candidate :
       {Status::kNotRun, Status::kConverged, Status::kMaxIterations, Status::kLineSearchFailed, Status::kStalled,
        Status::kLinearSolverFailed, Status::kCallbackFailed, Status::kFailed, Status::kInterrupted}) {
    if (ToString(candidate) == name) {
      *status = candidate;
      return true;
    }
  }
  return false;
}

std::string KinsolNewton::Summary::BriefReport() const {
  std::ostringstream out;
  out << "KinsolNewton: " << KinsolNewton::ToString(status) << ", " << iterations << " iterations, "
      << residual_evaluations << " residual evaluations, ||F||_inf = " << FormatShortest(residual_norm);
  return out.str();
}

std::string KinsolNewton::Summary::FullReport() const {
  std::ostringstream out;
  out << "KinsolNewton summary\n"
      << "  status:               " << KinsolNewton::ToString(status) << (IsUsable() ? " (usable)" : " (not usable)")
      << "\n"
      << "  iterations:           " << iterations << "\n"
      << "  residual evaluations: " << residual_evaluations << "\n"
      << "  jacobian evaluations: " << jacobian_evaluations << "\n"
      << "  ||F(y)||_inf:         " << FormatShortest(residual_norm) << "\n"
      << "  message:              " << message << "\n";
  return out.str();
}

KinsolNewton::KinsolNewton(int size, const Options& options) : impl_(std::make_unique<Impl>()) {
  if (size < 1) {
    throw std::invalid_argument("KinsolNewton: size = " + std::to_string(size) + ". Violated: size >= 1");
  }
  std::string error;
  if (!options.IsValid(&error)) throw std::invalid_argument(error);
  Impl& impl = *impl_;
  impl.size = size;
  impl.options = options;
  impl.residual.resize(size);

  SUNContext context = nullptr;
  if (SUNContext_Create(nullptr, &context) != 0 || context == nullptr) {
    throw std::runtime_error("KinsolNewton: SUNContext_Create failed");
  }
  impl.context.reset(context);
  impl.solution.reset(N_VNew_Serial(size, context));
  impl.unit_scale.reset(N_VNew_Serial(size, context));
  if (!impl.solution || !impl.unit_scale) {
    throw std::runtime_error("KinsolNewton: N_VNew_Serial failed");
  }
  N_VConst(1.0, impl.unit_scale.get());
  impl.jacobian.reset(SUNDenseMatrix(size, size, context));
  if (!impl.jacobian) throw std::runtime_error("KinsolNewton: SUNDenseMatrix failed");
  // KINSOL zeroes the matrix before every Jacobian call (kinLsSetup, for a
  // direct solver); SUNMatZero_Dense is a scalar loop that measured 5.7 % of
  // a whole n = 32 strip trace (bench/RESULTS.md). The ops table belongs to
  // this matrix object, so the same operation, vectorized, replaces it.
  impl.jacobian->ops->zero = ZeroDenseMatrix;
  impl.linear_solver.reset(NewEigenLuSolver(context));
  if (!impl.linear_solver) throw std::runtime_error("KinsolNewton: SUNLinSolNewEmpty failed");
  impl.kinsol.reset(KINCreate(context));
  if (!impl.kinsol) throw std::runtime_error("KinsolNewton: KINCreate failed");

  void* memory = impl.kinsol.get();
  // First, so that errors of the calls below land in our message, not stderr.
  impl.Check(KINSetErrHandlerFn(memory, &Impl::ErrorHandler, impl_.get()), "KINSetErrHandlerFn");
  impl.Check(KINInit(memory, &Impl::ResidualCallback, impl.solution.get()), "KINInit");
  impl.Check(KINSetUserData(memory, impl_.get()), "KINSetUserData");
  impl.Check(KINSetLinearSolver(memory, impl.linear_solver.get(), impl.jacobian.get()), "KINSetLinearSolver");
  impl.Check(KINSetJacFn(memory, &Impl::JacobianCallback), "KINSetJacFn");
  // KINSOL's default keeps a Jacobian for 10 iterations (modified Newton);
  // 1 re-evaluates it every iteration, which makes this exact Newton.
  impl.Check(KINSetMaxSetupCalls(memory, 1), "KINSetMaxSetupCalls");
  // Residual monitoring only decides when to refresh a stale Jacobian; with a
  // fresh one every iteration it has nothing to do.
  impl.Check(KINSetNoResMon(memory, SUNTRUE), "KINSetNoResMon");
  impl.Check(KINSetFuncNormTol(memory, options.residual_tolerance), "KINSetFuncNormTol");
  impl.Check(KINSetScaledStepTol(memory, options.step_tolerance), "KINSetScaledStepTol");
  impl.Check(KINSetNumMaxIters(memory, options.max_iterations), "KINSetNumMaxIters");
  impl.Check(KINSetPrintLevel(memory, 0), "KINSetPrintLevel");
  if (options.max_newton_step > 0.0) {
    impl.Check(KINSetMaxNewtonStep(memory, options.max_newton_step), "KINSetMaxNewtonStep");
  }
}

KinsolNewton::~KinsolNewton() = default;
KinsolNewton::KinsolNewton(KinsolNewton&&) noexcept = default;
KinsolNewton& KinsolNewton::operator=(KinsolNewton&&) noexcept = default;

int KinsolNewton::Size() const {
  if (!impl_) throw std::logic_error("KinsolNewton::Size called on a moved-from object");
  return impl_->size;
}

const KinsolNewton::Options& KinsolNewton::options() const {
  if (!impl_) throw std::logic_error("KinsolNewton::options called on a moved-from object");
  return impl_->options;
}

namespace {

using Summary = KinsolNewton::Summary;

void CheckSolveArguments(int solver_size, const NonlinearSystem& system, const Eigen::VectorXd* y) {
  if (y == nullptr) {
    throw std::invalid_argument("KinsolNewton::Solve: y = nullptr. Violated: y != nullptr");
  }
  if (system.Size() != solver_size || y->size() != solver_size) {
    throw std::invalid_argument("KinsolNewton::Solve: solver size = " + std::to_string(solver_size) +
                                ", system.Size() = " + std::to_string(system.Size()) + ", y->size() = " +
                                std::to_string(y->size()) + ". Violated: system.Size() == y->size() == solver size");
  }
}

// Status and message of a KINSOL return whose residual did not pass the test
// (or was non-finite). `context` holds the counters the messages quote.
struct FailureContext {
  int flag = 0;
  const KinsolNewton::Options* options = nullptr;
  const std::string* kinsol_message = nullptr;
  int nonfinite_residuals = 0;
  int nonfinite_jacobians = 0;
};

// KINSOL said "success" but the residual itself decides (KIN_STEP_LT_STPTOL also means a stall).
void DescribeSuccessFlagFailure(const std::string& flag_name, const std::string& norm_text,
                                const KinsolNewton::Options& options, Summary* summary) {
  if (std::isnan(summary->residual_norm)) {
    summary->status = Summary::Status::kCallbackFailed;
    summary->message = "KINSOL returned " + flag_name + " but the residual at the returned y has non-finite entries";
    return;
  }
  summary->status = Summary::Status::kStalled;
  summary->message = "stalled (" + flag_name +
                     "): the step fell below step_tolerance = " + FormatShortest(options.step_tolerance) + " with " +
                     norm_text + " > residual_tolerance = " + FormatShortest(options.residual_tolerance);
}

void DescribeFailure(const FailureContext& context, Summary* summary) {
  const int flag = context.flag;
  const std::string flag_name = ReturnFlagName(flag);
  const std::string norm_text = "||F||_inf = " + FormatShortest(summary->residual_norm);
  const std::string kinsol_text = context.kinsol_message->empty() ? "" : " (" + *context.kinsol_message + ")";
  const std::string tail = "(" + flag_name + "), " + norm_text + kinsol_text;
  switch (flag) {
    case KIN_SUCCESS:
    case KIN_INITIAL_GUESS_OK:
    case KIN_STEP_LT_STPTOL: DescribeSuccessFlagFailure(flag_name, norm_text, *context.options, summary); break;
    case KIN_MAXITER_REACHED:
      summary->status = Summary::Status::kMaxIterations;
      summary->message = "not converged in max_iterations = " + std::to_string(context.options->max_iterations) +
                         " iterations " + tail;
      break;
    case KIN_LINESEARCH_NONCONV:
    case KIN_LINESEARCH_BCFAIL:
      summary->status = Summary::Status::kLineSearchFailed;
      summary->message = "line search failed " + tail;
      break;
    case KIN_LINIT_FAIL:
    case KIN_LSETUP_FAIL:
    case KIN_LSOLVE_FAIL:
    case KIN_LINSOLV_NO_RECOVERY:
      if (context.nonfinite_jacobians > 0) {
        summary->status = Summary::Status::kCallbackFailed;
        summary->message = "the Jacobian has non-finite entries " + tail;
      } else {
        summary->status = Summary::Status::kLinearSolverFailed;
        summary->message = "the Newton linear system could not be solved: the Jacobian is singular " + tail;
      }
      break;
    case KIN_SYSFUNC_FAIL:
    case KIN_FIRST_SYSFUNC_ERR:
    case KIN_REPTD_SYSFUNC_ERR:
      summary->status = Summary::Status::kCallbackFailed;
      summary->message = "the residual has non-finite entries at " + std::to_string(context.nonfinite_residuals) +
                         " trial point(s) " + tail;
      break;
    case KIN_MXNEWT_5X_EXCEEDED:
      summary->status = Summary::Status::kFailed;
      summary->message = "diverging: five consecutive steps of maximum length " + tail;
      break;
    default:
      summary->status = Summary::Status::kFailed;
      summary->message = "KINSOL failed " + tail;
      break;
  }
}

}  // namespace

// Checked here rather than left to KINSOL, which accepts an initial guess
// only at 0.01 * fnormtol: "converged" must mean the same test everywhere.
// Outside KINSOL, an exception from the system propagates directly. True
// when *summary is final (converged or a non-finite residual).
bool KinsolNewton::Impl::SettledAtInitialGuess(const Eigen::VectorXd& y, Summary* summary) {
  EvaluateResidual(y, residual);
  RecordResidual(summary);
  if (std::isnan(summary->residual_norm)) {
    summary->status = Summary::Status::kCallbackFailed;
    summary->message = "the residual at the initial guess has non-finite entries";
    return true;
  }
  if (summary->residual_norm <= options.residual_tolerance) {
    // Every point of a trivial branch ends here: a fixed text, no number
    // formatting (that was 8% of a 16-unknown trace); the norm is in
    // residual_norm.
    summary->status = Summary::Status::kConverged;
    summary->message = "converged: the initial guess has ||F||_inf <= residual_tolerance";
    return true;
  }
  return false;
}

// KINSol from *y, the iterate it returns written back to *y; rethrows an
// exception the callbacks parked. Returns KINSOL's flag.
int KinsolNewton::Impl::RunKinsol(Eigen::VectorXd* y, Summary* summary) {
  N_Vector start = solution.get();
  Eigen::Map<Eigen::VectorXd>(N_VGetArrayPointer(start), size) = *y;
  void* memory = kinsol.get();
  const int flag =
      KINSol(memory, start, options.line_search ? KIN_LINESEARCH : KIN_NONE, unit_scale.get(), unit_scale.get());
  *y = Eigen::Map<const Eigen::VectorXd>(N_VGetArrayPointer(start), size);
  if (pending_exception) {
    system = nullptr;
    std::exception_ptr pending = pending_exception;
    pending_exception = nullptr;
    std::rethrow_exception(pending);
  }
  long iterations = 0;
  KINGetNumNonlinSolvIters(memory, &iterations);
  summary->iterations = static_cast<int>(iterations);
  summary->jacobian_evaluations = static_cast<int>(jacobian_evaluations);
  return flag;
}

void KinsolNewton::Impl::RecordResidual(Summary* summary) const {
  summary->residual_evaluations = residual_evaluations;
  summary->residual_norm = MaxNormOrNaN(residual);
  summary->residual = residual;
}

KinsolNewton::Summary KinsolNewton::Solve(const NonlinearSystem& system, Eigen::VectorXd* y) {
  if (!impl_) throw std::logic_error("KinsolNewton::Solve called on a moved-from object");
  Impl& impl = *impl_;
  CheckSolveArguments(impl.size, system, y);
  Summary summary;
  impl.ResetSolveState(&system);
  if (impl.SettledAtInitialGuess(*y, &summary)) {
    impl.system = nullptr;
    return summary;
  }
  const int flag = impl.RunKinsol(y, &summary);
  // Checked here because KIN_STEP_LT_STPTOL is a positive ("success") flag
  // that also means a stall: only the residual itself decides (KINSOL's own
  // last evaluation when it was at the returned y, bit for bit).
  impl.EvaluateResidual(*y, impl.residual);
  impl.system = nullptr;
  impl.RecordResidual(&summary);
  if ((flag == KIN_SUCCESS || flag == KIN_INITIAL_GUESS_OK || flag == KIN_STEP_LT_STPTOL) &&
      summary.residual_norm <= impl.options.residual_tolerance) {
    // The common case, once per corrector call: no formatting (see above).
    summary.status = Summary::Status::kConverged;
    summary.message = "converged: ||F||_inf <= residual_tolerance";
    return summary;
  }
  if (impl.interrupted) {
    summary.status = Summary::Status::kInterrupted;
    summary.message = kInterruptedMessage;
    return summary;
  }
  DescribeFailure({flag, &impl.options, &impl.last_kinsol_message, impl.nonfinite_residuals, impl.nonfinite_jacobians},
                  &summary);
  return summary;
}

}  // namespace platebif
