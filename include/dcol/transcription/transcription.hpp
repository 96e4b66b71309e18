// The transcription of an optimal control problem into a sparse NLP.
//
// Variables, phase by phase: the free times t0, tf (when not fixed), then node by node the states
// and controls (x_k, u_k) and, for separated Hermite-Simpson, the midpoint's (x_m, u_m) after
// node k; the static parameters come last. Constraints, phase by phase: the collocation defects
// interval by interval (separated Hermite-Simpson: the Simpson rows, then the interpolation rows),
// the path constraints point by point (nodes, then midpoints), the boundary constraints and, for
// two free times, tf - t0 >= 0; the linkage constraints come last.
//
// Patterns are built once, by structure; the evaluations write values in place and allocate
// nothing. Values at a point are cached: f, g, their Jacobians and the Hessian share work when
// called at the same x.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "dcol/nlp/problem.hpp"
#include "dcol/ocp/problem.hpp"
#include "dcol/transcription/mesh.hpp"
#include "dcol/transcription/scheme.hpp"

namespace dcol::transcription {

struct PhaseGrid {
  Scheme scheme = Scheme::kHermiteSimpsonSeparated;
  Mesh mesh = Mesh::uniform(20);
};

struct PhaseLayout {
  Scheme scheme = Scheme::kHermiteSimpsonSeparated;
  Mesh mesh;
  int num_states = 0;
  int num_controls = 0;
  int t0 = -1;  // variable index, -1 when fixed
  int tf = -1;
  double t0_fixed = 0.0;  // the value when fixed
  double tf_fixed = 0.0;
  std::vector<int> node;      // first variable (x, then u) of node k
  std::vector<int> midpoint;  // separated Hermite-Simpson: first variable of midpoint k
  int defect_row = 0;
  int defect_rows_per_interval = 0;
  int path_row = 0;             // node k's path rows start at path_row + k * path_rows_per_point;
  int path_rows_per_point = 0;  // the midpoints' (separated) follow all nodes
  int boundary_row = 0;
  int boundary_rows = 0;
  int duration_row = -1;
};

struct Layout {
  std::vector<PhaseLayout> phases;
  int parameter = 0;  // first parameter variable
  int num_parameters = 0;
  int linkage_row = 0;
  int linkage_rows = 0;
  int num_variables = 0;
  int num_constraints = 0;
};

class Transcription final : public nlp::Problem {
 public:
  Transcription(const ocp::Problem& problem, std::vector<PhaseGrid> grids);
  Transcription(const ocp::Problem& problem, const PhaseGrid& grid);
  ~Transcription() override;
  Transcription(const Transcription&) = delete;
  Transcription& operator=(const Transcription&) = delete;

  // The points' functions (dynamics, Lagrange integrands, path constraints) are evaluated in
  // this many threads, the caller's included (0: one per hardware thread; default 1). Each point
  // is evaluated whole by one thread and the results are assembled in a fixed order, so values
  // do not depend on the number of threads. Throws InputError when negative.
  void set_threads(int threads);
  int threads() const;

  const ocp::Problem& problem() const;
  const Layout& layout() const;
  // The phases' guesses (or their defaults) on the mesh, clamped into the variable bounds.
  VectorXd initial_point() const;

  int num_variables() const override;
  int num_constraints() const override;
  void bounds(Eigen::Ref<VectorXd> x_lower, Eigen::Ref<VectorXd> x_upper,
              Eigen::Ref<VectorXd> g_lower, Eigen::Ref<VectorXd> g_upper) const override;
  const SparsityPattern& jacobian_pattern() const override;
  const SparsityPattern& hessian_pattern() const override;
  bool objective(const double* x, double& f) override;
  bool gradient(const double* x, double* grad) override;
  bool constraints(const double* x, double* g) override;
  bool jacobian(const double* x, double* values) override;
  bool hessian(const double* x, double objective_factor, const double* lambda,
               double* values) override;
  const std::string& last_error() const override;
  bool scaling(double& objective_scale, Eigen::Ref<VectorXd> x_scale,
               Eigen::Ref<VectorXd> g_scale) const override;
  ThreadPool* thread_pool() override;

  // Dynamics f at a phase's point given absolute time, from the NLP vector: used by solutions.
  void eval_dynamics(int phase, const double* x, const double* u, const double* p, double t,
                     double* dx) const;
  // Names of constraint rows, for reports ("phase 'p', defect of 'v' on interval 3", ...).
  std::string describe_row(int row) const;
  std::string describe_variable(int var) const;

 private:
  class Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace dcol::transcription
