// libdcol_pardiso's Pardiso 4 entry points, called as Ipopt's loader calls them: opened by path,
// the functions looked up by name, the upper triangle by rows, 1-based.
#include <dlfcn.h>
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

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
  int wrong_type = 11, error = 0;
  init_(pt_, &wrong_type, &solver_, iparm_, dparm_, &error);
  EXPECT_NE(error, 0) << "only real symmetric indefinite matrices (mtype -2)";
}

}  // namespace
