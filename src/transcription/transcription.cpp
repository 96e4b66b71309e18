// The transcription: layout, patterns and evaluation of the collocation NLP.
//
// Every function evaluation is an Instance: a VectorFunction evaluated at an input z that is an
// affine map of the NLP variables (z_a = c_a + sum coef * v[var]). Derivatives are scattered
// through that map. Compressed Hermite-Simpson midpoints are the exception: their state is the
// Hermite cubic's midpoint value, a nonlinear function of the two nodes, and their derivatives go
// through a dense local chain rule over the interval's variables.
//
// Jacobian and Hessian values are accumulated through a Scatter whose sequence of add() calls is
// recorded once (giving the pattern and each call's destination) and replayed on every
// evaluation: the code that defines the values also defines the pattern.
#include "dcol/transcription/transcription.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <sstream>

#include "../internal/general_format.hpp"
#include "dcol/core/error.hpp"
#include "dcol/core/thread_pool.hpp"

namespace dcol::transcription {

namespace {

struct MapEntry {
  int var;
  double coef;
};

// Records (row, col) of every add() once, then replays additions into a value array.
class Scatter {
 public:
  void start_recording() {
    recording_ = true;
    recorded_.clear();
  }
  void finish_recording() {
    recording_ = false;
    pattern_ = recorded_;
    std::sort(pattern_.begin(), pattern_.end());
    pattern_.erase(std::unique(pattern_.begin(), pattern_.end()), pattern_.end());
    destination_.resize(recorded_.size());
    for (std::size_t k = 0; k < recorded_.size(); ++k) {
      destination_[k] = static_cast<int>(
          std::lower_bound(pattern_.begin(), pattern_.end(), recorded_[k]) - pattern_.begin());
    }
    recorded_.clear();
    recorded_.shrink_to_fit();
  }
  void start(double* values) {
    values_ = values;
    cursor_ = 0;
    std::fill(values, values + pattern_.size(), 0.0);
  }
  void add(int row, int col, double value) {
    if (recording_) {
      recorded_.push_back({row, col});
    } else {
      values_[destination_[cursor_++]] += value;
    }
  }
  // Adds value to the lower-triangle entry (max(i, j), min(i, j)).
  void add_lower(int i, int j, double value) {
    if (i >= j) {
      add(i, j, value);
    } else {
      add(j, i, value);
    }
  }
  // value * (e_i e_j^T + e_j e_i^T), lower triangle.
  void add_symmetric_pair(int i, int j, double value) {
    add_lower(i, j, i == j ? 2.0 * value : value);
  }
  bool recording() const { return recording_; }
  std::size_t calls() const { return destination_.size(); }
  std::size_t replayed() const { return cursor_; }
  const SparsityPattern& pattern() const { return pattern_; }

 private:
  bool recording_ = false;
  SparsityPattern recorded_;
  SparsityPattern pattern_;
  std::vector<int> destination_;
  double* values_ = nullptr;
  std::size_t cursor_ = 0;
};

std::string format_time(double t) {
  std::ostringstream s;
  s.precision(6);
  s << t;
  return s.str();
}

double clamp_into(double v, double lo, double hi) {
  return std::min(std::max(v, lo), hi);
}

// A representative value inside [lo, hi]: the midpoint when finite, else the finite end, else 0
// (clamped), preferring `preferred` when it is inside.
double inside(double lo, double hi, double preferred) {
  if (preferred >= lo && preferred <= hi) return preferred;
  if (std::isfinite(lo) && std::isfinite(hi)) return 0.5 * (lo + hi);
  if (std::isfinite(lo)) return lo;
  if (std::isfinite(hi)) return hi;
  return 0.0;
}

// Betts' rules bring quantities to unit size; those already within a factor kScaleBand of it are
// left alone (scaling them only perturbs Ipopt's path: measured 13 -> 121 iterations on the
// brachistochrone at 1000 intervals), the others are brought to the band's edge. Continuous in
// the typical size.
constexpr double kScaleBand = 10.0;
double scale_for(double typical) {
  if (!(typical > 0.0) || !std::isfinite(typical)) return 1.0;
  if (typical > kScaleBand) return kScaleBand / typical;
  if (typical < 1.0 / kScaleBand) return 1.0 / (kScaleBand * typical);
  return 1.0;
}

double typical_from_bounds(double lo, double hi) {
  double typical = 0.0;
  if (std::isfinite(lo)) typical = std::max(typical, std::abs(lo));
  if (std::isfinite(hi)) typical = std::max(typical, std::abs(hi));
  return typical;
}

}  // namespace

class Transcription::Impl {
 public:
  Impl(const ocp::Problem& problem, std::vector<PhaseGrid> grids);

  ocp::Problem problem;
  Layout layout;

  bool objective(const double* v, double& f);
  bool gradient(const double* v, double* grad);
  bool constraints(const double* v, double* g);
  bool jacobian(const double* v, double* values);
  bool hessian(const double* v, double sigma, const double* lambda, double* values);
  VectorXd initial_point() const;
  void bounds(Eigen::Ref<VectorXd> xl, Eigen::Ref<VectorXd> xu, Eigen::Ref<VectorXd> gl,
              Eigen::Ref<VectorXd> gu) const;
  std::string describe_row(int row) const;
  std::string describe_variable(int var) const;

  Scatter jac_scatter;
  Scatter hess_scatter;
  std::string last_error;
  double objective_scale = 1.0;
  VectorXd x_scale, g_scale;
  VectorXd x_lower, x_upper, g_lower, g_upper;

  struct FunctionSlot {
    ad::VectorFunction fn;
    mutable std::vector<ad::VectorFunction::Workspace> ws;  // one per evaluation thread
  };
  std::vector<FunctionSlot> functions;

  void set_threads(int threads);
  int threads() const { return pool_ ? pool_->size() : 1; }
  ThreadPool* pool() { return pool_.get(); }

 private:
  struct Instance {
    int function = -1;
    int z = 0;      // offset into z_, z_const_
    int out = 0;    // offset into out_
    int jac = 0;    // offset into jac_
    int hess = 0;   // offset into hess_store_
    int map = 0;    // offset into map_ptr_ (num_inputs + 1 entries)
    int memo = -1;  // offset into memo_ when the function keeps one (VectorFunction::memo_size)
    std::string where;
    const ad::VectorFunction& fn(const Impl& impl) const { return impl.functions[function].fn; }
  };

  // A place where point functions are evaluated: a node, a separated midpoint, or a compressed
  // midpoint (whose z is computed, not mapped).
  struct Point {
    int phase = 0;
    double tau = 0.0;
    int x_var = -1;  // first state variable; -1 for compressed midpoints
    int dynamics = -1;
    int lagrange = -1;
    double quadrature = 0.0;  // Lagrange weight in normalised time (times T = tf - t0)
    int path_first = -1;      // first of its path constraint instances (consecutive)
    int path_count = 0;
    int path_row = -1;
    int compressed = -1;  // index into compressed_ when this is a compressed midpoint
    int interval = 0;
  };

  // nx rows: sum_j lin_coef_j x(lin_point_j) - T dtau sum_q dyn_coef_q f(dyn_point_q).
  struct Defect {
    int phase = 0;
    int row = 0;
    double dtau = 0.0;
    int num_linear = 0;
    int lin_point[3] = {0, 0, 0};
    double lin_coef[3] = {0, 0, 0};
    int num_dyn = 0;
    int dyn_point[3] = {0, 0, 0};
    double dyn_coef[3] = {0, 0, 0};
  };

  // The dense local chain rule of a compressed midpoint over the interval's variables
  // l = [x_a, u_a, x_b, u_b, p, t0, tf].
  struct Compressed {
    int point = 0;
    int node_a = 0, node_b = 0;  // point indices
    int defect = 0;
    std::vector<int> local_var;                  // NLP variable of each local column, -1 when fixed
    MatrixXd jm;                                 // dz_c / dl (inputs x L)
    std::vector<std::pair<int, int>> jac_pairs;  // (f row, local column) structurally nonzero
    std::vector<std::pair<int, int>> hess_pairs;  // (a, b), a >= b, local
  };

  struct Link {
    int instance = -1;
    int row = 0;
  };

  void build_layout(const std::vector<PhaseGrid>& grids);
  int add_function(const ad::VectorFunction& fn);
  int add_instance(const ad::VectorFunction& fn, const std::vector<std::vector<MapEntry>>& map,
                   const std::vector<double>& constant, std::string where);
  std::vector<std::vector<MapEntry>> point_map(int phase, int x_var, int u_var, double tau,
                                               std::vector<double>& constant) const;
  std::vector<std::vector<MapEntry>> boundary_map(int phase, std::vector<double>& constant) const;
  void build_points();
  void build_boundaries();
  void build_compressed_patterns();
  void record_patterns();
  void compute_bounds();
  void compute_scaling();

  bool set_point(const double* v);
  bool ensure_values(const double* v);
  bool ensure_jacobians(const double* v);
  void gather(const Instance& inst, const double* v);
  void compressed_input(const Compressed& c, const double* v);
  void compressed_jm(Compressed& c, const double* v);
  bool check_values(const Instance& inst);
  bool check_jacobian(const Instance& inst);
  bool check_hessian(const Instance& inst, const double* h);
  double duration(int phase, const double* v) const;
  void scatter_jacobian(const Instance& inst, int row, double scale);
  void scatter_hessian(const Instance& inst, const double* h);
  void scatter_cross(int phase, const Instance& inst, const double* y);
  void add_duration_derivative(int phase, int row, double d_dT);
  void add_gradient(const Instance& inst, double scale, double* grad) const;
  void eval_hessian_into(const Instance& inst, const double* weights);
  // Runs fn(point, thread) for every point whose inputs are mapped from the NLP vector (all but
  // compressed midpoints), in the pool's threads when there is one.
  template <class Fn>
  void for_mapped_points(Fn&& fn);
  // The point's mapped instances in their fixed order: dynamics, Lagrange integrand, paths.
  template <class Fn>
  static void for_point_instances(const Point& pt, Fn&& fn) {
    if (pt.dynamics >= 0) fn(pt.dynamics);
    if (pt.lagrange >= 0) fn(pt.lagrange);
    for (int c = 0; c < pt.path_count; ++c) fn(pt.path_first + c);
  }
  // Checks the mapped points' instances in that order after a (parallel) evaluation, so that the
  // first failure is the one reported, as in serial.
  bool check_mapped_points(bool (Impl::*check)(const Instance&)) {
    for (int p : mapped_points_) {
      bool ok = true;
      for_point_instances(points_[p], [&](int i) { ok = ok && (this->*check)(instances_[i]); });
      if (!ok) return false;
    }
    return true;
  }
  // One workspace per function and thread, reused by every point that thread evaluates, so
  // that it stays in the core's cache. (A workspace per point would let a point's Hessian reuse
  // its Jacobian's tangents, but the shuttle's 47 points then keep 6.3 MB of tangents between the
  // two passes: on a 2-core VM with a shared L3 that made an iteration's derivatives 3.6 times
  // slower.)
  ad::VectorFunction::Workspace& workspace(const Instance& inst, int thread) const {
    return functions[inst.function].ws[thread];
  }

