// The Ipopt 3.11 adapter. This is the only translation unit that includes Ipopt.
#include <dlfcn.h>

#include <chrono>
#include <cmath>
#include <exception>
#include <limits>
#include <string>

#include <IpIpoptApplication.hpp>
#include <IpSolveStatistics.hpp>
#include <IpTNLP.hpp>

#include "dcol/core/error.hpp"
#include "dcol/linalg/kkt_forecast.hpp"
#include "dcol/nlp/solver.hpp"

namespace dcol::nlp {

const char* to_string(SolveStatus status) {
  switch (status) {
    case SolveStatus::kSolved:
      return "solved";
    case SolveStatus::kSolvedAcceptable:
      return "solved to acceptable level";
    case SolveStatus::kInfeasible:
      return "locally infeasible";
    case SolveStatus::kMaxIterations:
      return "maximum iterations reached";
    case SolveStatus::kMaxTime:
      return "maximum time reached";
    case SolveStatus::kDiverging:
      return "diverging iterates";
    case SolveStatus::kRestorationFailed:
      return "restoration failed";
    case SolveStatus::kStepFailed:
      return "step computation failed";
    case SolveStatus::kTooFewDegreesOfFreedom:
      return "too few degrees of freedom";
    case SolveStatus::kEvaluationError:
      return "evaluation error";
    case SolveStatus::kUserStop:
      return "stopped by callback";
    case SolveStatus::kSolverError:
      return "solver error";
  }
  return "unknown";
}

const char* to_string(LinearSolver solver) {
  return solver == LinearSolver::kLdlt ? "ldlt" : "mumps";
}

LinearSolver linear_solver_from_string(const std::string& name) {
  if (name == "mumps") return LinearSolver::kMumps;
  if (name == "ldlt") return LinearSolver::kLdlt;
  throw InputError("unknown linear solver '" + name + "' (expected mumps or ldlt)");
}

namespace {

using Clock = std::chrono::steady_clock;

// Ipopt's linear-solver loader opens "libpardiso.so" by name. dcol's libdcol_pardiso, installed
// next to libdcol and carrying that soname, is opened here first, so the loader finds it among
// the loaded libraries instead of searching the library path.
void load_ldlt_library() {
  static const std::string failure = [] {
    Dl_info info{};
    if (dladdr(reinterpret_cast<void*>(&load_ldlt_library), &info) == 0 ||
        info.dli_fname == nullptr) {
      return std::string("cannot locate libdcol");
    }
    std::string path = info.dli_fname;
    const std::size_t slash = path.rfind('/');
    path = (slash == std::string::npos ? std::string(".") : path.substr(0, slash)) +
           "/libdcol_pardiso.so";
    if (dlopen(path.c_str(), RTLD_NOW | RTLD_GLOBAL) == nullptr) {
      const char* reason = dlerror();
      return "cannot open " + path + ": " + (reason != nullptr ? reason : "unknown error");
    }
    return std::string();
  }();
  if (!failure.empty()) throw InputError("linear solver 'ldlt' unavailable: " + failure);
}

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// Bridges a dcol::nlp::Problem to Ipopt's TNLP. No exception leaves these methods: failures are
// recorded and reported to Ipopt as evaluation errors, so that Ipopt unwinds normally.
class TnlpAdapter : public Ipopt::TNLP {
 public:
  TnlpAdapter(Problem& problem, const StartPoint& start, const IterationCallback& callback,
              bool use_scaling, SolveResult& result, linalg::KktForecast* forecast)
      : problem_(problem),
        start_(start),
        callback_(callback),
        use_scaling_(use_scaling),
        result_(result),
        forecast_(forecast) {}

  bool get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac_g,
                    Ipopt::Index& nnz_h_lag, IndexStyleEnum& index_style) override {
    n = problem_.num_variables();
    m = problem_.num_constraints();
    nnz_jac_g = static_cast<Ipopt::Index>(problem_.jacobian_pattern().size());
    nnz_h_lag = static_cast<Ipopt::Index>(problem_.hessian_pattern().size());
    index_style = C_STYLE;
    return true;
  }

  bool get_bounds_info(Ipopt::Index n, Ipopt::Number* x_l, Ipopt::Number* x_u, Ipopt::Index m,
                       Ipopt::Number* g_l, Ipopt::Number* g_u) override {
    return guarded([&] {
      Eigen::Map<VectorXd> xl(x_l, n), xu(x_u, n), gl(g_l, m), gu(g_u, m);
      problem_.bounds(xl, xu, gl, gu);
      return true;
    });
  }

