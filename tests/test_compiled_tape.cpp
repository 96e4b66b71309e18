// Compiled tapes: the compiled sweeps of tape_functions.hpp's functions (written at build time)
// give the interpreter's values, Jacobians and Hessians bit for bit; a recorded branch still
// sends other points to the duals; the shipped shuttle-arm sweeps are current and used, and a
// model with other parameters is interpreted.
#include <gtest/gtest.h>

#include <cstring>
#include <fstream>
#include <random>
#include <sstream>
#include <string>

#include "dcol/ad/compiled_tape.hpp"
#include "dcol/ad/function.hpp"
#include "dcol/models/shuttle_problems.hpp"
#include "tape_functions.hpp"

namespace {

using dcol::ad::AdOptions;
using dcol::ad::VectorFunction;

struct Derivatives {
  Eigen::VectorXd out, jac, hess;
};

Derivatives derivatives(const VectorFunction& f, const Eigen::VectorXd& z,
                        const Eigen::VectorXd& weights) {
  auto ws = f.make_workspace();
  Derivatives d{Eigen::VectorXd(f.num_outputs()), Eigen::VectorXd(f.jacobian_pattern().size()),
                Eigen::VectorXd(f.hessian_pattern().size())};
  f.jacobian(ws, z.data(), d.out.data(), d.jac.data());
  f.hessian(ws, z.data(), weights.data(), d.hess.data());
  return d;
}

// Bit for bit: -0 differs from +0, and a NaN equals the same NaN.
bool same_bits(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  return a.size() == b.size() &&
         std::memcmp(a.data(), b.data(), sizeof(double) * static_cast<std::size_t>(a.size())) == 0;
}

// The compiled and the interpreted tape of f agree exactly at random points in [-r, r]^n.
template <class F>
void expect_compiled_equals_interpreted(const char* name, int n, int m, F f, double r) {
  const VectorFunction compiled = dcol::ad::make_ad_function(name, n, m, f);
  const VectorFunction interpreted =
      dcol::ad::make_ad_function(name, n, m, f, AdOptions{true, false});
  ASSERT_TRUE(compiled.compiled()) << name << ": no compiled tape registered";
  ASSERT_TRUE(interpreted.taped());
  EXPECT_FALSE(interpreted.compiled());
  std::mt19937 rng(n);
  std::uniform_real_distribution<double> u(-r, r);
  for (int trial = 0; trial < 10; ++trial) {
    Eigen::VectorXd z(n), w(m);
    for (int i = 0; i < n; ++i) z[i] = u(rng);
    for (int i = 0; i < m; ++i) w[i] = u(rng);
    const Derivatives a = derivatives(compiled, z, w), b = derivatives(interpreted, z, w);
    EXPECT_TRUE(same_bits(a.out, b.out)) << name << " outputs at " << z.transpose();
    EXPECT_TRUE(same_bits(a.jac, b.jac)) << name << " Jacobian at " << z.transpose();
    EXPECT_TRUE(same_bits(a.hess, b.hess)) << name << " Hessian at " << z.transpose();
  }
}

TEST(CompiledTape, EveryOperationEqualsTheInterpreter) {
  expect_compiled_equals_interpreted("all operations", 5, 8, dcol::test::AllOperations{}, 0.9);
}

TEST(CompiledTape, ShuttleArmEqualsTheInterpreter) {
  expect_compiled_equals_interpreted("shuttle arm", 16, 12,
                                     dcol::test::ShuttlePoint{dcol::models::ShuttleArm()}, 1.0);
}

TEST(CompiledTape, RowsOf4And16And32EqualTheInterpreter) {
  expect_compiled_equals_interpreted("branching", 2, 2, dcol::test::Branching{}, 0.9);
  expect_compiled_equals_interpreted("windows 13", 13, 14, dcol::test::SlidingWindows<13>{}, 0.9);
  expect_compiled_equals_interpreted("windows 27", 27, 28, dcol::test::SlidingWindows<27>{}, 0.9);
}

// Branching's tape was recorded at a point with z0 > 0 and z0 < z1 (or the reverse); across the
// branch the compiled tape's guards fail and the duals answer, as for an interpreted tape.
TEST(CompiledTape, AcrossARecordedBranchTheDualsAnswer) {
  const VectorFunction compiled =
      dcol::ad::make_ad_function("branching", 2, 2, dcol::test::Branching{});
  const VectorFunction duals =
      dcol::ad::make_ad_function("branching", 2, 2, dcol::test::Branching{}, AdOptions{false});
  ASSERT_TRUE(compiled.compiled());
  const Eigen::Vector2d w(0.7, -1.3);
  for (const Eigen::Vector2d& z :
       {Eigen::Vector2d(0.5, 1.5), Eigen::Vector2d(-0.5, 1.5), Eigen::Vector2d(0.5, -1.5),
        Eigen::Vector2d(-0.5, -1.5), Eigen::Vector2d(1.5, 0.5)}) {
    const Derivatives a = derivatives(compiled, z, w), b = derivatives(duals, z, w);
    EXPECT_TRUE(a.out.isApprox(b.out, 1e-14)) << z.transpose();
    EXPECT_TRUE(a.jac.isApprox(b.jac, 1e-14)) << z.transpose();
    EXPECT_TRUE(a.hess.isApprox(b.hess, 1e-14)) << z.transpose();
  }
}

// A Hessian from the memo of a Jacobian at the same point equals one computed afresh, bit for bit,
// in another workspace; at another point the memo is ignored; and it is really read.
TEST(CompiledTape, MemoOfAJacobianServesTheHessianAtItsPointOnly) {
  const VectorFunction f = dcol::ad::make_ad_function(
      "shuttle arm", 16, 12, dcol::test::ShuttlePoint{dcol::models::ShuttleArm()});
  ASSERT_TRUE(f.compiled());
  ASSERT_GT(f.memo_size(), 0);
  EXPECT_EQ(dcol::ad::make_ad_function("shuttle arm", 16, 12,
                                       dcol::test::ShuttlePoint{dcol::models::ShuttleArm()},
                                       AdOptions{true, false})
                .memo_size(),
            0);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::VectorXd z(16), other(16), w(12);
  for (int i = 0; i < 16; ++i) z[i] = u(rng), other[i] = u(rng);
  for (int i = 0; i < 12; ++i) w[i] = u(rng);
  const Derivatives at_z = derivatives(f, z, w), at_other = derivatives(f, other, w);

  std::vector<double> memo(f.memo_size());
  auto jacobian_ws = f.make_workspace(), hessian_ws = f.make_workspace();
  Eigen::VectorXd out(12), jac(f.jacobian_pattern().size()), hess(f.hessian_pattern().size());
  f.jacobian(jacobian_ws, z.data(), out.data(), jac.data(), memo.data());
  EXPECT_TRUE(same_bits(jac, at_z.jac));
  f.hessian(hessian_ws, z.data(), w.data(), hess.data(), memo.data());
  EXPECT_TRUE(same_bits(hess, at_z.hess));
  f.hessian(hessian_ws, other.data(), w.data(), hess.data(), memo.data());
  EXPECT_TRUE(same_bits(hess, at_other.hess));

  // Values and packed rows follow the flag and z: spoiling them changes the Hessian at z.
  for (std::size_t i = 1 + 16; i < memo.size(); ++i) memo[i] *= 2.0;
  auto fresh_ws = f.make_workspace();
  f.hessian(fresh_ws, z.data(), w.data(), hess.data(), memo.data());
  EXPECT_NE(hess, at_z.hess);
}

// Across a recorded branch the Jacobian comes from the duals and leaves no memo behind.
TEST(CompiledTape, NoMemoAcrossARecordedBranch) {
  const VectorFunction f = dcol::ad::make_ad_function("branching", 2, 2, dcol::test::Branching{});
  const VectorFunction duals =
      dcol::ad::make_ad_function("branching", 2, 2, dcol::test::Branching{}, AdOptions{false});
  ASSERT_TRUE(f.compiled());
  const Eigen::Vector2d w(0.7, -1.3);
  for (const Eigen::Vector2d& z : {Eigen::Vector2d(0.5, 1.5), Eigen::Vector2d(-0.5, 1.5),
                                   Eigen::Vector2d(0.5, -1.5), Eigen::Vector2d(-0.5, -1.5)}) {
    std::vector<double> memo(f.memo_size(), 0.0);
    auto ws = f.make_workspace();
    Eigen::VectorXd out(2), jac(f.jacobian_pattern().size()), hess(f.hessian_pattern().size());
    f.jacobian(ws, z.data(), out.data(), jac.data(), memo.data());
    f.hessian(ws, z.data(), w.data(), hess.data(), memo.data());
    const Derivatives expected = derivatives(duals, z, w);
    EXPECT_TRUE(jac.isApprox(expected.jac, 1e-14)) << z.transpose();
    EXPECT_TRUE(hess.isApprox(expected.hess, 1e-14)) << z.transpose();
  }
}

std::string file_text(const std::string& path) {
  std::ifstream file(path);
  std::stringstream text;
  text << file.rdbuf();
  return text.str();
}

// If this fails after a change to the model or the tape: build the target write_tapes.
TEST(CompiledTape, ShippedShuttleArmSweepsAreCurrentAndUsed) {
  const std::string shipped = file_text(DCOL_SOURCE_DIR "/src/models/shuttle_arm_tape.cpp");
  ASSERT_FALSE(shipped.empty());
  EXPECT_EQ(dcol::models::shuttle_arm_tape_source(), shipped)
      << "src/models/shuttle_arm_tape.cpp is stale: build the target write_tapes";
  const dcol::ocp::Problem problem = dcol::models::shuttle_min_energy(
      dcol::models::ShuttleArm(), dcol::models::ShuttleProblemOptions());
  EXPECT_TRUE(problem.phase(0).dynamics().compiled());
  // The model read from the shipped parameter file is the same model.
  const dcol::ocp::Problem from_file = dcol::models::shuttle_min_time(
      dcol::models::ShuttleArm(dcol::models::load_shuttle_arm_parameters(
          DCOL_SOURCE_DIR "/data/models/shuttle_arm.yaml")),
      dcol::models::ShuttleProblemOptions());
  EXPECT_TRUE(from_file.phase(0).dynamics().compiled());
}

TEST(CompiledTape, OtherParametersAreInterpreted) {
  dcol::models::ShuttleArmParameters parameters;
  parameters.satellite_mass *= 1.5;
  const dcol::ocp::Problem problem = dcol::models::shuttle_min_energy(
      dcol::models::ShuttleArm(parameters), dcol::models::ShuttleProblemOptions());
  EXPECT_TRUE(problem.phase(0).dynamics().taped());
  EXPECT_FALSE(problem.phase(0).dynamics().compiled());
}

TEST(CompiledTape, LookupNeedsFingerprintWidthAndSize) {
  const VectorFunction f =
      dcol::ad::make_ad_function("windows 13", 13, 14, dcol::test::SlidingWindows<13>{});
  const std::string source = f.tape_source("windows 13");
  const std::string key = "fingerprint ";
  const std::size_t at = source.find(key);
  ASSERT_NE(at, std::string::npos);
  const std::uint64_t fingerprint = std::stoull(source.substr(at + key.size()));
  const std::size_t nodes_at = source.find(" nodes, ");
  const int nodes = std::stoi(source.substr(source.rfind("// ", nodes_at) + 3));
  const dcol::ad::CompiledTape* found = dcol::ad::find_compiled_tape(fingerprint, 16, nodes);
  ASSERT_NE(found, nullptr);
  EXPECT_EQ(found->width, 16);
  EXPECT_EQ(dcol::ad::find_compiled_tape(fingerprint, 32, nodes), nullptr);
  EXPECT_EQ(dcol::ad::find_compiled_tape(fingerprint, 16, nodes + 1), nullptr);
  EXPECT_EQ(dcol::ad::find_compiled_tape(fingerprint + 1, 16, nodes), nullptr);
}

// A file written for another version of the sweeps is not used.
TEST(CompiledTape, LookupNeedsTheCurrentFormat) {
  dcol::ad::CompiledTape old_format;
  old_format.fingerprint = 12345;
  old_format.format = dcol::ad::kCompiledTapeFormat - 1;
  old_format.width = 4;
  old_format.nodes = 3;
  dcol::ad::register_compiled_tape(old_format);
  EXPECT_EQ(dcol::ad::find_compiled_tape(12345, 4, 3), nullptr);
  dcol::ad::CompiledTape current = old_format;
  current.format = dcol::ad::kCompiledTapeFormat;
  current.fingerprint = 12346;
  dcol::ad::register_compiled_tape(current);
  EXPECT_NE(dcol::ad::find_compiled_tape(12346, 4, 3), nullptr);
}

}  // namespace