  std::vector<Instance> instances_;
  std::vector<Point> points_;
  std::vector<std::vector<int>> phase_points_;  // per phase: point indices (nodes first)
  std::vector<Defect> defects_;
  std::vector<Compressed> compressed_;
  std::vector<int> boundary_instances_;  // per phase: first boundary instance, consecutive
  std::vector<int> boundary_counts_;
  std::vector<int> mayer_;  // per phase: instance or -1
  std::vector<Link> links_;

  std::vector<double> z_, z_const_, out_, jac_;
  std::vector<int> map_ptr_;
  std::vector<MapEntry> map_entries_;
  std::vector<double> hess_buffer_;
  std::vector<double> hess_store_;  // mapped points' Hessians, offset = hess
  // Per instance, what its Jacobian leaves for its Hessian at the same point (compiled tapes).
  std::vector<double> memo_;
  double* memo(const Instance& inst) { return inst.memo >= 0 ? memo_.data() + inst.memo : nullptr; }
  std::vector<double> weights_;         // per instance output weights, offset = out
  std::vector<double> scaled_weights_;  // the same times the phase duration, for mapped points
  std::vector<int> mapped_points_;
  std::unique_ptr<ThreadPool> pool_;
  std::vector<double> cross_;  // z-space scratch
  VectorXd local_grad_, local_y_;
  MatrixXd local_h_, local_hjm_, local_jf_, local_jd_;