  bool get_scaling_parameters(Ipopt::Number& obj_scaling, bool& use_x_scaling, Ipopt::Index n,
                              Ipopt::Number* x_scaling, bool& use_g_scaling, Ipopt::Index m,
                              Ipopt::Number* g_scaling) override {
    use_x_scaling = use_g_scaling = false;
    obj_scaling = 1.0;
    if (!use_scaling_) return true;
    return guarded([&] {
      Eigen::Map<VectorXd> xs(x_scaling, n), gs(g_scaling, m);
      if (problem_.scaling(obj_scaling, xs, gs)) use_x_scaling = use_g_scaling = true;
      return true;
    });
  }

  bool get_starting_point(Ipopt::Index n, bool init_x, Ipopt::Number* x, bool init_z,
                          Ipopt::Number* z_L, Ipopt::Number* z_U, Ipopt::Index m, bool init_lambda,
                          Ipopt::Number* lambda) override {
    if (init_x) std::copy(start_.x.data(), start_.x.data() + n, x);
    if (init_z) {
      if (start_.bound_lower_multipliers.size() != n) return false;
      std::copy_n(start_.bound_lower_multipliers.data(), n, z_L);
      std::copy_n(start_.bound_upper_multipliers.data(), n, z_U);
    }
    if (init_lambda) {
      if (start_.constraint_multipliers.size() != m) return false;
      std::copy_n(start_.constraint_multipliers.data(), m, lambda);
    }
    return true;
  }

  bool eval_f(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Number& obj_value) override {
    return timed([&] { return problem_.objective(x, obj_value); });
  }
  bool eval_grad_f(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Number* grad_f) override {
    return timed([&] { return problem_.gradient(x, grad_f); });
  }
  bool eval_g(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Index, Ipopt::Number* g) override {
    return timed([&] { return problem_.constraints(x, g); });
  }
  bool eval_jac_g(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Index, Ipopt::Index,
                  Ipopt::Index* iRow, Ipopt::Index* jCol, Ipopt::Number* values) override {
    if (values == nullptr) {
      copy_pattern(problem_.jacobian_pattern(), iRow, jCol);
      return true;
    }
    return timed([&] { return problem_.jacobian(x, values); });
  }
  bool eval_h(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Number obj_factor, Ipopt::Index,
              const Ipopt::Number* lambda, bool, Ipopt::Index, Ipopt::Index* iRow,
              Ipopt::Index* jCol, Ipopt::Number* values) override {
    if (values == nullptr) {
      copy_pattern(problem_.hessian_pattern(), iRow, jCol);
      return true;
    }
    return timed([&] { return problem_.hessian(x, obj_factor, lambda, values); });
  }

  bool intermediate_callback(Ipopt::AlgorithmMode mode, Ipopt::Index iter, Ipopt::Number obj_value,
                             Ipopt::Number inf_pr, Ipopt::Number inf_du, Ipopt::Number mu,
                             Ipopt::Number d_norm, Ipopt::Number regularization_size, Ipopt::Number,
                             Ipopt::Number, Ipopt::Index, const Ipopt::IpoptData*,
                             Ipopt::IpoptCalculatedQuantities*) override {
    result_.primal_infeasibility = inf_pr;
    result_.dual_infeasibility = inf_du;
    // The restoration phase solves other systems, with a perturbation state of their own.
    if (forecast_ != nullptr && mode == Ipopt::RegularMode) {
      ++forecast_->iteration;
      forecast_->last_iteration_shift = regularization_size;
    }
    if (!callback_) return true;
    return guarded([&] {
      IterationInfo info;
      info.iteration = iter;
      info.objective = obj_value;
      info.primal_infeasibility = inf_pr;
      info.dual_infeasibility = inf_du;
      info.mu = mu;
      info.step_norm = d_norm;
      info.restoration = mode == Ipopt::RestorationPhaseMode;
      const bool go_on = callback_(info);
      if (!go_on) user_stopped_ = true;
      return go_on;
    });
  }

  void finalize_solution(Ipopt::SolverReturn, Ipopt::Index n, const Ipopt::Number* x,
                         const Ipopt::Number* z_L, const Ipopt::Number* z_U, Ipopt::Index m,
                         const Ipopt::Number* g, const Ipopt::Number* lambda,
                         Ipopt::Number obj_value, const Ipopt::IpoptData*,
                         Ipopt::IpoptCalculatedQuantities*) override {
    result_.objective = obj_value;
    result_.solution.x = Eigen::Map<const VectorXd>(x, n);
    result_.solution.bound_lower_multipliers = Eigen::Map<const VectorXd>(z_L, n);
    result_.solution.bound_upper_multipliers = Eigen::Map<const VectorXd>(z_U, n);
    result_.solution.constraint_multipliers = Eigen::Map<const VectorXd>(lambda, m);
    result_.constraints = Eigen::Map<const VectorXd>(g, m);
  }

