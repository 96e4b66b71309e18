// libdcol_pardiso's Pardiso 4 entry points, called as Ipopt's loader calls them: opened by path,
// the functions looked up by name, the upper triangle by rows, 1-based.
#include <dlfcn.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <utility>
#include <vector>

#include "dcol/core/thread_pool.hpp"
#include "dcol/linalg/kkt_forecast.hpp"

namespace {

using Init = void (*)(void**, const int*, const int*, int*, double*, int*);
using Call = void (*)(void**, const int*, const int*, const int*, const int*, const int*,
                      const double*, const int*, const int*, const int*, const int*, int*,
                      const int*, double*, double*, int*, double*);

struct Library {
  void* handle = dlopen(DCOL_PARDISO_LIBRARY, RTLD_NOW);
  ~Library() {
    if (handle != nullptr) dlclose(handle);
  }
};

// [2 1 0 0; 1 0 3 0; 0 3 -1 1; 0 0 1 4], tridiagonal: leading minors 2, -1, -17, -67, so the
// pivots 2, -1/2, 17, 67/17 and the inertia (3, 1).
struct Matrix {
  int n = 4;
  std::vector<int> ia{1, 3, 5, 7, 8};
  std::vector<int> ja{1, 2, 2, 3, 3, 4, 4};
  std::vector<double> a{2.0, 1.0, 0.0, 3.0, -1.0, 1.0, 4.0};
};

class PardisoInterface : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_NE(lib_.handle, nullptr) << dlerror();
    ASSERT_NE(dlsym(lib_.handle, "pardiso_ipopt_newinterface"), nullptr);
    init_ = reinterpret_cast<Init>(dlsym(lib_.handle, "pardisoinit"));
    call_ = reinterpret_cast<Call>(dlsym(lib_.handle, "pardiso"));
    ASSERT_NE(init_, nullptr);
    ASSERT_NE(call_, nullptr);
    int error = 1;
    init_(pt_, &mtype_, &solver_, iparm_, dparm_, &error);
    ASSERT_EQ(error, 0);
    iparm_[5] = 1;  // as Ipopt: the solution replaces the right-hand side
  }
  void TearDown() override {
    if (call_ != nullptr) run(-1, nullptr, 0);
  }
  int run(int phase, double* b, int nrhs, const double* values = nullptr) {
    int error = 0;
    const int maxfct = 1, mnum = 1, msglvl = 0, perm = 0;
    std::vector<double> x(static_cast<size_t>(m_.n) * std::max(1, nrhs));
    call_(pt_, &maxfct, &mnum, &mtype_, &phase, &m_.n, values ? values : m_.a.data(), m_.ia.data(),
          m_.ja.data(), &perm, &nrhs, iparm_, &msglvl, b, x.data(), &error, dparm_);
    return error;
  }

  Library lib_;
  Init init_ = nullptr;
  Call call_ = nullptr;
  void* pt_[64] = {};
  int iparm_[64] = {};
  double dparm_[64] = {};
  int mtype_ = -2, solver_ = 0;
  Matrix m_;
};

TEST_F(PardisoInterface, FactorisesReportsInertiaAndSolvesTwoRightHandSides) {
  ASSERT_EQ(run(11, nullptr, 0), 0);
  ASSERT_EQ(run(22, nullptr, 0), 0);
  EXPECT_EQ(iparm_[21], 3);
  EXPECT_EQ(iparm_[22], 1);
  EXPECT_EQ(iparm_[13], 0);
  // A x = b for x = (1, 2, 3, 4) and x = (-1, 0, 1, 0), stored one after the other.
  const double x1[4] = {1, 2, 3, 4}, x2[4] = {-1, 0, 1, 0};
  auto times_a = [](const double* x, double* out) {
    out[0] = 2 * x[0] + x[1];
    out[1] = x[0] + 3 * x[2];
    out[2] = 3 * x[1] - x[2] + x[3];
    out[3] = x[2] + 4 * x[3];
  };
  std::vector<double> b(8);
  times_a(x1, b.data());
  times_a(x2, b.data() + 4);
  ASSERT_EQ(run(33, b.data(), 2), 0);
  for (int i = 0; i < 4; ++i) {
    EXPECT_NEAR(b[i], x1[i], 1e-12);
    EXPECT_NEAR(b[4 + i], x2[i], 1e-12);
  }
}