  VectorXd cached_x_;
  bool values_valid_ = false;
  bool jacobians_valid_ = false;
  int max_inputs_ = 0;
};

// ---------------------------------------------------------------------------------------------
// Construction

Transcription::Impl::Impl(const ocp::Problem& p, std::vector<PhaseGrid> grids) : problem(p) {
  problem.validate();
  if (static_cast<int>(grids.size()) != problem.num_phases()) {
    throw InputError("got " + std::to_string(grids.size()) + " grids for " +
                     std::to_string(problem.num_phases()) + " phases");
  }
  build_layout(grids);
  build_points();
  build_boundaries();
  compute_bounds();
  z_.assign(z_const_.size(), 0.0);
  weights_.assign(out_.size(), 0.0);
  scaled_weights_.assign(out_.size(), 0.0);
  for (int p = 0; p < static_cast<int>(points_.size()); ++p) {
    if (points_[p].compressed < 0) mapped_points_.push_back(p);
  }
  cross_.assign(max_inputs_, 0.0);
  cached_x_ = VectorXd::Constant(layout.num_variables, std::nan(""));
  build_compressed_patterns();
  record_patterns();
  compute_scaling();
}

void Transcription::Impl::build_layout(const std::vector<PhaseGrid>& grids) {
  int var = 0;
  int row = 0;
  layout.phases.resize(problem.num_phases());
  for (int ph = 0; ph < problem.num_phases(); ++ph) {
    const ocp::Phase& phase = problem.phase(ph);
    PhaseLayout& pl = layout.phases[ph];
    pl.scheme = grids[ph].scheme;
    pl.mesh = grids[ph].mesh;
    pl.num_states = phase.num_states();
    pl.num_controls = phase.num_controls();
    const int n = pl.mesh.intervals();
    const int stride = pl.num_states + pl.num_controls;
    if (phase.initial_time().fixed()) {
      pl.t0_fixed = phase.initial_time().lower;
    } else {
      pl.t0 = var++;
    }
    if (phase.final_time().fixed()) {
      pl.tf_fixed = phase.final_time().lower;
    } else {
      pl.tf = var++;
    }
    const bool separated = pl.scheme == Scheme::kHermiteSimpsonSeparated;
    for (int k = 0; k <= n; ++k) {
      pl.node.push_back(var);
      var += stride;
      if (separated && k < n) {
        pl.midpoint.push_back(var);
        var += stride;
      }
    }
    pl.defect_row = row;
    pl.defect_rows_per_interval = (separated ? 2 : 1) * pl.num_states;
    row += n * pl.defect_rows_per_interval;
    pl.path_row = row;
    for (const auto& c : phase.path_constraints()) {
      pl.path_rows_per_point += static_cast<int>(c.lower.size());
    }
    row += pl.path_rows_per_point * (n + 1 + (separated ? n : 0));
    pl.boundary_row = row;
    for (const auto& c : phase.boundary_constraints()) {
      pl.boundary_rows += static_cast<int>(c.lower.size());
    }
    row += pl.boundary_rows;
    if (pl.t0 >= 0 && pl.tf >= 0) pl.duration_row = row++;
  }
  layout.parameter = var;
  layout.num_parameters = problem.num_parameters();
  var += layout.num_parameters;
  layout.linkage_row = row;
  for (const auto& l : problem.linkages()) {
    layout.linkage_rows += static_cast<int>(l.constraint.lower.size());
  }
  row += layout.linkage_rows;
  layout.num_variables = var;
  layout.num_constraints = row;
}

int Transcription::Impl::add_function(const ad::VectorFunction& fn) {
  functions.push_back({fn, {}});
  functions.back().ws.push_back(fn.make_workspace());
  max_inputs_ = std::max(max_inputs_, fn.num_inputs());
  hess_buffer_.resize(std::max(hess_buffer_.size(), fn.hessian_pattern().size()));
  return static_cast<int>(functions.size()) - 1;
}

int Transcription::Impl::add_instance(const ad::VectorFunction& fn,
                                      const std::vector<std::vector<MapEntry>>& map,
                                      const std::vector<double>& constant, std::string where) {
  int function = -1;
  for (int i = 0; i < static_cast<int>(functions.size()); ++i) {
    if (functions[i].fn.same_as(fn)) function = i;
  }
  if (function < 0) function = add_function(fn);
  Instance inst;
  inst.function = function;
  inst.z = static_cast<int>(z_const_.size());
  inst.out = static_cast<int>(out_.size());
  inst.jac = static_cast<int>(jac_.size());
  inst.hess = static_cast<int>(hess_store_.size());
  inst.map = static_cast<int>(map_ptr_.size());
  inst.where = std::move(where);
  z_const_.insert(z_const_.end(), constant.begin(), constant.end());
  out_.resize(out_.size() + fn.num_outputs(), 0.0);
  jac_.resize(jac_.size() + fn.jacobian_pattern().size(), 0.0);
  hess_store_.resize(hess_store_.size() + fn.hessian_pattern().size(), 0.0);
  if (fn.memo_size() > 0) {
    inst.memo = static_cast<int>(memo_.size());
    memo_.resize(memo_.size() + fn.memo_size(), 0.0);
  }
  for (const auto& entries : map) {
    map_ptr_.push_back(static_cast<int>(map_entries_.size()));
    map_entries_.insert(map_entries_.end(), entries.begin(), entries.end());
  }
  map_ptr_.push_back(static_cast<int>(map_entries_.size()));
  instances_.push_back(std::move(inst));
  return static_cast<int>(instances_.size()) - 1;
}

// z = [x, u, p, t] with t = t0 + tau (tf - t0).
std::vector<std::vector<MapEntry>> Transcription::Impl::point_map(
    int phase, int x_var, int u_var, double tau, std::vector<double>& constant) const {
  const PhaseLayout& pl = layout.phases[phase];
  const int nx = pl.num_states, nu = pl.num_controls, np = layout.num_parameters;
  std::vector<std::vector<MapEntry>> map(nx + nu + np + 1);
  constant.assign(nx + nu + np + 1, 0.0);
  for (int i = 0; i < nx; ++i) map[i] = {{x_var + i, 1.0}};
  for (int i = 0; i < nu; ++i) map[nx + i] = {{u_var + i, 1.0}};
  for (int i = 0; i < np; ++i) map[nx + nu + i] = {{layout.parameter + i, 1.0}};
  auto& t = map[nx + nu + np];
  if (pl.t0 >= 0) {
    t.push_back({pl.t0, 1.0 - tau});
  } else {
    constant[nx + nu + np] += (1.0 - tau) * pl.t0_fixed;
  }
  if (pl.tf >= 0) {
    t.push_back({pl.tf, tau});
  } else {
    constant[nx + nu + np] += tau * pl.tf_fixed;
  }
  return map;
}

// z = [t0, x(t0), tf, x(tf), p].
std::vector<std::vector<MapEntry>> Transcription::Impl::boundary_map(
    int phase, std::vector<double>& constant) const {
  const PhaseLayout& pl = layout.phases[phase];
  const int nx = pl.num_states, np = layout.num_parameters;
  std::vector<std::vector<MapEntry>> map(2 * nx + np + 2);
  constant.assign(2 * nx + np + 2, 0.0);
  if (pl.t0 >= 0) {
    map[0] = {{pl.t0, 1.0}};
  } else {
    constant[0] = pl.t0_fixed;
  }
  for (int i = 0; i < nx; ++i) map[1 + i] = {{pl.node.front() + i, 1.0}};
  if (pl.tf >= 0) {
    map[1 + nx] = {{pl.tf, 1.0}};
  } else {
    constant[1 + nx] = pl.tf_fixed;
  }
  for (int i = 0; i < nx; ++i) map[2 + nx + i] = {{pl.node.back() + i, 1.0}};
  for (int i = 0; i < np; ++i) map[2 + 2 * nx + i] = {{layout.parameter + i, 1.0}};
  return map;
}

void Transcription::Impl::build_points() {
  phase_points_.resize(problem.num_phases());
  for (int ph = 0; ph < problem.num_phases(); ++ph) {
    const ocp::Phase& phase = problem.phase(ph);
    const PhaseLayout& pl = layout.phases[ph];
    const Mesh& mesh = pl.mesh;
    const int n = mesh.intervals();
    const int nx = pl.num_states;
    const std::string pname = "phase '" + phase.name() + "'";

    auto make_point = [&](double tau, int x_var, int interval, const std::string& where,
                          double quadrature, int path_row) {
      Point pt;
      pt.phase = ph;
      pt.tau = tau;
      pt.x_var = x_var;
      pt.interval = interval;
      pt.quadrature = quadrature;
      std::vector<double> constant;
      const auto map = point_map(ph, x_var, x_var + nx, tau, constant);
      pt.dynamics = add_instance(phase.dynamics(), map, constant, where);
      if (phase.lagrange().valid())
        pt.lagrange = add_instance(phase.lagrange(), map, constant, where);
      pt.path_row = path_row;
      for (const auto& c : phase.path_constraints()) {
        const int inst = add_instance(c.function, map, constant, where);
        if (pt.path_first < 0) pt.path_first = inst;
        ++pt.path_count;
      }
      points_.push_back(pt);
      phase_points_[ph].push_back(static_cast<int>(points_.size()) - 1);
      return static_cast<int>(points_.size()) - 1;
    };

    // Quadrature weights of the Lagrange term in normalised time.
    std::vector<double> node_weight(n + 1, 0.0);
    const bool hs = has_midpoints(pl.scheme);
    for (int k = 0; k < n; ++k) {
      const double w = hs ? mesh.width(k) / 6.0 : mesh.width(k) / 2.0;
      node_weight[k] += w;
      node_weight[k + 1] += w;
    }
    std::vector<int> node_point(n + 1);
    for (int k = 0; k <= n; ++k) {
      node_point[k] = make_point(mesh.node(k), pl.node[k], std::min(k, n - 1),
                                 pname + ", node " + std::to_string(k), node_weight[k],
                                 pl.path_row + k * pl.path_rows_per_point);
    }
    std::vector<int> mid_point(n, -1);
    if (pl.scheme == Scheme::kHermiteSimpsonSeparated) {
      for (int k = 0; k < n; ++k) {
        mid_point[k] = make_point(mesh.midpoint(k), pl.midpoint[k], k,
                                  pname + ", midpoint of interval " + std::to_string(k),
                                  4.0 * mesh.width(k) / 6.0,
                                  pl.path_row + (n + 1 + k) * pl.path_rows_per_point);
      }
    } else if (pl.scheme == Scheme::kHermiteSimpsonCompressed) {
      for (int k = 0; k < n; ++k) {
        // The compressed midpoint: z is computed; path constraints are not enforced there.
        Point pt;
        pt.phase = ph;
        pt.tau = mesh.midpoint(k);
        pt.interval = k;
        pt.quadrature = 4.0 * mesh.width(k) / 6.0;
        const std::string where = pname + ", midpoint of interval " + std::to_string(k);
        std::vector<double> constant(phase.point_inputs(), 0.0);
        std::vector<std::vector<MapEntry>> no_map(phase.point_inputs());
        pt.dynamics = add_instance(phase.dynamics(), no_map, constant, where);
        if (phase.lagrange().valid()) {
          pt.lagrange = add_instance(phase.lagrange(), no_map, constant, where);
        }
        Compressed c;
        c.point = static_cast<int>(points_.size());
        c.node_a = node_point[k];
        c.node_b = node_point[k + 1];
        pt.compressed = static_cast<int>(compressed_.size());
        compressed_.push_back(std::move(c));
        points_.push_back(pt);
        phase_points_[ph].push_back(static_cast<int>(points_.size()) - 1);
        mid_point[k] = static_cast<int>(points_.size()) - 1;
      }
    }

    for (int k = 0; k < n; ++k) {
      const double dtau = mesh.width(k);
      const int row = pl.defect_row + k * pl.defect_rows_per_interval;
      Defect d;
      d.phase = ph;
      d.dtau = dtau;
      d.row = row;
      d.num_linear = 2;
      d.lin_point[0] = node_point[k + 1];
      d.lin_coef[0] = 1.0;
      d.lin_point[1] = node_point[k];
      d.lin_coef[1] = -1.0;
      if (pl.scheme == Scheme::kTrapezoidal) {
        d.num_dyn = 2;
        d.dyn_point[0] = node_point[k];
        d.dyn_coef[0] = 0.5;
        d.dyn_point[1] = node_point[k + 1];
        d.dyn_coef[1] = 0.5;
        defects_.push_back(d);
        continue;
      }
      d.num_dyn = 3;
      d.dyn_point[0] = node_point[k];
      d.dyn_coef[0] = 1.0 / 6.0;
      d.dyn_point[1] = mid_point[k];
      d.dyn_coef[1] = 4.0 / 6.0;
      d.dyn_point[2] = node_point[k + 1];
      d.dyn_coef[2] = 1.0 / 6.0;
      if (pl.scheme == Scheme::kHermiteSimpsonCompressed) {
        compressed_[points_[mid_point[k]].compressed].defect = static_cast<int>(defects_.size());
      }
      defects_.push_back(d);
      if (pl.scheme == Scheme::kHermiteSimpsonSeparated) {
        Defect m;
        m.phase = ph;
        m.dtau = dtau;
        m.row = row + nx;
        m.num_linear = 3;
        m.lin_point[0] = mid_point[k];
        m.lin_coef[0] = 1.0;
        m.lin_point[1] = node_point[k];
        m.lin_coef[1] = -0.5;
        m.lin_point[2] = node_point[k + 1];
        m.lin_coef[2] = -0.5;
        m.num_dyn = 2;
        m.dyn_point[0] = node_point[k];
        m.dyn_coef[0] = 1.0 / 8.0;
        m.dyn_point[1] = node_point[k + 1];
        m.dyn_coef[1] = -1.0 / 8.0;
        defects_.push_back(m);
      }
    }
  }
}

void Transcription::Impl::build_boundaries() {
  for (int ph = 0; ph < problem.num_phases(); ++ph) {
    const ocp::Phase& phase = problem.phase(ph);
    std::vector<double> constant;
    const auto map = boundary_map(ph, constant);
    const std::string where = "phase '" + phase.name() + "', boundary";
    boundary_instances_.push_back(static_cast<int>(instances_.size()));
    boundary_counts_.push_back(static_cast<int>(phase.boundary_constraints().size()));
    for (const auto& c : phase.boundary_constraints())
      add_instance(c.function, map, constant, where);
    mayer_.push_back(phase.mayer().valid() ? add_instance(phase.mayer(), map, constant, where)
                                           : -1);
  }
  int row = layout.linkage_row;
  for (const auto& l : problem.linkages()) {
    const PhaseLayout& a = layout.phases[l.phase_a];
    const PhaseLayout& b = layout.phases[l.phase_b];
    const int np = layout.num_parameters;
    std::vector<std::vector<MapEntry>> map(a.num_states + b.num_states + np + 2);
    std::vector<double> constant(map.size(), 0.0);
    for (int i = 0; i < a.num_states; ++i) map[i] = {{a.node.back() + i, 1.0}};
    if (a.tf >= 0) {
      map[a.num_states] = {{a.tf, 1.0}};
    } else {
      constant[a.num_states] = a.tf_fixed;
    }
    const int b0 = a.num_states + 1;
    for (int i = 0; i < b.num_states; ++i) map[b0 + i] = {{b.node.front() + i, 1.0}};
    if (b.t0 >= 0) {
      map[b0 + b.num_states] = {{b.t0, 1.0}};
    } else {
      constant[b0 + b.num_states] = b.t0_fixed;
    }
    for (int i = 0; i < np; ++i) map[b0 + b.num_states + 1 + i] = {{layout.parameter + i, 1.0}};
    links_.push_back(
        {add_instance(l.constraint.function, map, constant, "linkage '" + l.constraint.name + "'"),
         row});
    row += static_cast<int>(l.constraint.lower.size());
  }
}

// Local columns l = [x_a, u_a, x_b, u_b, p, t0, tf]; the structural pattern of J_m follows from
// the node Jacobian patterns, and the patterns of the chain-rule products from J_m's.
void Transcription::Impl::build_compressed_patterns() {
  for (Compressed& c : compressed_) {
    const Point& mid = points_[c.point];
    const PhaseLayout& pl = layout.phases[mid.phase];
    const int nx = pl.num_states, nu = pl.num_controls, np = layout.num_parameters;
    const int L = 2 * (nx + nu) + np + 2;
    const int n_in = nx + nu + np + 1;
    c.local_var.assign(L, -1);
    for (int i = 0; i < nx + nu; ++i) {
      c.local_var[i] = points_[c.node_a].x_var + i;
      c.local_var[nx + nu + i] = points_[c.node_b].x_var + i;
    }
    for (int i = 0; i < np; ++i) c.local_var[2 * (nx + nu) + i] = layout.parameter + i;
    c.local_var[L - 2] = pl.t0;
    c.local_var[L - 1] = pl.tf;
    c.jm = MatrixXd::Zero(n_in, L);

    // Structure of J_m.
    Eigen::Matrix<bool, Eigen::Dynamic, Eigen::Dynamic> s =
        Eigen::Matrix<bool, Eigen::Dynamic, Eigen::Dynamic>::Constant(n_in, L, false);
    const ad::VectorFunction& f = problem.phase(mid.phase).dynamics();
    for (int i = 0; i < nx; ++i) {
      s(i, i) = s(i, nx + nu + i) = true;
      s(i, L - 2) = s(i, L - 1) = true;  // through T and the node times
    }
    for (const auto& e : f.jacobian_pattern()) {
      if (e.col < nx + nu) {
        s(e.row, e.col) = s(e.row, nx + nu + e.col) = true;
      } else if (e.col < nx + nu + np) {
        s(e.row, 2 * (nx + nu) + e.col - nx - nu) = true;
      }
    }
    for (int i = 0; i < nu; ++i) s(nx + i, nx + i) = s(nx + i, 2 * nx + nu + i) = true;
    for (int i = 0; i < np; ++i) s(nx + nu + i, 2 * (nx + nu) + i) = true;
    s(n_in - 1, L - 2) = s(n_in - 1, L - 1) = true;

    // Jacobian of f_c through J_m.
    Eigen::Matrix<bool, Eigen::Dynamic, Eigen::Dynamic> jf =
        Eigen::Matrix<bool, Eigen::Dynamic, Eigen::Dynamic>::Constant(nx, L, false);
    for (const auto& e : f.jacobian_pattern()) {
      for (int col = 0; col < L; ++col) jf(e.row, col) = jf(e.row, col) || s(e.col, col);
    }
    for (int i = 0; i < nx; ++i) {
      for (int col = 0; col < L; ++col) {
        if (jf(i, col) && c.local_var[col] >= 0) c.jac_pairs.push_back({i, col});
      }
    }
    // Hessian J_m^T H J_m with H the union of the dynamics' and Lagrange integrand's patterns.
    Eigen::Matrix<bool, Eigen::Dynamic, Eigen::Dynamic> h =
        Eigen::Matrix<bool, Eigen::Dynamic, Eigen::Dynamic>::Constant(n_in, n_in, false);
    auto mark = [&](const ad::VectorFunction& fn) {
      for (const auto& e : fn.hessian_pattern()) h(e.row, e.col) = h(e.col, e.row) = true;
    };
    mark(f);
    if (mid.lagrange >= 0) mark(problem.phase(mid.phase).lagrange());
    for (int a = 0; a < L; ++a) {
      for (int b = 0; b <= a; ++b) {
        if (c.local_var[a] < 0 || c.local_var[b] < 0) continue;
        bool any = false;
        for (int i = 0; i < n_in && !any; ++i) {
          if (!s(i, a)) continue;
          for (int j = 0; j < n_in && !any; ++j) any = s(j, b) && h(i, j);
        }
        if (any) c.hess_pairs.push_back({a, b});
      }
    }
  }
  if (!compressed_.empty()) {
    int max_l = 0;
    for (const auto& c : compressed_) max_l = std::max<int>(max_l, c.local_var.size());
    local_grad_.resize(max_inputs_);
    local_y_.resize(max_l);
    local_h_.resize(max_inputs_, max_inputs_);
    local_hjm_.resize(max_inputs_, max_l);
    int max_nx = 0;
    for (const auto& pl : layout.phases) max_nx = std::max(max_nx, pl.num_states);
    local_jf_.resize(max_nx, max_inputs_);
    local_jd_.resize(max_nx, max_l);
  }
}

void Transcription::Impl::compute_bounds() {
  const int n = layout.num_variables, m = layout.num_constraints;
  x_lower = VectorXd::Constant(n, -ocp::kInf);
  x_upper = VectorXd::Constant(n, ocp::kInf);
  g_lower = VectorXd::Zero(m);
  g_upper = VectorXd::Zero(m);
  for (int ph = 0; ph < problem.num_phases(); ++ph) {
    const ocp::Phase& phase = problem.phase(ph);
    const PhaseLayout& pl = layout.phases[ph];
    const int nx = pl.num_states, nu = pl.num_controls;
    if (pl.t0 >= 0) {
      x_lower[pl.t0] = phase.initial_time().lower;
      x_upper[pl.t0] = phase.initial_time().upper;
    }
    if (pl.tf >= 0) {
      x_lower[pl.tf] = phase.final_time().lower;
      x_upper[pl.tf] = phase.final_time().upper;
    }
    auto set_point_bounds = [&](int var, bool first, bool last) {
      VectorXd lo = phase.state_lower(), hi = phase.state_upper();
      if (first) {
        lo = lo.cwiseMax(phase.initial_state_lower());
        hi = hi.cwiseMin(phase.initial_state_upper());
      }
      if (last) {
        lo = lo.cwiseMax(phase.final_state_lower());
        hi = hi.cwiseMin(phase.final_state_upper());
      }
      x_lower.segment(var, nx) = lo;
      x_upper.segment(var, nx) = hi;
      x_lower.segment(var + nx, nu) = phase.control_lower();
      x_upper.segment(var + nx, nu) = phase.control_upper();
    };
    const int intervals = pl.mesh.intervals();
    for (int k = 0; k <= intervals; ++k) set_point_bounds(pl.node[k], k == 0, k == intervals);
    for (int var : pl.midpoint) set_point_bounds(var, false, false);
    int row = pl.path_row;
    const int points = static_cast<int>(pl.node.size() + pl.midpoint.size());
    for (int k = 0; k < points; ++k) {
      for (const auto& c : phase.path_constraints()) {
        g_lower.segment(row, c.lower.size()) = c.lower;
        g_upper.segment(row, c.upper.size()) = c.upper;
        row += static_cast<int>(c.lower.size());
      }
    }
    row = pl.boundary_row;
    for (const auto& c : phase.boundary_constraints()) {
      g_lower.segment(row, c.lower.size()) = c.lower;
      g_upper.segment(row, c.upper.size()) = c.upper;
      row += static_cast<int>(c.lower.size());
    }
    if (pl.duration_row >= 0) {
      g_lower[pl.duration_row] = 0.0;
      g_upper[pl.duration_row] = ocp::kInf;
    }
  }
  for (int i = 0; i < layout.num_parameters; ++i) {
    x_lower[layout.parameter + i] = problem.parameters()[i].lower;
    x_upper[layout.parameter + i] = problem.parameters()[i].upper;
  }
  int row = layout.linkage_row;
  for (const auto& l : problem.linkages()) {
    g_lower.segment(row, l.constraint.lower.size()) = l.constraint.lower;
    g_upper.segment(row, l.constraint.upper.size()) = l.constraint.upper;
    row += static_cast<int>(l.constraint.lower.size());
  }
  for (int i = 0; i < n; ++i) {
    if (x_lower[i] > x_upper[i]) {
      throw InputError("the bounds of " + describe_variable(i) + " are empty: lower " +
                       format_time(x_lower[i]) + " exceeds upper " + format_time(x_upper[i]));
    }
  }
}

VectorXd Transcription::Impl::initial_point() const {
  VectorXd v = VectorXd::Zero(layout.num_variables);
  for (int ph = 0; ph < problem.num_phases(); ++ph) {
    const ocp::Phase& phase = problem.phase(ph);
    const PhaseLayout& pl = layout.phases[ph];
    const int nx = pl.num_states, nu = pl.num_controls;
    const double t0 = phase.initial_time().guess, tf = phase.final_time().guess;
    if (pl.t0 >= 0) v[pl.t0] = t0;
    if (pl.tf >= 0) v[pl.tf] = tf;
    const ocp::Guess& g = phase.guess();
    VectorXd xa(nx), xb(nx), ua(nu);
    for (int i = 0; i < nx; ++i) {
      const double lo = phase.state_lower()[i], hi = phase.state_upper()[i];
      xa[i] = inside(std::max(lo, phase.initial_state_lower()[i]),
                     std::min(hi, phase.initial_state_upper()[i]), 0.0);
      xb[i] = inside(std::max(lo, phase.final_state_lower()[i]),
                     std::min(hi, phase.final_state_upper()[i]), xa[i]);
    }
    for (int i = 0; i < nu; ++i) {
      ua[i] = inside(phase.control_lower()[i], phase.control_upper()[i], 0.0);
    }
    auto fill = [&](int var, double tau) {
      const double t = t0 + tau * (tf - t0);
      if (g.empty()) {
        v.segment(var, nx) = (1.0 - tau) * xa + tau * xb;
        v.segment(var + nx, nu) = ua;
        return;
      }
      const Index k = g.time.size();
      Index j = std::upper_bound(g.time.data(), g.time.data() + k, t) - g.time.data() - 1;
      j = std::clamp<Index>(j, 0, k - 2);
      const double s = std::clamp((t - g.time[j]) / (g.time[j + 1] - g.time[j]), 0.0, 1.0);
      v.segment(var, nx) = (1.0 - s) * g.states.col(j) + s * g.states.col(j + 1);
      v.segment(var + nx, nu) = (1.0 - s) * g.controls.col(j) + s * g.controls.col(j + 1);
    };
    for (int k = 0; k <= pl.mesh.intervals(); ++k) fill(pl.node[k], pl.mesh.node(k));
    for (int k = 0; k < static_cast<int>(pl.midpoint.size()); ++k) {
      fill(pl.midpoint[k], pl.mesh.midpoint(k));
    }
  }
  for (int i = 0; i < layout.num_parameters; ++i) {
    v[layout.parameter + i] = problem.parameters()[i].guess;
  }
  for (int i = 0; i < layout.num_variables; ++i) v[i] = clamp_into(v[i], x_lower[i], x_upper[i]);
  return v;
}

void Transcription::Impl::bounds(Eigen::Ref<VectorXd> xl, Eigen::Ref<VectorXd> xu,
                                 Eigen::Ref<VectorXd> gl, Eigen::Ref<VectorXd> gu) const {
  xl = x_lower;
  xu = x_upper;
  gl = g_lower;
  gu = g_upper;
}

// Runs the Jacobian and Hessian assembly once in recording mode. No user function is called:
// the sequence of additions depends on structure alone, never on values.
void Transcription::Impl::record_patterns() {
  const VectorXd v = initial_point();
  std::vector<double> values(1);
  jac_scatter.start_recording();
  jacobian(v.data(), values.data());
  jac_scatter.finish_recording();
  hess_scatter.start_recording();
  const VectorXd lambda = VectorXd::Zero(layout.num_constraints);
  hessian(v.data(), 0.0, lambda.data(), values.data());
  hess_scatter.finish_recording();
}

void Transcription::Impl::compute_scaling() {
  const int n = layout.num_variables;
  x_scale = VectorXd::Ones(n);
  g_scale = VectorXd::Ones(layout.num_constraints);
  const VectorXd v0 = initial_point();
  // Betts: a variable's typical size is its user scale, else the size of its finite bounds,
  // else the size of its guess (at least 1).
  auto typical = [&](double user, double lo, double hi, double guess_magnitude) {
    if (user > 0) return user;
    const double from_bounds = typical_from_bounds(lo, hi);
    if (std::isfinite(lo) && std::isfinite(hi) && from_bounds > 0) return from_bounds;
    return std::max(1.0, guess_magnitude);
  };
  for (int ph = 0; ph < problem.num_phases(); ++ph) {
    const ocp::Phase& phase = problem.phase(ph);
    const PhaseLayout& pl = layout.phases[ph];
    const int nx = pl.num_states, nu = pl.num_controls;
    std::vector<int> points(pl.node);
    points.insert(points.end(), pl.midpoint.begin(), pl.midpoint.end());
    for (int i = 0; i < nx + nu; ++i) {
      double magnitude = 0.0;
      for (int var : points) magnitude = std::max(magnitude, std::abs(v0[var + i]));
      const double user = i < nx ? phase.state_scale()[i] : phase.control_scale()[i - nx];
      const double typ =
          i < nx ? typical(user, phase.state_lower()[i], phase.state_upper()[i], magnitude)
                 : typical(user, phase.control_lower()[i - nx], phase.control_upper()[i - nx],
                           magnitude);
      // A scale the user gives is used as it is; derived ones only outside the band.
      const double factor = user > 0 ? 1.0 / user : scale_for(typ);
      for (int var : points) x_scale[var + i] = factor;
      if (i < nx) {
        for (int k = 0; k < pl.mesh.intervals(); ++k) {
          const int row = pl.defect_row + k * pl.defect_rows_per_interval;
          g_scale[row + i] = factor;
          if (pl.defect_rows_per_interval == 2 * nx) g_scale[row + nx + i] = factor;
        }
      }
    }
    // Time bounds are often loose (a final time in [0.1, 100] for a 2-s manoeuvre): the guessed
    // duration is the better typical size (measured: 36 -> 11 iterations on the brachistochrone).
    const double duration = std::abs(phase.final_time().guess - phase.initial_time().guess);
    if (pl.t0 >= 0) x_scale[pl.t0] = scale_for(std::max(duration, std::abs(v0[pl.t0])));
    if (pl.tf >= 0) x_scale[pl.tf] = scale_for(std::max(duration, std::abs(v0[pl.tf])));
  }
  for (int i = 0; i < layout.num_parameters; ++i) {
    const auto& p = problem.parameters()[i];
    x_scale[layout.parameter + i] =
        p.scale > 0 ? 1.0 / p.scale
                    : scale_for(typical(p.scale, p.lower, p.upper, std::abs(p.guess)));
  }
  // Inequality and equality rows other than defects: by the size of their finite bounds.
  for (int row = 0; row < layout.num_constraints; ++row) {
    const bool defect = [&] {
      for (const auto& pl : layout.phases) {
        if (row >= pl.defect_row && row < pl.path_row) return true;
      }
      return false;
    }();
    if (defect) continue;
    const double typ = typical_from_bounds(g_lower[row], g_upper[row]);
    g_scale[row] = scale_for(std::max(1.0, typ));
  }
  if (problem.objective_scale() > 0) {
    objective_scale = problem.objective_scale();
  } else {
    // The objective's size at the guess; a guess where it cannot be evaluated gives 1.
    double f0 = 0.0;
    bool ok = false;
    try {
      ok = objective(v0.data(), f0);
    } catch (const std::exception&) {
      ok = false;
    }
    objective_scale = ok ? scale_for(std::abs(f0)) : 1.0;
    values_valid_ = jacobians_valid_ = false;
    cached_x_.setConstant(std::nan(""));
  }
}

// ---------------------------------------------------------------------------------------------
// Evaluation

double Transcription::Impl::duration(int phase, const double* v) const {
  const PhaseLayout& pl = layout.phases[phase];
  const double t0 = pl.t0 >= 0 ? v[pl.t0] : pl.t0_fixed;
  const double tf = pl.tf >= 0 ? v[pl.tf] : pl.tf_fixed;
  return tf - t0;
}

void Transcription::Impl::gather(const Instance& inst, const double* v) {
  const int n = inst.fn(*this).num_inputs();
  double* z = z_.data() + inst.z;
  const double* c = z_const_.data() + inst.z;
  const int* ptr = map_ptr_.data() + inst.map;
  for (int a = 0; a < n; ++a) {
    double s = c[a];
    for (int e = ptr[a]; e < ptr[a + 1]; ++e) s += map_entries_[e].coef * v[map_entries_[e].var];
    z[a] = s;
  }
}

void Transcription::Impl::compressed_input(const Compressed& c, const double* v) {
  const Point& mid = points_[c.point];
  const PhaseLayout& pl = layout.phases[mid.phase];
  const int nx = pl.num_states, nu = pl.num_controls, np = layout.num_parameters;
  const Point& a = points_[c.node_a];
  const Point& b = points_[c.node_b];
  const double T = duration(mid.phase, v);
  const double dtau = defects_[c.defect].dtau;
  const double* fa = out_.data() + instances_[a.dynamics].out;
  const double* fb = out_.data() + instances_[b.dynamics].out;
  const double* za = z_.data() + instances_[a.dynamics].z;
  const double* zb = z_.data() + instances_[b.dynamics].z;
  auto fill = [&](const Instance& inst) {
    double* z = z_.data() + inst.z;
    for (int i = 0; i < nx; ++i) z[i] = 0.5 * (za[i] + zb[i]) + T * dtau / 8.0 * (fa[i] - fb[i]);
    for (int i = nx; i < nx + nu + np + 1; ++i) z[i] = 0.5 * (za[i] + zb[i]);
  };
  fill(instances_[mid.dynamics]);
  if (mid.lagrange >= 0) fill(instances_[mid.lagrange]);
}

template <class Fn>
void Transcription::Impl::for_mapped_points(Fn&& fn) {
  const int count = static_cast<int>(mapped_points_.size());
  if (pool_) {
    pool_->run(count, [&](int i, int thread) { fn(points_[mapped_points_[i]], thread); });
  } else {
    for (int i = 0; i < count; ++i) fn(points_[mapped_points_[i]], 0);
  }
}

void Transcription::Impl::set_threads(int threads) {
  if (threads < 0) throw InputError("threads must be 0 (one per core) or positive");
  const int n = ThreadPool::resolve(threads);
  for (FunctionSlot& slot : functions) {
    while (static_cast<int>(slot.ws.size()) < n) slot.ws.push_back(slot.fn.make_workspace());
  }
  if (n > 1) {
    pool_ = std::make_unique<ThreadPool>(n);
  } else {
    pool_.reset();
  }
}

bool Transcription::Impl::check_values(const Instance& inst) {
  const int m = inst.fn(*this).num_outputs();
  const double* out = out_.data() + inst.out;
  for (int i = 0; i < m; ++i) {
    if (!std::isfinite(out[i])) {
      std::ostringstream msg;
      // The inputs exactly: the expression diagnosis (io/expression_function.cpp) reads them
      // back to re-evaluate there, and a rounded point may not fail.
      msg << "function '" << inst.fn(*this).name() << "' returned ";
      internal::write_shortest(msg, out[i]);
      msg << " at output " << i << " (" << inst.where << ", inputs";
      const int n = inst.fn(*this).num_inputs();
      for (int a = 0; a < n; ++a) {
        msg << (a ? ", " : " ");
        internal::write_shortest(msg, z_[inst.z + a]);
      }
      msg << ")";
      last_error = msg.str();
      return false;
    }
  }
  return true;
}

bool Transcription::Impl::check_jacobian(const Instance& inst) {
  if (!check_values(inst)) return false;
  const auto& pattern = inst.fn(*this).jacobian_pattern();
  for (std::size_t k = 0; k < pattern.size(); ++k) {
    if (!std::isfinite(jac_[inst.jac + k])) {
      last_error = "the derivative of function '" + inst.fn(*this).name() + "' output " +
                   std::to_string(pattern[k].row) + " with respect to input " +
                   std::to_string(pattern[k].col) + " is not finite (" + inst.where + ")";
      return false;
    }
  }
  return true;
}

bool Transcription::Impl::check_hessian(const Instance& inst, const double* h) {
  const std::size_t entries = inst.fn(*this).hessian_pattern().size();
  for (std::size_t k = 0; k < entries; ++k) {
    if (!std::isfinite(h[k])) {
      last_error = "the second derivative of function '" + inst.fn(*this).name() +
                   "' is not finite (" + inst.where + ")";
      return false;
    }
  }
  return true;
}

bool Transcription::Impl::set_point(const double* v) {
  const Eigen::Map<const VectorXd> x(v, layout.num_variables);
  if (x == cached_x_) return false;
  cached_x_ = x;
  values_valid_ = jacobians_valid_ = false;
  return true;
}

bool Transcription::Impl::ensure_values(const double* v) {
  set_point(v);
  if (values_valid_) return true;
  bool ok = true;
  // Mapped instances first: compressed midpoints need the nodes' dynamics.
  for (auto& inst : instances_) gather(inst, v);
  for_mapped_points([&](const Point& pt, int thread) {
    for_point_instances(pt, [&](int i) {
      const Instance& inst = instances_[i];
      inst.fn(*this).eval(workspace(inst, thread), z_.data() + inst.z, out_.data() + inst.out);
    });
  });
  ok = check_mapped_points(&Impl::check_values);
  for (const Compressed& c : compressed_) {
    compressed_input(c, v);
    const Point& pt = points_[c.point];
    for (int i : {pt.dynamics, pt.lagrange}) {
      if (i < 0) continue;
      const Instance& inst = instances_[i];
      inst.fn(*this).eval(workspace(inst, 0), z_.data() + inst.z, out_.data() + inst.out);
      ok = ok && check_values(inst);
    }
  }
  auto eval_plain = [&](int i) {
    if (i < 0) return;
    const Instance& inst = instances_[i];
    inst.fn(*this).eval(workspace(inst, 0), z_.data() + inst.z, out_.data() + inst.out);
    ok = ok && check_values(inst);
  };
  for (int ph = 0; ph < problem.num_phases(); ++ph) {
    for (int c = 0; c < boundary_counts_[ph]; ++c) eval_plain(boundary_instances_[ph] + c);
    eval_plain(mayer_[ph]);
  }
  for (const Link& l : links_) eval_plain(l.instance);
  values_valid_ = ok;
  return ok;
}

bool Transcription::Impl::ensure_jacobians(const double* v) {
  set_point(v);
  if (jacobians_valid_) return true;
  bool ok = true;
  for (auto& inst : instances_) gather(inst, v);
  for_mapped_points([&](const Point& pt, int thread) {
    for_point_instances(pt, [&](int i) {
      const Instance& inst = instances_[i];
      inst.fn(*this).jacobian(workspace(inst, thread), z_.data() + inst.z, out_.data() + inst.out,
                              jac_.data() + inst.jac, memo(inst));
    });
  });
  ok = check_mapped_points(&Impl::check_jacobian);
  auto eval = [&](int i) {
    if (i < 0) return;
    const Instance& inst = instances_[i];
    inst.fn(*this).jacobian(workspace(inst, 0), z_.data() + inst.z, out_.data() + inst.out,
                            jac_.data() + inst.jac, memo(inst));
    ok = ok && check_jacobian(inst);
  };
  for (Compressed& c : compressed_) {
    compressed_input(c, v);
    const Point& pt = points_[c.point];
    eval(pt.dynamics);
    eval(pt.lagrange);
    compressed_jm(c, v);
  }
  for (int ph = 0; ph < problem.num_phases(); ++ph) {
    for (int c = 0; c < boundary_counts_[ph]; ++c) eval(boundary_instances_[ph] + c);
    eval(mayer_[ph]);
  }
  for (const Link& l : links_) eval(l.instance);
  values_valid_ = jacobians_valid_ = ok;
  return ok;
}

// dz_c/dl for l = [x_a, u_a, x_b, u_b, p, t0, tf].
void Transcription::Impl::compressed_jm(Compressed& c, const double* v) {
  const Point& mid = points_[c.point];
  const PhaseLayout& pl = layout.phases[mid.phase];
  const int nx = pl.num_states, nu = pl.num_controls, np = layout.num_parameters;
  const int L = static_cast<int>(c.local_var.size());
  const int tcol = nx + nu + np;  // t's input index
  const Point& a = points_[c.node_a];
  const Point& b = points_[c.node_b];
  const Instance& ia = instances_[a.dynamics];
  const Instance& ib = instances_[b.dynamics];
  const double T = duration(mid.phase, v);
  const double dtau = defects_[c.defect].dtau;
  const double k = T * dtau / 8.0;
  MatrixXd& jm = c.jm;
  jm.setZero();
  for (int i = 0; i < nx; ++i) {
    jm(i, i) = 0.5;
    jm(i, nx + nu + i) = 0.5;
    const double df = out_[ia.out + i] - out_[ib.out + i];
    jm(i, L - 2) = -dtau / 8.0 * df;  // dT/dt0 = -1
    jm(i, L - 1) = dtau / 8.0 * df;
  }
  auto add_node = [&](const Instance& inst, double sign, double tau, int x_col) {
    const auto& pattern = inst.fn(*this).jacobian_pattern();
    for (std::size_t e = 0; e < pattern.size(); ++e) {
      const double d = sign * k * jac_[inst.jac + e];
      const int r = pattern[e].row, col = pattern[e].col;
      if (col < nx + nu) {
        jm(r, x_col + col) += d;
      } else if (col < tcol) {
        jm(r, 2 * (nx + nu) + col - nx - nu) += d;
      } else {
        jm(r, L - 2) += d * (1.0 - tau);
        jm(r, L - 1) += d * tau;
      }
    }
  };
  add_node(ia, 1.0, a.tau, 0);
  add_node(ib, -1.0, b.tau, nx + nu);
  for (int i = 0; i < nu; ++i) {
    jm(nx + i, nx + i) = 0.5;
    jm(nx + i, 2 * nx + nu + i) = 0.5;
  }
  for (int i = 0; i < np; ++i) jm(nx + nu + i, 2 * (nx + nu) + i) = 1.0;
  jm(tcol, L - 2) = 1.0 - mid.tau;
  jm(tcol, L - 1) = mid.tau;
}

void Transcription::Impl::scatter_jacobian(const Instance& inst, int row, double scale) {
  const auto& pattern = inst.fn(*this).jacobian_pattern();
  const int* ptr = map_ptr_.data() + inst.map;
  for (std::size_t e = 0; e < pattern.size(); ++e) {
    const double d = scale * jac_[inst.jac + e];
    const int a = pattern[e].col;
    for (int m = ptr[a]; m < ptr[a + 1]; ++m) {
      jac_scatter.add(row + pattern[e].row, map_entries_[m].var, d * map_entries_[m].coef);
    }
  }
}

void Transcription::Impl::add_duration_derivative(int phase, int row, double d_dT) {
  const PhaseLayout& pl = layout.phases[phase];
  if (pl.t0 >= 0) jac_scatter.add(row, pl.t0, -d_dT);
  if (pl.tf >= 0) jac_scatter.add(row, pl.tf, d_dT);
}

void Transcription::Impl::add_gradient(const Instance& inst, double scale, double* grad) const {
  const auto& pattern = inst.fn(*this).jacobian_pattern();
  const int* ptr = map_ptr_.data() + inst.map;
  for (std::size_t e = 0; e < pattern.size(); ++e) {
    if (pattern[e].row != 0) continue;
    const double d = scale * jac_[inst.jac + e];
    const int a = pattern[e].col;
    for (int m = ptr[a]; m < ptr[a + 1]; ++m) {
      grad[map_entries_[m].var] += d * map_entries_[m].coef;
    }
  }
}

void Transcription::Impl::eval_hessian_into(const Instance& inst, const double* weights) {
  if (hess_scatter.recording()) return;
  inst.fn(*this).hessian(workspace(inst, 0), z_.data() + inst.z, weights, hess_buffer_.data(),
                         memo(inst));
}

void Transcription::Impl::scatter_hessian(const Instance& inst, const double* h) {
  const auto& pattern = inst.fn(*this).hessian_pattern();
  const int* ptr = map_ptr_.data() + inst.map;
  for (std::size_t e = 0; e < pattern.size(); ++e) {
    const int a = pattern[e].row, b = pattern[e].col;
    for (int p = ptr[a]; p < ptr[a + 1]; ++p) {
      const int i = map_entries_[p].var;
      const double hi = h[e] * map_entries_[p].coef;
      for (int q = ptr[b]; q < ptr[b + 1]; ++q) {
        const int j = map_entries_[q].var;
        const double value = hi * map_entries_[q].coef;
        if (a == b) {
          if (i >= j) hess_scatter.add(i, j, value);
        } else {
          hess_scatter.add_symmetric_pair(i, j, value);
        }
      }
    }
  }
}

// Adds grad(T) y_v^T + y_v grad(T)^T, y_v = S^T y for z-space y.
void Transcription::Impl::scatter_cross(int phase, const Instance& inst, const double* y) {
  const PhaseLayout& pl = layout.phases[phase];
  const int n = inst.fn(*this).num_inputs();
  const int* ptr = map_ptr_.data() + inst.map;
  for (int a = 0; a < n; ++a) {
    for (int p = ptr[a]; p < ptr[a + 1]; ++p) {
      const int j = map_entries_[p].var;
      const double value = y[a] * map_entries_[p].coef;
      if (pl.t0 >= 0) hess_scatter.add_symmetric_pair(pl.t0, j, -value);
      if (pl.tf >= 0) hess_scatter.add_symmetric_pair(pl.tf, j, value);
    }
  }
}

bool Transcription::Impl::objective(const double* v, double& f) {
  if (!ensure_values(v)) return false;
  f = 0.0;
  for (int ph = 0; ph < problem.num_phases(); ++ph) {
    if (mayer_[ph] >= 0) f += out_[instances_[mayer_[ph]].out];
    const double T = duration(ph, v);
    for (int p : phase_points_[ph]) {
      const Point& pt = points_[p];
      if (pt.lagrange >= 0) f += T * pt.quadrature * out_[instances_[pt.lagrange].out];
    }
  }
  return true;
}

bool Transcription::Impl::gradient(const double* v, double* grad) {
  if (!ensure_jacobians(v)) return false;
  std::fill(grad, grad + layout.num_variables, 0.0);
  for (int ph = 0; ph < problem.num_phases(); ++ph) {
    const PhaseLayout& pl = layout.phases[ph];
    if (mayer_[ph] >= 0) add_gradient(instances_[mayer_[ph]], 1.0, grad);
    const double T = duration(ph, v);
    double d_dT = 0.0;
    for (int p : phase_points_[ph]) {
      const Point& pt = points_[p];
      if (pt.lagrange < 0) continue;
      const Instance& inst = instances_[pt.lagrange];
      d_dT += pt.quadrature * out_[inst.out];
      if (pt.compressed < 0) {
        add_gradient(inst, T * pt.quadrature, grad);
        continue;
      }
      const Compressed& c = compressed_[pt.compressed];
      const auto& pattern = inst.fn(*this).jacobian_pattern();
      for (std::size_t e = 0; e < pattern.size(); ++e) {
        const double d = T * pt.quadrature * jac_[inst.jac + e];
        for (int col = 0; col < static_cast<int>(c.local_var.size()); ++col) {
          if (c.local_var[col] >= 0) grad[c.local_var[col]] += d * c.jm(pattern[e].col, col);
        }
      }
    }
    if (pl.t0 >= 0) grad[pl.t0] -= d_dT;
    if (pl.tf >= 0) grad[pl.tf] += d_dT;
  }
  return true;
}

bool Transcription::Impl::constraints(const double* v, double* g) {
  if (!ensure_values(v)) return false;
  for (const Defect& d : defects_) {
    const PhaseLayout& pl = layout.phases[d.phase];
    const int nx = pl.num_states;
    const double scale = -duration(d.phase, v) * d.dtau;
    for (int i = 0; i < nx; ++i) {
      double s = 0.0;
      for (int j = 0; j < d.num_linear; ++j)
        s += d.lin_coef[j] * v[points_[d.lin_point[j]].x_var + i];
      for (int q = 0; q < d.num_dyn; ++q) {
        s += scale * d.dyn_coef[q] * out_[instances_[points_[d.dyn_point[q]].dynamics].out + i];
      }
      g[d.row + i] = s;
    }
  }
  for (const Point& pt : points_) {
    int row = pt.path_row;
    for (int c = 0; c < pt.path_count; ++c) {
      const Instance& inst = instances_[pt.path_first + c];
      const int m = inst.fn(*this).num_outputs();
      std::copy_n(out_.data() + inst.out, m, g + row);
      row += m;
    }
  }
  for (int ph = 0; ph < problem.num_phases(); ++ph) {
    const PhaseLayout& pl = layout.phases[ph];
    int row = pl.boundary_row;
    for (int c = 0; c < boundary_counts_[ph]; ++c) {
      const Instance& inst = instances_[boundary_instances_[ph] + c];
      const int m = inst.fn(*this).num_outputs();
      std::copy_n(out_.data() + inst.out, m, g + row);
      row += m;
    }
    if (pl.duration_row >= 0) g[pl.duration_row] = duration(ph, v);
  }
  for (const Link& l : links_) {
    const Instance& inst = instances_[l.instance];
    std::copy_n(out_.data() + inst.out, inst.fn(*this).num_outputs(), g + l.row);
  }
  return true;
}

bool Transcription::Impl::jacobian(const double* v, double* values) {
  if (!jac_scatter.recording()) {
    if (!ensure_jacobians(v)) return false;
    jac_scatter.start(values);
  }
  for (const Defect& d : defects_) {
    const PhaseLayout& pl = layout.phases[d.phase];
    const int nx = pl.num_states;
    const double T = duration(d.phase, v);
    for (int j = 0; j < d.num_linear; ++j) {
      const int x = points_[d.lin_point[j]].x_var;
      for (int i = 0; i < nx; ++i) jac_scatter.add(d.row + i, x + i, d.lin_coef[j]);
    }
    for (int q = 0; q < d.num_dyn; ++q) {
      const Point& pt = points_[d.dyn_point[q]];
      const Instance& inst = instances_[pt.dynamics];
      const double scale = -T * d.dtau * d.dyn_coef[q];
      if (pt.compressed < 0) {
        scatter_jacobian(inst, d.row, scale);
        continue;
      }
      const Compressed& c = compressed_[pt.compressed];
      const auto& pattern = inst.fn(*this).jacobian_pattern();
      const int L = static_cast<int>(c.local_var.size());
      auto jf = local_jf_.topLeftCorner(nx, inst.fn(*this).num_inputs());
      jf.setZero();
      for (std::size_t e = 0; e < pattern.size(); ++e) {
        jf(pattern[e].row, pattern[e].col) = jac_[inst.jac + e];
      }
      auto jd = local_jd_.topLeftCorner(nx, L);
      jd.noalias() = jf * c.jm;
      for (const auto& [i, col] : c.jac_pairs) {
        jac_scatter.add(d.row + i, c.local_var[col], scale * jd(i, col));
      }
    }
    if (pl.t0 >= 0 || pl.tf >= 0) {
      for (int i = 0; i < nx; ++i) {
        double s = 0.0;
        for (int q = 0; q < d.num_dyn; ++q) {
          s += d.dyn_coef[q] * out_[instances_[points_[d.dyn_point[q]].dynamics].out + i];
        }
        add_duration_derivative(d.phase, d.row + i, -d.dtau * s);
      }
    }
  }
  for (const Point& pt : points_) {
    int row = pt.path_row;
    for (int c = 0; c < pt.path_count; ++c) {
      const Instance& inst = instances_[pt.path_first + c];
      scatter_jacobian(inst, row, 1.0);
      row += inst.fn(*this).num_outputs();
    }
  }
  for (int ph = 0; ph < problem.num_phases(); ++ph) {
    const PhaseLayout& pl = layout.phases[ph];
    int row = pl.boundary_row;
    for (int c = 0; c < boundary_counts_[ph]; ++c) {
      const Instance& inst = instances_[boundary_instances_[ph] + c];
      scatter_jacobian(inst, row, 1.0);
      row += inst.fn(*this).num_outputs();
    }
    if (pl.duration_row >= 0) add_duration_derivative(ph, pl.duration_row, 1.0);
  }
  for (const Link& l : links_) scatter_jacobian(instances_[l.instance], l.row, 1.0);
  return true;
}

bool Transcription::Impl::hessian(const double* v, double sigma, const double* lambda,
                                  double* values) {
  const bool recording = hess_scatter.recording();
  if (!recording) {
    if (!ensure_jacobians(v)) return false;
    hess_scatter.start(values);
  }
  // Dynamics weights per point: w_P = sum over defects of -dtau coef lambda (to be times T).
  for (const Point& pt : points_) {
    const Instance& inst = instances_[pt.dynamics];
    std::fill_n(weights_.data() + inst.out, inst.fn(*this).num_outputs(), 0.0);
  }
  for (const Defect& d : defects_) {
    const int nx = layout.phases[d.phase].num_states;
    for (int q = 0; q < d.num_dyn; ++q) {
      double* w = weights_.data() + instances_[points_[d.dyn_point[q]].dynamics].out;
      const double coef = -d.dtau * d.dyn_coef[q];
      for (int i = 0; i < nx; ++i) w[i] += coef * lambda[d.row + i];
    }
  }
  bool ok = true;
  // Compressed midpoints: T psi(z_c(v)) with psi = w_f^T f + w_L L.
  for (Compressed& c : compressed_) {
    const Point& mid = points_[c.point];
    const PhaseLayout& pl = layout.phases[mid.phase];
    const int nx = pl.num_states;
    const Instance& fi = instances_[mid.dynamics];
    const int n_in = fi.fn(*this).num_inputs();
    const int L = static_cast<int>(c.local_var.size());
    const double T = duration(mid.phase, v);
    const double dtau = defects_[c.defect].dtau;
    const double* wf = weights_.data() + fi.out;
    const double wl = sigma * mid.quadrature;
    // grad psi in z-space and the Hessian of psi (dense, local).
    auto grad = local_grad_.head(n_in);
    grad.setZero();
    const auto& fp = fi.fn(*this).jacobian_pattern();
    for (std::size_t e = 0; e < fp.size(); ++e) grad[fp[e].col] += wf[fp[e].row] * jac_[fi.jac + e];
    auto H = local_h_.topLeftCorner(n_in, n_in);
    H.setZero();
    auto accumulate_hessian = [&](const Instance& inst, const double* w) {
      eval_hessian_into(inst, w);
      ok = ok && check_hessian(inst, hess_buffer_.data());
      const auto& hp = inst.fn(*this).hessian_pattern();
      for (std::size_t e = 0; e < hp.size(); ++e) {
        H(hp[e].row, hp[e].col) += hess_buffer_[e];
        if (hp[e].row != hp[e].col) H(hp[e].col, hp[e].row) += hess_buffer_[e];
      }
    };
    accumulate_hessian(fi, wf);
    if (mid.lagrange >= 0) {
      const Instance& li = instances_[mid.lagrange];
      const auto& lp = li.fn(*this).jacobian_pattern();
      for (std::size_t e = 0; e < lp.size(); ++e) grad[lp[e].col] += wl * jac_[li.jac + e];
      accumulate_hessian(li, &wl);
    }
    // Node weights: T sum_i g_i d2 x_c,i  contributes +-(T dtau / 8) g to the nodes' w.
    for (int i = 0; i < nx; ++i) {
      weights_[instances_[points_[c.node_a].dynamics].out + i] += T * dtau / 8.0 * grad[i];
      weights_[instances_[points_[c.node_b].dynamics].out + i] -= T * dtau / 8.0 * grad[i];
    }
    // T J_m^T H J_m on the structural pairs.
    auto hjm = local_hjm_.topLeftCorner(n_in, L);
    hjm.noalias() = H * c.jm;
    for (const auto& [a, b] : c.hess_pairs) {
      const double value = T * c.jm.col(a).dot(hjm.col(b));
      if (a == b) {
        hess_scatter.add_lower(c.local_var[a], c.local_var[b], value);
      } else {
        hess_scatter.add_symmetric_pair(c.local_var[a], c.local_var[b], value);
      }
    }
    // grad(T) (J_m^T grad psi)^T + transpose.
    if (pl.t0 >= 0 || pl.tf >= 0) {
      auto y = local_y_.head(L);
      y.noalias() = c.jm.transpose() * grad;
      for (int col = 0; col < L; ++col) {
        const int j = c.local_var[col];
        if (j < 0) continue;
        if (pl.t0 >= 0) hess_scatter.add_symmetric_pair(pl.t0, j, -y[col]);
        if (pl.tf >= 0) hess_scatter.add_symmetric_pair(pl.tf, j, y[col]);
      }
    }
  }
  // Mapped points: T w_P^T f + T sigma q_P L + mu^T g, evaluated (in the pool) before they are
  // scattered in order, with the cross terms with T.
  if (!recording) {
    for_mapped_points([&](const Point& pt, int thread) {
      const double T = duration(pt.phase, v);
      auto eval = [&](int i, const double* weights) {
        const Instance& inst = instances_[i];
        inst.fn(*this).hessian(workspace(inst, thread), z_.data() + inst.z, weights,
                               hess_store_.data() + inst.hess, memo(inst));
      };
      const Instance& fi = instances_[pt.dynamics];
      const int nx = layout.phases[pt.phase].num_states;
      for (int i = 0; i < nx; ++i) scaled_weights_[fi.out + i] = T * weights_[fi.out + i];
      eval(pt.dynamics, scaled_weights_.data() + fi.out);
      if (pt.lagrange >= 0) {
        double& wlt = scaled_weights_[instances_[pt.lagrange].out];
        wlt = sigma * pt.quadrature * T;
        eval(pt.lagrange, &wlt);
      }
      int row = pt.path_row;
      for (int c = 0; c < pt.path_count; ++c) {
        eval(pt.path_first + c, lambda + row);
        row += instances_[pt.path_first + c].fn(*this).num_outputs();
      }
    });
  }
  for (int p : mapped_points_) {
    const Point& pt = points_[p];
    const PhaseLayout& pl = layout.phases[pt.phase];
    const bool free_time = pl.t0 >= 0 || pl.tf >= 0;
    const Instance& fi = instances_[pt.dynamics];
    const int n_in = fi.fn(*this).num_inputs();
    const double* w = weights_.data() + fi.out;
    if (free_time) {
      std::fill_n(cross_.data(), n_in, 0.0);
      const auto& fp = fi.fn(*this).jacobian_pattern();
      for (std::size_t e = 0; e < fp.size(); ++e)
        cross_[fp[e].col] += w[fp[e].row] * jac_[fi.jac + e];
    }
    auto stored = [&](const Instance& inst) { return hess_store_.data() + inst.hess; };
    ok = ok && check_hessian(fi, stored(fi));
    scatter_hessian(fi, stored(fi));
    if (pt.lagrange >= 0) {
      const Instance& li = instances_[pt.lagrange];
      const double wl = sigma * pt.quadrature;
      ok = ok && check_hessian(li, stored(li));
      scatter_hessian(li, stored(li));
      if (free_time) {
        const auto& lp = li.fn(*this).jacobian_pattern();
        for (std::size_t e = 0; e < lp.size(); ++e) cross_[lp[e].col] += wl * jac_[li.jac + e];
      }
    }
    if (free_time) scatter_cross(pt.phase, fi, cross_.data());
    for (int c = 0; c < pt.path_count; ++c) {
      const Instance& inst = instances_[pt.path_first + c];
      ok = ok && check_hessian(inst, stored(inst));
      scatter_hessian(inst, stored(inst));
    }
  }
  for (int ph = 0; ph < problem.num_phases(); ++ph) {
    int row = layout.phases[ph].boundary_row;
    for (int c = 0; c < boundary_counts_[ph]; ++c) {
      const Instance& inst = instances_[boundary_instances_[ph] + c];
      eval_hessian_into(inst, lambda + row);
      ok = ok && check_hessian(inst, hess_buffer_.data());
      scatter_hessian(inst, hess_buffer_.data());
      row += inst.fn(*this).num_outputs();
    }
    if (mayer_[ph] >= 0) {
      const Instance& inst = instances_[mayer_[ph]];
      eval_hessian_into(inst, &sigma);
      ok = ok && check_hessian(inst, hess_buffer_.data());
      scatter_hessian(inst, hess_buffer_.data());
    }
  }
  for (const Link& l : links_) {
    const Instance& inst = instances_[l.instance];
    eval_hessian_into(inst, lambda + l.row);
    ok = ok && check_hessian(inst, hess_buffer_.data());
    scatter_hessian(inst, hess_buffer_.data());
  }
  return recording || ok;
}

std::string Transcription::Impl::describe_variable(int var) const {
  for (int ph = 0; ph < problem.num_phases(); ++ph) {
    const PhaseLayout& pl = layout.phases[ph];
    const ocp::Phase& phase = problem.phase(ph);
    const std::string pname = "phase '" + phase.name() + "'";
    if (var == pl.t0) return pname + " initial time";
    if (var == pl.tf) return pname + " final time";
    const int stride = pl.num_states + pl.num_controls;
    auto name_of = [&](int offset) {
      return offset < pl.num_states
                 ? "state '" + phase.state_names()[offset] + "'"
                 : "control '" + phase.control_names()[offset - pl.num_states] + "'";
    };
    for (std::size_t k = 0; k < pl.node.size(); ++k) {
      if (var >= pl.node[k] && var < pl.node[k] + stride) {
        return pname + " " + name_of(var - pl.node[k]) + " at node " + std::to_string(k);
      }
    }
    for (std::size_t k = 0; k < pl.midpoint.size(); ++k) {
      if (var >= pl.midpoint[k] && var < pl.midpoint[k] + stride) {
        return pname + " " + name_of(var - pl.midpoint[k]) + " at the midpoint of interval " +
               std::to_string(k);
      }
    }
  }
  if (var >= layout.parameter && var < layout.parameter + layout.num_parameters) {
    return "parameter '" + problem.parameters()[var - layout.parameter].name + "'";
  }
  return "variable " + std::to_string(var);
}

std::string Transcription::Impl::describe_row(int row) const {
  for (int ph = 0; ph < problem.num_phases(); ++ph) {
    const PhaseLayout& pl = layout.phases[ph];
    const ocp::Phase& phase = problem.phase(ph);
    const std::string pname = "phase '" + phase.name() + "'";
    const int nx = pl.num_states;
    if (row >= pl.defect_row && row < pl.path_row) {
      const int k = (row - pl.defect_row) / pl.defect_rows_per_interval;
      const int r = (row - pl.defect_row) % pl.defect_rows_per_interval;
      return pname + ", " + (r >= nx ? "interpolation" : "collocation") + " defect of state '" +
             phase.state_names()[r % nx] + "' on interval " + std::to_string(k);
    }
    if (row >= pl.path_row && row < pl.boundary_row) {
      const int point = (row - pl.path_row) / std::max(1, pl.path_rows_per_point);
      const int n = pl.mesh.intervals();
      return pname + ", path constraint at " +
             (point <= n ? "node " + std::to_string(point)
                         : "midpoint of interval " + std::to_string(point - n - 1));
    }
    if (row >= pl.boundary_row && row < pl.boundary_row + pl.boundary_rows) {
      return pname + ", boundary constraint row " + std::to_string(row - pl.boundary_row);
    }
    if (row == pl.duration_row) return pname + ", duration tf - t0 >= 0";
  }
  return "linkage row " + std::to_string(row - layout.linkage_row);
}

// ---------------------------------------------------------------------------------------------

Transcription::Transcription(const ocp::Problem& problem, std::vector<PhaseGrid> grids)
    : impl_(std::make_unique<Impl>(problem, std::move(grids))) {}
Transcription::Transcription(const ocp::Problem& problem, const PhaseGrid& grid)
    : Transcription(problem, std::vector<PhaseGrid>(problem.num_phases(), grid)) {}
Transcription::~Transcription() = default;

void Transcription::set_threads(int threads) {
  impl_->set_threads(threads);
}
int Transcription::threads() const {
  return impl_->threads();
}
ThreadPool* Transcription::thread_pool() {
  return impl_->pool();
}

const ocp::Problem& Transcription::problem() const {
  return impl_->problem;
}
const Layout& Transcription::layout() const {
  return impl_->layout;
}
VectorXd Transcription::initial_point() const {
  return impl_->initial_point();
}
int Transcription::num_variables() const {
  return impl_->layout.num_variables;
}
int Transcription::num_constraints() const {
  return impl_->layout.num_constraints;
}
void Transcription::bounds(Eigen::Ref<VectorXd> xl, Eigen::Ref<VectorXd> xu,
                           Eigen::Ref<VectorXd> gl, Eigen::Ref<VectorXd> gu) const {
  impl_->bounds(xl, xu, gl, gu);
}
const SparsityPattern& Transcription::jacobian_pattern() const {
  return impl_->jac_scatter.pattern();
}
const SparsityPattern& Transcription::hessian_pattern() const {
  return impl_->hess_scatter.pattern();
}
bool Transcription::objective(const double* x, double& f) {
  return impl_->objective(x, f);
}
bool Transcription::gradient(const double* x, double* grad) {
  return impl_->gradient(x, grad);
}
bool Transcription::constraints(const double* x, double* g) {
  return impl_->constraints(x, g);
}
bool Transcription::jacobian(const double* x, double* values) {
  return impl_->jacobian(x, values);
}
bool Transcription::hessian(const double* x, double sigma, const double* lambda, double* values) {
  return impl_->hessian(x, sigma, lambda, values);
}
const std::string& Transcription::last_error() const {
  return impl_->last_error;
}
bool Transcription::scaling(double& objective_scale, Eigen::Ref<VectorXd> x_scale,
                            Eigen::Ref<VectorXd> g_scale) const {
  objective_scale = impl_->objective_scale;
  x_scale = impl_->x_scale;
  g_scale = impl_->g_scale;
  return true;
}
void Transcription::eval_dynamics(int phase, const double* x, const double* u, const double* p,
                                  double t, double* dx) const {
  const ocp::Phase& ph = impl_->problem.phase(phase);
  const int nx = ph.num_states(), nu = ph.num_controls(), np = ph.num_parameters();
  VectorXd z(nx + nu + np + 1);
  z << Eigen::Map<const VectorXd>(x, nx), Eigen::Map<const VectorXd>(u, nu),
      Eigen::Map<const VectorXd>(p, np), t;
  for (const auto& slot : impl_->functions) {
    if (slot.fn.same_as(ph.dynamics())) {
      slot.fn.eval(slot.ws.front(), z.data(), dx);
      return;
    }
  }
}
std::string Transcription::describe_row(int row) const {
  return impl_->describe_row(row);
}
std::string Transcription::describe_variable(int var) const {
  return impl_->describe_variable(var);
}

}  // namespace dcol::transcription