  double evaluation_seconds() const { return evaluation_seconds_; }
  const std::string& failure() const { return failure_; }
  bool exception_caught() const { return exception_caught_; }
  bool evaluation_failed() const { return evaluation_failed_; }
  bool user_stopped() const { return user_stopped_; }

 private:
  static void copy_pattern(const SparsityPattern& pattern, Ipopt::Index* rows, Ipopt::Index* cols) {
    for (std::size_t k = 0; k < pattern.size(); ++k) {
      rows[k] = pattern[k].row;
      cols[k] = pattern[k].col;
    }
  }

  template <class F>
  bool guarded(F&& f) {
    try {
      return f();
    } catch (const std::exception& e) {
      failure_ = e.what();
    } catch (...) {
      failure_ = "unknown exception";
    }
    exception_caught_ = true;
    return false;
  }

  template <class F>
  bool timed(F&& f) {
    const auto start = Clock::now();
    const bool ok = guarded(f);
    evaluation_seconds_ += seconds_since(start);
    if (!ok && !exception_caught_) {
      evaluation_failed_ = true;
      failure_ = problem_.last_error();
    }
    return ok;
  }

  Problem& problem_;
  const StartPoint& start_;
  const IterationCallback& callback_;
  bool use_scaling_;
  SolveResult& result_;
  linalg::KktForecast* forecast_;
  double evaluation_seconds_ = 0.0;
  std::string failure_;
  bool exception_caught_ = false;
  bool evaluation_failed_ = false;
  bool user_stopped_ = false;
};

SolveStatus map_status(Ipopt::ApplicationReturnStatus status) {
  switch (status) {
    case Ipopt::Solve_Succeeded:
      return SolveStatus::kSolved;
    case Ipopt::Solved_To_Acceptable_Level:
    case Ipopt::Feasible_Point_Found:
      return SolveStatus::kSolvedAcceptable;
    case Ipopt::Infeasible_Problem_Detected:
      return SolveStatus::kInfeasible;
    case Ipopt::Search_Direction_Becomes_Too_Small:
    case Ipopt::Error_In_Step_Computation:
      return SolveStatus::kStepFailed;
    case Ipopt::Diverging_Iterates:
      return SolveStatus::kDiverging;
    case Ipopt::User_Requested_Stop:
      return SolveStatus::kUserStop;
    case Ipopt::Maximum_Iterations_Exceeded:
      return SolveStatus::kMaxIterations;
    case Ipopt::Restoration_Failed:
      return SolveStatus::kRestorationFailed;
    case Ipopt::Maximum_CpuTime_Exceeded:
      return SolveStatus::kMaxTime;
    case Ipopt::Not_Enough_Degrees_Of_Freedom:
      return SolveStatus::kTooFewDegreesOfFreedom;
    case Ipopt::Invalid_Number_Detected:
      return SolveStatus::kEvaluationError;
    default:
      return SolveStatus::kSolverError;
  }
}

class OptionSetter {
 public:
  explicit OptionSetter(Ipopt::OptionsList& list) : list_(list) {}
  // An integer may also be meant for a real-valued option ("resto_penalty_parameter: 100").
  void operator()(const std::string& name, int value) const {
    check(list_.SetIntegerValue(name, value) || list_.SetNumericValue(name, value), name,
          std::to_string(value));
  }
  void operator()(const std::string& name, double value) const {
    check(list_.SetNumericValue(name, value), name, std::to_string(value));
  }
  void operator()(const std::string& name, const std::string& value) const {
    check(list_.SetStringValue(name, value), name, value);
  }
  void operator()(const std::string& name, const char* value) const {
    (*this)(name, std::string(value));
  }