TEST_F(PardisoInterface, SingularNaNAndMisuseAreErrors) {
  ASSERT_EQ(run(11, nullptr, 0), 0);
  std::vector<double> b(4, 1.0);
  EXPECT_NE(run(33, b.data(), 1), 0) << "a solve before any factorisation must fail";
  std::vector<double> singular{1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0};  // only A(1,1) nonzero
  EXPECT_EQ(run(22, nullptr, 0, singular.data()), -4);
  EXPECT_NE(run(33, b.data(), 1), 0) << "a solve after a failed factorisation must fail";
  std::vector<double> with_nan = m_.a;
  with_nan[3] = std::nan("");
  EXPECT_EQ(run(22, nullptr, 0, with_nan.data()), -1);
  EXPECT_EQ(run(22, nullptr, 0), 0);
  EXPECT_EQ(run(33, b.data(), 1), 0);
  // On a handle of its own: initialising clears the handle, which would lose this one's solver.
  void* other[64] = {};
  int wrong_type = 11, error = 0;
  init_(other, &wrong_type, &solver_, iparm_, dparm_, &error);
  EXPECT_NE(error, 0) << "only real symmetric indefinite matrices (mtype -2)";
}

// A tridiagonal system of 20 000 rows, diagonal 3, -3, 3, ... and 1 beside it: big enough that
// its factorisation outlasts the other thread's start, so that the factorisation ahead has the
// other thread to run on.
struct Chain {
  int n = 20000;
  std::vector<int> ia, ja;
  std::vector<double> a;
  Chain() {
    for (int i = 0; i < n; ++i) {
      ia.push_back(static_cast<int>(ja.size()) + 1);
      ja.push_back(i + 1);
      a.push_back(i % 2 == 0 ? 3.0 : -3.0);
      if (i + 1 < n) {
        ja.push_back(i + 2);
        a.push_back(1.0);
      }
    }
    ia.push_back(static_cast<int>(ja.size()) + 1);
  }
  // The diagonal entries' positions in `a`.
  int diagonal(int i) const { return ia[i] - 1; }
  // A x for the values `v` of the same pattern.
  std::vector<double> times(const std::vector<double>& v, const std::vector<double>& x) const {
    std::vector<double> y(n, 0.0);
    for (int i = 0; i < n; ++i) {
      for (int k = ia[i] - 1; k < ia[i + 1] - 1; ++k) {
        const int j = ja[k] - 1;
        y[i] += v[k] * x[j];
        if (j != i) y[j] += v[k] * x[i];
      }
    }
    return y;
  }
};

// With a forecast posted, the first system of an iteration after one with a shift predicts its
// shifted copy, which the other thread factorises while the caller factorises the system. A
// request whose values are the copy's (up to rounding in the shifted diagonal) gets the copy's
// factorisation, made ahead or, without the other thread, then; any other request gets its own.
class PardisoForecast : public PardisoInterface {
 protected:
  void SetUp() override {
    PardisoInterface::SetUp();
    m_.n = c_.n;
    m_.ia = c_.ia;
    m_.ja = c_.ja;
    m_.a = c_.a;
    forecast_.system_size = c_.n;
    forecast_.shifted_rows = c_.n / 2;
    forecast_.last_iteration_shift = 0.3;
  }
  // `c_.a` with the shifted diagonal moved by `shift` and then by `ulps` units in the last place.
  std::vector<double> shifted(double shift, int ulps) const {
    std::vector<double> v = c_.a;
    for (int i = 0; i < forecast_.shifted_rows; ++i) {
      double& d = v[c_.diagonal(i)];
      d += shift;
      for (int k = 0; k < ulps; ++k) d = std::nextafter(d, 10.0);
    }
    return v;
  }
  // Factorises `values`, checks the solve of A x = A (1, 2, 3, ...), and returns the inertia.
  std::pair<int, int> factorise_and_solve(const std::vector<double>& values) {
    EXPECT_EQ(run(22, nullptr, 0, values.data()), 0);
    const std::pair<int, int> inertia{iparm_[21], iparm_[22]};
    std::vector<double> x(c_.n);
    for (int i = 0; i < c_.n; ++i) x[i] = 1.0 + i % 7;
    std::vector<double> b = c_.times(values, x);
    EXPECT_EQ(run(33, b.data(), 1, values.data()), 0);
    double worst = 0.0;
    for (int i = 0; i < c_.n; ++i) worst = std::max(worst, std::abs(b[i] - x[i]));
    EXPECT_LT(worst, 1e-10);
    return inertia;
  }
  // The first system of a new iteration; true when its shifted copy was factorised ahead.
  bool first_system() {
    ++forecast_.iteration;
    const long before = forecast_.counts.factorised_ahead;
    factorise_and_solve(c_.a);
    return forecast_.counts.factorised_ahead == before + 1;
  }
  // Until the other thread takes the work ahead (it may be busy elsewhere).
  bool first_system_ahead() {
    for (int attempt = 0; attempt < 100; ++attempt) {
      if (first_system()) return true;
    }
    return false;
  }