 private:
  static void check(bool ok, const std::string& name, const std::string& value) {
    if (!ok) {
      throw InputError("Ipopt rejected option '" + name + "' = '" + value +
                       "' (unknown name, wrong type, or value out of range)");
    }
  }
  Ipopt::OptionsList& list_;
};

// The options of every solve: dcol's defaults, then the warm-start ones, then the user's. No
// console journal: the library never prints; progress goes through the callback.
Ipopt::SmartPtr<Ipopt::IpoptApplication> configured_application(const SolverOptions& options,
                                                                bool warm) {
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = new Ipopt::IpoptApplication(false);
  const OptionSetter set(*app->Options());
  set("print_level", 0);
  set("sb", "yes");
  if (options.linear_solver == LinearSolver::kLdlt) {
    load_ldlt_library();
    set("linear_solver", "pardiso");
  } else {
    set("linear_solver", "mumps");
  }
  set("tol", options.tolerance);
  set("constr_viol_tol", options.constraint_tolerance);
  set("max_iter", options.max_iterations);
  set("max_cpu_time", options.max_cpu_seconds);
  set("hessian_approximation", options.exact_hessian ? "exact" : "limited-memory");
  set("nlp_scaling_method", options.user_scaling ? "user-scaling" : "gradient-based");
  if (warm) {
    set("warm_start_init_point", "yes");
    set("warm_start_bound_push", 1e-9);
    set("warm_start_bound_frac", 1e-9);
    set("warm_start_slack_bound_push", 1e-9);
    set("warm_start_slack_bound_frac", 1e-9);
    set("warm_start_mult_bound_push", 1e-9);
    set("mu_init", 1e-6);
  }
  for (const auto& [name, value] : options.ipopt) {
    std::visit([&, &name = name](const auto& v) { set(name, v); }, value);
  }
  if (app->Initialize("") != Ipopt::Solve_Succeeded) {
    throw InputError("Ipopt failed to initialise with the given options");
  }
  return app;
}

// The layout of Ipopt's augmented systems for `problem`: variables with equal bounds become
// parameters (fixed_variable_treatment make_parameter, the default), and each inequality gets a
// slack; rows are ordered variables, slacks, equalities, inequalities, and the inertia
// correction shifts the first two groups. Under another treatment the systems are laid out
// otherwise: no forecast (system_size 0).
linalg::KktForecast kkt_forecast(Problem& problem, const Ipopt::OptionsList& options) {
  linalg::KktForecast forecast;
  std::string treatment;
  options.GetStringValue("fixed_variable_treatment", treatment, "");
  if (treatment != "make_parameter") return forecast;
  const int n = problem.num_variables(), m = problem.num_constraints();
  VectorXd xl(n), xu(n), gl(m), gu(m);
  problem.bounds(xl, xu, gl, gu);
  const int free_variables = static_cast<int>((xl.array() != xu.array()).count());
  const int inequalities = static_cast<int>((gl.array() != gu.array()).count());
  forecast.shifted_rows = free_variables + inequalities;
  forecast.system_size = forecast.shifted_rows + m;
  options.GetNumericValue("perturb_dec_fact", forecast.decrease, "");
  options.GetNumericValue("min_hessian_perturbation", forecast.min_shift, "");
  forecast.pool = problem.thread_pool();
  return forecast;
}

}  // namespace

IpoptSolver::IpoptSolver(SolverOptions options) : options_(std::move(options)) {}

void IpoptSolver::check_options(bool warm) const {
  configured_application(options_, warm);
}

SolveResult IpoptSolver::solve(Problem& problem, const StartPoint& start) const {
  const int n = problem.num_variables();
  if (start.x.size() != n) {
    throw InputError("start point has " + std::to_string(start.x.size()) +
                     " values; the problem has " + std::to_string(n) + " variables");
  }
  const bool warm = start.has_multipliers();
  if (warm &&
      (start.bound_lower_multipliers.size() != n || start.bound_upper_multipliers.size() != n ||
       start.constraint_multipliers.size() != problem.num_constraints())) {
    throw InputError("warm-start multipliers do not match the problem's size");
  }

  const Ipopt::SmartPtr<Ipopt::IpoptApplication> app = configured_application(options_, warm);

  SolveResult result;
  linalg::KktForecast forecast;
  if (options_.factorise_ahead && options_.linear_solver == LinearSolver::kLdlt) {
    forecast = kkt_forecast(problem, *app->Options());
  }
  linalg::KktForecast* posted = forecast.system_size > 0 ? &forecast : nullptr;
  Ipopt::SmartPtr<TnlpAdapter> tnlp =
      new TnlpAdapter(problem, start, callback_, options_.user_scaling, result, posted);
  const auto t0 = Clock::now();
  Ipopt::ApplicationReturnStatus status;
  {
    const linalg::KktForecastScope scope(posted);
    status = app->OptimizeTNLP(tnlp);
  }
  result.kkt_forecast = forecast.counts;
  result.wall_seconds = seconds_since(t0);
  result.evaluation_seconds = tnlp->evaluation_seconds();
  result.solver_seconds = result.wall_seconds - result.evaluation_seconds;
  result.status = map_status(status);
  if (Ipopt::IsValid(app->Statistics())) {
    result.iterations = app->Statistics()->IterationCount();
  }
  if (tnlp->exception_caught()) {
    result.status = SolveStatus::kSolverError;
    result.message = "a callback failed: " + tnlp->failure();
  } else if (tnlp->evaluation_failed() && !succeeded(result.status)) {
    result.status = SolveStatus::kEvaluationError;
    result.message = tnlp->failure();
  } else if (tnlp->user_stopped()) {
    result.status = SolveStatus::kUserStop;
    result.message = "stopped by the iteration callback";
  } else {
    result.message = to_string(result.status);
  }
  if (result.solution.x.size() != n) result.solution.x = start.x;
  return result;
}

}  // namespace dcol::nlp