  const Chain c_;
  dcol::linalg::KktForecast forecast_;
};

TEST_F(PardisoForecast, FactorisesThePredictedSystemAheadAndUsesItOnlyForThatSystem) {
  dcol::ThreadPool pool(2);
  forecast_.pool = &pool;
  const dcol::linalg::KktForecastScope scope(&forecast_);
  const double shift = forecast_.next_shift();
  ASSERT_DOUBLE_EQ(shift, 0.1);
  ASSERT_EQ(run(11, nullptr, 0), 0);

  ASSERT_TRUE(first_system_ahead()) << "the other thread never took the factorisation ahead";
  factorise_and_solve(shifted(shift, 0));
  EXPECT_EQ(forecast_.counts.used, 1);
  ASSERT_TRUE(first_system_ahead());
  factorise_and_solve(shifted(shift, 64));  // Ipopt's rounding of the shifted diagonal
  EXPECT_EQ(forecast_.counts.used, 2);
  ASSERT_TRUE(first_system_ahead());
  factorise_and_solve(shifted(shift, 4096));  // another shift
  EXPECT_EQ(forecast_.counts.used, 2);
  ASSERT_TRUE(first_system_ahead());
  std::vector<double> other = shifted(shift, 0);
  other[c_.diagonal(c_.n - 1)] += 0.5;  // a row outside the shifted ones
  factorise_and_solve(other);
  EXPECT_EQ(forecast_.counts.used, 2);

  // A second request in the same iteration, an iteration after one without a shift, or a system
  // of another size predicts nothing; a new analysis forgets the prediction.
  ASSERT_TRUE(first_system_ahead());
  const long predicted = forecast_.counts.predicted;
  factorise_and_solve(shifted(shift, 4096));
  factorise_and_solve(shifted(shift, 0));
  forecast_.last_iteration_shift = 0.0;
  first_system();
  forecast_.last_iteration_shift = 0.3;
  forecast_.system_size = c_.n + 1;
  first_system();
  EXPECT_EQ(forecast_.counts.predicted, predicted);
  EXPECT_EQ(forecast_.counts.used, 2);
  forecast_.system_size = c_.n;
  ASSERT_TRUE(first_system_ahead());
  ASSERT_EQ(run(11, nullptr, 0), 0);
  factorise_and_solve(shifted(shift, 0));
  EXPECT_EQ(forecast_.counts.used, 2);
}

// Without another thread the prediction is factorised when it is asked for: the same results and
// the same inertia as with it, also when the shift changes the inertia.
TEST_F(PardisoForecast, WithoutAnotherThreadThePredictionIsFactorisedWhenAskedFor) {
  forecast_.last_iteration_shift = 21.0;  // a shift of 7 turns the first half's -3 into 4
  const double shift = forecast_.next_shift();
  ASSERT_DOUBLE_EQ(shift, 7.0);
  ASSERT_EQ(run(11, nullptr, 0), 0);
  const std::pair<int, int> unshifted = factorise_and_solve(c_.a);
  const std::pair<int, int> exact = factorise_and_solve(shifted(shift, 0));
  EXPECT_NE(exact, unshifted);

  const dcol::linalg::KktForecastScope scope(&forecast_);
  ASSERT_EQ(run(11, nullptr, 0), 0);
  EXPECT_FALSE(first_system());
  EXPECT_EQ(forecast_.counts.predicted, 1);
  EXPECT_EQ(factorise_and_solve(shifted(shift, 16)), exact);
  EXPECT_EQ(forecast_.counts.used, 1);
}

}  // namespace
