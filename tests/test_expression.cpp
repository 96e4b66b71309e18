// The expression language: values against hand-written C++, precedence, number formats,
// folding, definitions, derivatives through make_ad_function against finite differences, every
// error with its message, non-finite diagnosis, and a fuzz run over mutated texts.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <random>
#include <string>
#include <typeinfo>
#include <vector>

#include "dcol/ad/function.hpp"
#include "dcol/io/expression.hpp"

namespace {

using dcol::io::ExpressionCompiler;
using dcol::io::ExpressionError;
using dcol::io::ExpressionProgram;
using Origin = ExpressionError::Origin;

constexpr double kPi = 3.14159265358979323846;

ExpressionCompiler xyz() {
  ExpressionCompiler c(3);
  c.add_input("x", 0);
  c.add_input("y", 1);
  c.add_input("z", 2);
  return c;
}

std::vector<double> run(const ExpressionProgram& p, const std::vector<double>& in) {
  std::vector<double> out(p.num_outputs()), registers(p.num_registers());
  p.evaluate(in.data(), out.data(), registers.data());
  return out;
}

double value_of(const std::string& text, double x, double y, double z) {
  return run(xyz().compile({text}), {x, y, z})[0];
}

// Compiles `text` against x, y, z and returns the error it must raise.
ExpressionError error_of(const ExpressionCompiler& c, const std::string& text) {
  try {
    c.compile({text});
  } catch (const ExpressionError& e) {
    return e;
  }
  ADD_FAILURE() << "no error for '" << text << "'";
  return ExpressionError(Origin::kOutput, 0, "", text, 0, 0, "");
}
ExpressionError error_of(const std::string& text) {
  return error_of(xyz(), text);
}

std::string message_of(const std::function<void()>& declare) {
  try {
    declare();
  } catch (const ExpressionError& e) {
    EXPECT_EQ(e.origin(), Origin::kDeclaration);
    return e.what();
  }
  ADD_FAILURE() << "declaration did not throw";
  return "";
}

using Reference = std::function<double(double, double, double)>;
struct Case {
  const char* text;
  Reference reference;
};

void expect_cases(const std::vector<Case>& cases, const std::vector<std::vector<double>>& points) {
  for (const auto& point : points) {
    for (const Case& c : cases) {
      const double expected = c.reference(point[0], point[1], point[2]);
      const double actual = value_of(c.text, point[0], point[1], point[2]);
      EXPECT_DOUBLE_EQ(actual, expected)
          << c.text << " at " << point[0] << ", " << point[1] << ", " << point[2];
    }
  }
}

TEST(Expression, EveryOperatorAndFunctionMatchesCpp) {
  // asin and acos take x, log and sqrt take z: the points keep each in its domain.
  const std::vector<Case> cases = {
      {"x + y", [](double x, double y, double) { return x + y; }},
      {"x - y", [](double x, double y, double) { return x - y; }},
      {"x * y", [](double x, double y, double) { return x * y; }},
      {"x / y", [](double x, double y, double) { return x / y; }},
      {"z ^ y", [](double, double y, double z) { return std::pow(z, y); }},
      {"z ^ 2.5", [](double, double, double z) { return std::pow(z, 2.5); }},
      {"2 ^ y", [](double, double y, double) { return std::pow(2.0, y); }},
      {"y ^ 3", [](double, double y, double) { return y * y * y; }},
      {"y ^ -2", [](double, double y, double) { return 1.0 / (y * y); }},
      {"x ^ 0", [](double, double, double) { return 1.0; }},
      {"x ^ 1", [](double x, double, double) { return x; }},
      {"-x", [](double x, double, double) { return -x; }},
      {"+x", [](double x, double, double) { return x; }},
      {"2 + x", [](double x, double, double) { return 2 + x; }},
      {"x - 2", [](double x, double, double) { return x - 2; }},
      {"2 - x", [](double x, double, double) { return 2 - x; }},
      {"3 * x", [](double x, double, double) { return 3 * x; }},
      {"x / 3", [](double x, double, double) { return x / 3; }},
      {"3 / x", [](double x, double, double) { return 3 / x; }},
      {"sin(y)", [](double, double y, double) { return std::sin(y); }},
      {"cos(y)", [](double, double y, double) { return std::cos(y); }},
      {"tan(y)", [](double, double y, double) { return std::tan(y); }},
      {"asin(x)", [](double x, double, double) { return std::asin(x); }},
      {"acos(x)", [](double x, double, double) { return std::acos(x); }},
      {"atan(y)", [](double, double y, double) { return std::atan(y); }},
      {"atan2(y, x)", [](double x, double y, double) { return std::atan2(y, x); }},
      {"exp(y)", [](double, double y, double) { return std::exp(y); }},
      {"log(z)", [](double, double, double z) { return std::log(z); }},
      {"sqrt(z)", [](double, double, double z) { return std::sqrt(z); }},
      {"abs(y)", [](double, double y, double) { return std::abs(y); }},
      {"min(x, y)", [](double x, double y, double) { return std::min(x, y); }},
      {"max(x, y)", [](double x, double y, double) { return std::max(x, y); }},
      {"pow(z, y)", [](double, double y, double z) { return std::pow(z, y); }},
      {"pow(y, 2)", [](double, double y, double) { return y * y; }},
      {"sinh(y)", [](double, double y, double) { return std::sinh(y); }},
      {"cosh(y)", [](double, double y, double) { return std::cosh(y); }},
      {"tanh(y)", [](double, double y, double) { return std::tanh(y); }},
      {"pi", [](double, double, double) { return kPi; }},
      {"2*pi*x", [](double x, double, double) { return 2 * kPi * x; }},
      {"atan2(1, x) + min(2, y) - max(y, -1)",
       [](double x, double y, double) {
         return std::atan2(1.0, x) + std::min(2.0, y) - std::max(y, -1.0);
       }},
  };
  expect_cases(cases, {{0.7, -0.4, 1.3}, {-0.2, 1.9, 0.05}, {0.95, -2.5, 7.5}});
}

TEST(Expression, PrecedenceAndAssociativity) {
  const std::vector<Case> cases = {
      {"-x^2", [](double x, double, double) { return -(x * x); }},
      {"-2^2", [](double, double, double) { return -4.0; }},
      {"(-2)^2", [](double, double, double) { return 4.0; }},
      {"2^3^2", [](double, double, double) { return 512.0; }},
      {"z^x^2", [](double x, double, double z) { return std::pow(z, x * x); }},
      {"x^-1", [](double x, double, double) { return 1.0 / x; }},
      {"2^-1", [](double, double, double) { return 0.5; }},
      {"-x^-2", [](double x, double, double) { return -(1.0 / (x * x)); }},
      {"z^2^-1", [](double, double, double z) { return std::pow(z, 0.5); }},
      {"x*y^2", [](double x, double y, double) { return x * (y * y); }},
      {"x*y^2*z", [](double x, double y, double z) { return x * (y * y) * z; }},
      {"x/y*z", [](double x, double y, double z) { return x / y * z; }},
      {"x/y/z", [](double x, double y, double z) { return x / y / z; }},
      {"x - y - z", [](double x, double y, double z) { return x - y - z; }},
      {"x - (y - z)", [](double x, double y, double z) { return x - (y - z); }},
      {"1 + 2 * 3", [](double, double, double) { return 7.0; }},
      {"(1 + 2) * 3", [](double, double, double) { return 9.0; }},
      {"x + y * z", [](double x, double y, double z) { return x + y * z; }},
      {"x - -y", [](double x, double y, double) { return x + y; }},
      {"--x", [](double x, double, double) { return x; }},
      {"-+-x", [](double x, double, double) { return x; }},
      {"2*-x", [](double x, double, double) { return -2 * x; }},
      {"-x*y", [](double x, double y, double) { return -(x * y); }},
      {"x^2/y^2", [](double x, double y, double) { return (x * x) / (y * y); }},
      {"2^x*3", [](double x, double, double) { return std::pow(2.0, x) * 3; }},
      // Shared operands, whose results overwrite a register in place.
      {"(x + 1)*(x + 1)", [](double x, double, double) { return (x + 1) * (x + 1); }},
      {"(y - x)/(y - x)", [](double, double, double) { return 1.0; }},
      {"(x*y) - (x*y)^2", [](double x, double y, double) { return x * y - (x * y) * (x * y); }},
      {"sin(x)^2 + cos(x)^2",
       [](double x, double, double) {
         return std::sin(x) * std::sin(x) + std::cos(x) * std::cos(x);
       }},
  };
  expect_cases(cases, {{0.7, -0.4, 1.3}, {-1.6, 2.2, 0.4}});
}

TEST(Expression, NumberFormats) {
  const std::vector<std::pair<const char*, double>> numbers = {
      {"1", 1.0},
      {"1.5", 1.5},
      {".5", 0.5},
      {"1e-3", 1e-3},
      {"2.5E+4", 2.5e4},
      {"3E2", 300.0},
      {"1.", 1.0},
      {"1.e2", 100.0},
      {"007", 7.0},
      {"0.000125", 1.25e-4},
      {"12345.678e-2", 123.45678},
      {"1e-400", 0.0},
      {"1.7976931348623157e308", 1.7976931348623157e308}};
  for (const auto& [text, expected] : numbers) {
    EXPECT_EQ(value_of(text, 0, 0, 0), expected) << text;
    EXPECT_EQ(value_of(std::string("x*") + text, 1, 0, 0), expected) << text;
  }
  EXPECT_EQ(value_of("2e1*x", 0.5, 0, 0), 10.0);
  EXPECT_EQ(value_of("  x\t+\n1 ", 0.5, 0, 0), 1.5);
}

// Texts with X, Y, Z in place of the variables; substituting exactly representable numbers
// for them must fold to one constant equal, bit for bit, to evaluating with the variables.
TEST(Expression, ConstantFoldingDoesNotChangeValues) {
  const std::vector<std::string> templates = {
      "sin(X)*exp(Y)/(1 + X^2) - atan2(Y, X) + X^3 + 2^X",
      "sqrt(Z)*log(Z + 1) - tanh(Y)*cosh(X)/sinh(Z) + abs(Y)^1.5",
      "(X - 2)*(2 - Y)/(Z/3) + 3/X - Z^-3 + pow(Z, Y) + acos(X) * asin(Y)",
      "min(X, Y) - max(Y, Z)*tan(X) + atan(Z) + -X^2 + (-Y)^4 + pi*Z",
      "X*1 + 1*Y + Z/1 + X*(-1) + 0 + Y - 0 + 0 - Z + X^1 + Z^0",
  };
  const double x = 0.75, y = -0.375, z = 1.25;
  auto substitute = [&](std::string s) {
    const std::pair<char, const char*> table[] = {
        {'X', "(0.75)"}, {'Y', "(-0.375)"}, {'Z', "(1.25)"}};
    for (const auto& [from, to] : table) {
      for (std::size_t at = s.find(from); at != std::string::npos; at = s.find(from)) {
        s.replace(at, 1, to);
      }
    }
    return s;
  };
  auto variables = [](std::string s) {
    for (char& ch : s) {
      if (ch == 'X') ch = 'x';
      if (ch == 'Y') ch = 'y';
      if (ch == 'Z') ch = 'z';
    }
    return s;
  };
  for (const std::string& t : templates) {
    const ExpressionProgram folded = xyz().compile({substitute(t)});
    EXPECT_EQ(folded.num_instructions(), 1) << t;  // a single constant
    const double variable = run(xyz().compile({variables(t)}), {x, y, z})[0];
    EXPECT_EQ(run(folded, {0, 0, 0})[0], variable) << t;
  }
  // Partially constant: the constant part folds, the rest stays.
  const ExpressionProgram p = xyz().compile({"sin(1)*cos(2) + x"});
  EXPECT_EQ(p.num_instructions(), 2);  // load x, add the folded constant
  EXPECT_EQ(run(p, {0.5, 0, 0})[0], std::sin(1.0) * std::cos(2.0) + 0.5);
}

TEST(Expression, DefinitionsAreSharedAndComputedOnce) {
  ExpressionCompiler c(3);
  c.add_input("x", 0);
  c.add_input("y", 1);
  c.add_input("z", 2);
  c.add_constant("k", 2.5);
  c.add_definition("s", "sin(x)*cos(y)");
  c.add_definition("q", "k*s + z");
  c.add_definition("unused", "exp(x)*log(z)");
  const ExpressionProgram p = c.compile({"s + q^2", "s*q", "k"}, {"a", "b", "c"});
  EXPECT_EQ(p.num_inputs(), 3);
  EXPECT_EQ(p.num_outputs(), 3);
  EXPECT_EQ(p.output_names(), (std::vector<std::string>{"a", "b", "c"}));
  // x, y, z, sin, cos, *, k*s, +z, q^2, +, s*q, the constant k: each once.
  EXPECT_EQ(p.num_instructions(), 12);
  EXPECT_LT(p.num_registers(), p.num_instructions());  // registers are reused
  const double x = 0.3, y = -1.1, z = 0.8;
  const double s = std::sin(x) * std::cos(y), q = 2.5 * s + z;
  const std::vector<double> out = run(p, {x, y, z});
  EXPECT_DOUBLE_EQ(out[0], s + q * q);
  EXPECT_DOUBLE_EQ(out[1], s * q);
  EXPECT_EQ(out[2], 2.5);
  // The same definitions serve another program; only what it uses is compiled.
  const ExpressionProgram only_q = c.compile({"q"});
  EXPECT_EQ(only_q.num_instructions(), 8);
  EXPECT_DOUBLE_EQ(run(only_q, {x, y, z})[0], q);
}

TEST(Expression, ProgramIsTheFunctorAndRegistersAreReusable) {
  ExpressionCompiler c = xyz();
  const ExpressionProgram p = c.compile({"x*y - z", "exp(x) + y^2"});
  const ExpressionProgram small = c.compile({"x + 1"});
  std::vector<double> registers(std::max(p.num_registers(), small.num_registers()));
  const double in[3] = {0.2, 0.4, -0.6};
  double out[2], out_small[1];
  p.evaluate(in, out, registers.data());
  small.evaluate(in, out_small, registers.data());
  EXPECT_DOUBLE_EQ(out[0], 0.2 * 0.4 + 0.6);
  EXPECT_DOUBLE_EQ(out[1], std::exp(0.2) + 0.16);
  EXPECT_DOUBLE_EQ(out_small[0], 1.2);
  Eigen::VectorXd z(3), f(2);
  z << 0.2, 0.4, -0.6;
  dcol::VecIn<double> zin(z.data(), 3);
  dcol::VecOut<double> fout(f.data(), 2);
  p(zin, fout);
  EXPECT_EQ(f[0], out[0]);
  EXPECT_EQ(f[1], out[1]);
  dcol::VecOut<double> wrong(f.data(), 1);
  EXPECT_THROW(p(zin, wrong), dcol::InputError);
}

// Central differences of a VectorFunction, for checking its exact derivatives.
struct Derivatives {
  Eigen::MatrixXd jacobian;
  Eigen::MatrixXd hessian;  // of w . f, full symmetric
};

Derivatives exact(const dcol::ad::VectorFunction& f, const Eigen::VectorXd& z,
                  const Eigen::VectorXd& w) {
  auto ws = f.make_workspace();
  Derivatives d{Eigen::MatrixXd::Zero(f.num_outputs(), f.num_inputs()),
                Eigen::MatrixXd::Zero(f.num_inputs(), f.num_inputs())};
  std::vector<double> out(f.num_outputs()), jac(f.jacobian_pattern().size()),
      hess(f.hessian_pattern().size());
  f.jacobian(ws, z.data(), out.data(), jac.data());
  f.hessian(ws, z.data(), w.data(), hess.data());
  for (std::size_t k = 0; k < jac.size(); ++k) {
    d.jacobian(f.jacobian_pattern()[k].row, f.jacobian_pattern()[k].col) = jac[k];
  }
  for (std::size_t k = 0; k < hess.size(); ++k) {
    const auto [r, c] = f.hessian_pattern()[k];
    d.hessian(r, c) = d.hessian(c, r) = hess[k];
  }
  return d;
}

Derivatives finite_differences(const dcol::ad::VectorFunction& f, const Eigen::VectorXd& z,
                               const Eigen::VectorXd& w) {
  auto ws = f.make_workspace();
  const int n = f.num_inputs(), m = f.num_outputs();
  auto eval = [&](const Eigen::VectorXd& at) {
    Eigen::VectorXd out(m);
    f.eval(ws, at.data(), out.data());
    return out;
  };
  Derivatives d{Eigen::MatrixXd(m, n), Eigen::MatrixXd(n, n)};
  const double h = 1e-6;
  for (int j = 0; j < n; ++j) {
    Eigen::VectorXd zp = z, zm = z;
    zp[j] += h;
    zm[j] -= h;
    d.jacobian.col(j) = (eval(zp) - eval(zm)) / (2 * h);
  }
  const double h2 = 1e-4;
  for (int r = 0; r < n; ++r) {
    for (int c = 0; c < n; ++c) {
      auto at = [&](double dr, double dc) {
        Eigen::VectorXd p = z;
        p[r] += dr;
        p[c] += dc;
        return w.dot(eval(p));
      };
      d.hessian(r, c) = (at(h2, h2) - at(h2, -h2) - at(-h2, h2) + at(-h2, -h2)) / (4 * h2 * h2);
    }
  }
  return d;
}

void expect_derivatives_match(const dcol::ad::VectorFunction& f, unsigned seed, double low,
                              double high) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(low, high), uw(-1.5, 1.5);
  for (int trial = 0; trial < 5; ++trial) {
    Eigen::VectorXd z(f.num_inputs()), w(f.num_outputs());
    for (int i = 0; i < z.size(); ++i) z[i] = u(rng);
    for (int i = 0; i < w.size(); ++i) w[i] = uw(rng);
    const Derivatives a = exact(f, z, w), fd = finite_differences(f, z, w);
    for (int i = 0; i < a.jacobian.rows(); ++i) {
      for (int j = 0; j < a.jacobian.cols(); ++j) {
        EXPECT_NEAR(a.jacobian(i, j), fd.jacobian(i, j), 1e-6 * (1 + std::abs(fd.jacobian(i, j))))
            << f.name() << " J(" << i << "," << j << ") trial " << trial;
      }
    }
    for (int r = 0; r < a.hessian.rows(); ++r) {
      for (int c = 0; c < a.hessian.cols(); ++c) {
        EXPECT_NEAR(a.hessian(r, c), fd.hessian(r, c), 2e-5 * (1 + std::abs(fd.hessian(r, c))))
            << f.name() << " H(" << r << "," << c << ") trial " << trial;
      }
    }
  }
}

// The cart-pole of the expression test, written in C++.
struct CartPole {
  template <class T>
  void operator()(const dcol::VecIn<T>& z, dcol::VecOut<T>& out) const {
    using std::cos;
    using std::sin;
    const T s = sin(z[1]), c = cos(z[1]), den = 1.0 + 0.1 * (s * s);
    out[0] = z[2];
    out[1] = z[3];
    out[2] = (z[4] + 0.1 * s * (0.5 * (z[3] * z[3]) + 9.81 * c)) / den;
    out[3] = (-z[4] * c - 0.1 * 0.5 * (z[3] * z[3]) * c * s - 1.1 * 9.81 * s) / (0.5 * den);
  }
};

TEST(Expression, CartPoleDerivativesMatchFiniteDifferences) {
  ExpressionCompiler c(5);
  const char* inputs[] = {"pos", "theta", "v", "omega", "u"};
  for (int i = 0; i < 5; ++i) c.add_input(inputs[i], i);
  c.add_constant("mc", 1.0);
  c.add_constant("mp", 0.1);
  c.add_constant("l", 0.5);
  c.add_constant("g", 9.81);
  c.add_definition("s", "sin(theta)");
  c.add_definition("c", "cos(theta)");
  c.add_definition("den", "mc + mp*s^2");
  c.add_definition("xdd", "(u + mp*s*(l*omega^2 + g*c)) / den");
  c.add_definition("tdd", "(-u*c - mp*l*omega^2*c*s - (mc + mp)*g*s) / (l*den)");
  const ExpressionProgram p = c.compile({"v", "omega", "xdd", "tdd"});
  const auto f = dcol::ad::make_ad_function("cartpole", p.num_inputs(), p.num_outputs(), p);
  // Structure: nothing depends on the position; v and omega are linear.
  for (const auto& e : f.jacobian_pattern()) EXPECT_NE(e.col, 0);
  EXPECT_EQ(f.jacobian_pattern().size(), 8u);  // v; omega; xdd, tdd of theta, omega, u
  for (const auto& e : f.hessian_pattern()) {
    EXPECT_NE(e.row, 0);
    EXPECT_NE(e.row, 2);
  }
  expect_derivatives_match(f, 11, -2.0, 2.0);

  // Against the same model in C++ through the same AD: equal to rounding.
  const auto g = dcol::ad::make_ad_function("cartpole_cpp", 5, 4, CartPole{});
  Eigen::VectorXd z(5), w(4);
  z << 0.3, 0.8, -0.2, 1.4, 2.0;
  w << 0.5, -1.0, 2.0, 0.7;
  const Derivatives a = exact(f, z, w), b = exact(g, z, w);
  EXPECT_LT((a.jacobian - b.jacobian).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT((a.hessian - b.hessian).cwiseAbs().maxCoeff(), 1e-11);
}

TEST(Expression, EveryFunctionDifferentiatesLikeFiniteDifferences) {
  ExpressionCompiler c(4);
  c.add_input("x", 0);
  c.add_input("y", 1);
  c.add_input("z", 2);
  c.add_input("w", 3);
  const ExpressionProgram p = c.compile({
      "x*y + sin(z)*exp(w) - y/(2 + x^2)",
      "sqrt(1 + z^2)*log(2 + y^2) + pow(x^2 + 1, 1.5) - 3/(1 + w^2)",
      "atan2(x, y + 3) + tanh(z*w) + asin(0.3*x) + acos(0.2*w) + atan(y*z)",
      "sinh(0.5*x)*cosh(0.3*y) + tan(0.4*z) + 2^w + (1.5 + x^2)^y",
      "abs(x - 3) + min(x, y)*max(z, w) + (x^2 + 1)^-2 + (z^2 + 1)^0.5 - pi*w + (x^2 + 0.5)^y^2",
      "-x^3*y^4 + (w - z)^5 / 7 - 1/(y^2 + 2)^3",
      "(x + y)*(x + y) + (z - w)/(z - w + 3) + (x*w)^2/(x*w)",
  });
  const auto f = dcol::ad::make_ad_function("kitchen", 4, p.num_outputs(), p);
  expect_derivatives_match(f, 5, 0.2, 1.4);
  expect_derivatives_match(f, 6, -1.4, -0.2);
}

TEST(Expression, IntegerPowersHaveExactDerivativesAtZero) {
  ExpressionCompiler c(2);
  c.add_input("x", 0);
  c.add_input("y", 1);
  const ExpressionProgram p = c.compile({"x^2", "x^3", "y^-2", "x^2*y^2"});
  const auto f = dcol::ad::make_ad_function("powers", 2, 4, p);
  Eigen::VectorXd z(2);
  z << 0.0, 2.0;
  for (int i = 0; i < 4; ++i) {
    Eigen::VectorXd w = Eigen::VectorXd::Zero(4);
    w[i] = 1.0;
    const Derivatives d = exact(f, z, w);
    ASSERT_TRUE(d.jacobian.allFinite());
    ASSERT_TRUE(d.hessian.allFinite());
    if (i == 0) {
      EXPECT_EQ(d.jacobian(0, 0), 0.0);
      EXPECT_EQ(d.hessian(0, 0), 2.0);
    }
    if (i == 1) {
      EXPECT_EQ(d.jacobian(1, 0), 0.0);
      EXPECT_EQ(d.hessian(0, 0), 0.0);
    }
    if (i == 2) {
      EXPECT_DOUBLE_EQ(d.jacobian(2, 1), -0.25);
      EXPECT_DOUBLE_EQ(d.hessian(1, 1), 6.0 / 16.0);
    }
    if (i == 3) {
      EXPECT_EQ(d.hessian(0, 0), 8.0);  // 2 y^2
    }
  }
  // Negative bases are fine with integer exponents.
  EXPECT_EQ(value_of("x^3", -2.0, 0, 0), -8.0);
  EXPECT_EQ(value_of("(x - 1)^-1", -1.0, 0, 0), -0.5);
}

TEST(Expression, SparsityFollowsTheExpressions) {
  const ExpressionProgram p = xyz().compile({"x*y", "sin(z)", "3*x + 2", "abs(y) + max(x, z)"});
  const auto f = dcol::ad::make_ad_function("sparse", 3, 4, p);
  const dcol::SparsityPattern jac = {{0, 0}, {0, 1}, {1, 2}, {2, 0}, {3, 0}, {3, 1}, {3, 2}};
  const dcol::SparsityPattern hess = {{1, 0}, {2, 2}};
  EXPECT_EQ(f.jacobian_pattern(), jac);
  EXPECT_EQ(f.hessian_pattern(), hess);
}

TEST(ExpressionError, SyntaxErrorsNameTheColumnAndWhatWasExpected) {
  struct Expected {
    const char* text;
    int column;
    const char* fragment;
  };
  const Expected cases[] = {
      {"sin(x) * (y + 2", 16, "expected ')' at column 16, found the end of the expression"},
      {"(x + y", 7, "to close the '(' at column 1"},
      {"x + * y", 5, "expected a number, a name or '(' at column 5, found '*'"},
      {"x + y)", 6, "unmatched ')' at column 6"},
      {"2 x", 3, "multiplication needs an explicit '*'"},
      {"x # y", 3, "unexpected character '#' at column 3"},
      {"1e+ x", 1, "malformed number '1e+' at column 1: expected digits after 'e'"},
      {"x + 1e999", 5, "number '1e999' at column 5 is too large"},
      {"x ** 2", 3, "'**' at column 3 is not an operator; write '^' for powers"},
      {"atan2(x y)", 9, "expected ',' or ')' at column 9 in the arguments of 'atan2'"},
      {"sin x", 1, "function 'sin' at column 1 needs its arguments in parentheses: sin(x)"},
      {"x, y", 2, "unexpected ',' at column 2"},
      {"max(x,)", 7, "expected a number, a name or '(' at column 7, found ')'"},
      {"x +", 4, "found the end of the expression"},
      {"x + é", 5, "unexpected character 'é' at column 5"},
  };
  for (const Expected& c : cases) {
    const ExpressionError e = error_of(c.text);
    EXPECT_EQ(e.column(), c.column) << c.text;
    EXPECT_EQ(e.line(), 1) << c.text;
    EXPECT_NE(e.reason().find(c.fragment), std::string::npos) << c.text << ": " << e.reason();
    EXPECT_EQ(e.origin(), Origin::kOutput);
    EXPECT_EQ(e.index(), 0);
    EXPECT_EQ(e.expression(), c.text);
  }
  const ExpressionError empty = error_of("   ");
  EXPECT_EQ(empty.column(), 0);
  EXPECT_NE(empty.reason().find("empty"), std::string::npos);
}

TEST(ExpressionError, MessageShowsTheTextWithACaret) {
  const ExpressionError e = error_of("x + * y");
  EXPECT_EQ(std::string(e.what()),
            "output 0: expected a number, a name or '(' at column 5, found '*'\n"
            "  x + * y\n"
            "      ^");
  // Tabs are kept under the caret so that it lines up.
  EXPECT_EQ(std::string(error_of("\tx + )").what()).substr(std::string("output 0: ").size()),
            "expected a number, a name or '(' at column 6, found ')'\n  \tx + )\n  \t    ^");
  // A multi-line text reports line and column and shows only the offending line.
  const ExpressionError m = error_of("x +\n  y * (z\n  - 1");
  EXPECT_EQ(m.line(), 3);
  EXPECT_EQ(m.column(), 6);
  EXPECT_NE(std::string(m.what()).find("at line 3, column 6"), std::string::npos);
  EXPECT_NE(std::string(m.what()).find("\n    - 1\n       ^"), std::string::npos) << m.what();
  // A trailing newline, as YAML block scalars leave, does not make a text multi-line.
  EXPECT_NE(error_of("x + (\n").reason().find("at column 6"), std::string::npos);
}

TEST(ExpressionError, UnknownNamesListTheKnownOnesAndSuggestTheNearest) {
  ExpressionCompiler c(2);
  c.add_input("x", 0);
  c.add_input("theta", 1);
  c.add_constant("g", 9.81);
  const ExpressionError e = error_of(c, "2*thta + g");
  EXPECT_EQ(e.column(), 3);
  EXPECT_EQ(
      e.reason(),
      "unknown name 'thta' at column 3 (did you mean 'theta'?); known names: x, theta, g, pi");
  const ExpressionError far = error_of(c, "velocity");
  EXPECT_EQ(far.reason().find("did you mean"), std::string::npos);
  EXPECT_NE(far.reason().find("known names: x, theta, g, pi"), std::string::npos);
  EXPECT_NE(error_of(c, "Theta").reason().find("did you mean 'theta'?"), std::string::npos);
  EXPECT_NE(error_of(c, "tehta").reason().find("did you mean 'theta'?"), std::string::npos);

  const ExpressionError fn = error_of(c, "x + sn(theta)");
  EXPECT_EQ(fn.column(), 5);
  EXPECT_NE(fn.reason().find("unknown function 'sn' at column 5 (did you mean 'sin'?)"),
            std::string::npos);
  EXPECT_NE(fn.reason().find("known functions: sin, cos, tan"), std::string::npos);
  EXPECT_NE(error_of(c, "theta(2)").reason().find("'theta' at column 1 is not a function"),
            std::string::npos);
  EXPECT_NE(error_of(c, "pi(2)").reason().find("'pi' at column 1 is not a function"),
            std::string::npos);
}

TEST(ExpressionError, WrongArgumentCounts) {
  EXPECT_EQ(error_of("1 + atan2(x)").reason(),
            "function atan2(y, x) at column 5 takes 2 arguments, got 1");
  EXPECT_EQ(error_of("sin(x, y)").reason(), "function sin(x) at column 1 takes 1 argument, got 2");
  EXPECT_EQ(error_of("max()").reason(), "function max(a, b) at column 1 takes 2 arguments, got 0");
  EXPECT_EQ(error_of("pow(x, y, z)").reason(),
            "function pow(a, b) at column 1 takes 2 arguments, got 3");
}

TEST(ExpressionError, DefinitionsMayUseOnlyEarlierDefinitions) {
  ExpressionCompiler c(1);
  c.add_input("x", 0);
  c.add_definition("a", "x + 1");
  c.add_definition("b", "2*c - a");
  c.add_definition("c", "a^2");
  try {
    c.compile({"x"});
    FAIL() << "expected an error";
  } catch (const ExpressionError& e) {
    EXPECT_EQ(e.origin(), Origin::kDefinition);
    EXPECT_EQ(e.index(), 1);
    EXPECT_EQ(e.name(), "b");
    EXPECT_EQ(e.column(), 3);
    EXPECT_EQ(e.reason(),
              "'c' at column 3 is defined after 'b'; a definition may use only inputs, "
              "constants and earlier definitions");
    EXPECT_EQ(std::string(e.what()).rfind("definition 'b': 'c' at column 3", 0), 0u);
  }

  ExpressionCompiler self(1);
  self.add_input("x", 0);
  self.add_definition("a", "x + a");
  EXPECT_EQ(error_of(self, "x").reason(), "definition 'a' refers to itself at column 5");

  // Unknown names in a definition list only what it may use, and unused definitions are
  // checked too.
  ExpressionCompiler later(1);
  later.add_input("x", 0);
  later.add_definition("first", "x");
  later.add_definition("second", "frist + y");
  later.add_definition("third", "x");
  const ExpressionError e = error_of(later, "x");
  EXPECT_EQ(e.name(), "second");
  EXPECT_EQ(e.reason(),
            "unknown name 'frist' at column 1 (did you mean 'first'?); known names: x, first, pi");
}

TEST(ExpressionError, OutputErrorsNameTheOutput) {
  try {
    xyz().compile({"x", "y +"}, {"xdot", "ydot"});
    FAIL() << "expected an error";
  } catch (const ExpressionError& e) {
    EXPECT_EQ(e.origin(), Origin::kOutput);
    EXPECT_EQ(e.index(), 1);
    EXPECT_EQ(e.name(), "ydot");
    EXPECT_EQ(std::string(e.what()).rfind("output 'ydot': ", 0), 0u);
  }
  EXPECT_THROW(xyz().compile({"x", "y"}, {"one"}), ExpressionError);
}

TEST(ExpressionError, DeclarationErrors) {
  ExpressionCompiler c(3);
  c.add_input("x", 0);
  c.add_constant("g", 9.81);
  c.add_definition("d", "x*g");
  EXPECT_EQ(message_of([&] { c.add_constant("x", 1.0); }),
            "duplicate name 'x': already declared as an input (slot 0)");
  EXPECT_EQ(message_of([&] { c.add_input("g", 1); }),
            "duplicate name 'g': already declared as a constant");
  EXPECT_EQ(message_of([&] { c.add_definition("d", "1"); }),
            "duplicate name 'd': already declared as a definition");
  EXPECT_EQ(message_of([&] { c.add_input("y", 0); }), "input 'y': slot 0 is already named 'x'");
  EXPECT_EQ(message_of([&] { c.add_input("y", 3); }),
            "input 'y': slot 3 is out of range; the slots are 0 to 2");
  EXPECT_EQ(message_of([&] { c.add_input("sin", 1); }),
            "'sin' is reserved for the built-in function sin(x)");
  EXPECT_EQ(message_of([&] { c.add_constant("pi", 3.0); }),
            "'pi' is reserved for the built-in constant");
  EXPECT_NE(message_of([&] { c.add_definition("2x", "x"); }).find("'2x' is not a valid name"),
            std::string::npos);
  EXPECT_NE(message_of([&] { c.add_input("x.y", 1); }).find("'x.y' is not a valid name"),
            std::string::npos);
  EXPECT_EQ(message_of([&] { c.add_constant("h", std::nan("")); }),
            "constant 'h' must be finite, got nan");
  // A rejected declaration leaves the compiler as it was.
  c.add_input("y", 1);
  EXPECT_DOUBLE_EQ(run(c.compile({"d + y"}), {2.0, 1.0, 0.0})[0], 2.0 * 9.81 + 1.0);
  EXPECT_THROW(ExpressionCompiler(-1), ExpressionError);
}

TEST(ExpressionError, NestingIsBounded) {
  const std::string deep = std::string(5000, '(') + "x" + std::string(5000, ')');
  EXPECT_NE(error_of(deep).reason().find("nested too deeply"), std::string::npos);
  EXPECT_NE(error_of(std::string(5000, '-') + "x").reason().find("nested too deeply"),
            std::string::npos);
  const std::string fine = std::string(150, '(') + "x" + std::string(150, ')');
  EXPECT_EQ(value_of(fine, 0.25, 0, 0), 0.25);
  // Long flat chains are loops, not recursion.
  std::string sum = "x";
  for (int i = 0; i < 20000; ++i) sum += " + x";
  EXPECT_EQ(value_of(sum, 1.0, 0, 0), 20001.0);
}

TEST(Expression, DiagnoseFindsTheFirstNonFiniteDefinitionAndItsCause) {
  ExpressionCompiler c(2);
  c.add_input("x", 0);
  c.add_input("y", 1);
  c.add_definition("r", "x - 1");
  c.add_definition("l", "y + log(r)");
  c.add_definition("m", "2*l");
  c.add_definition("never", "sqrt(-x)");
  const ExpressionProgram p = c.compile({"m * y", "1/y", "atan(1/x)"}, {"first", "", "third"});
  Eigen::Vector2d point(0.5, 2.0);
  auto d = p.diagnose(point);
  ASSERT_TRUE(d.has_value());
  EXPECT_EQ(d->kind, ExpressionProgram::NonFinite::Kind::kDefinition);
  EXPECT_EQ(d->name, "l");
  EXPECT_EQ(d->index, 1);
  EXPECT_TRUE(std::isnan(d->value));
  EXPECT_EQ(d->cause, "log(-0.5) at column 5 of definition 'l'");
  EXPECT_EQ(d->message(), "definition 'l' is nan: log(-0.5) at column 5 of definition 'l'");

  point << 2.0, 0.0;  // only 1/y fails; the unused sqrt(-x) is not blamed
  d = p.diagnose(point);
  ASSERT_TRUE(d.has_value());
  EXPECT_EQ(d->kind, ExpressionProgram::NonFinite::Kind::kOutput);
  EXPECT_EQ(d->index, 1);
  EXPECT_EQ(d->message(), "output 1 is inf: 1 / 0 at column 2 of output 1");

  point << 0.0, 1.0;  // log(-1) again, not the masked 1/x inside atan
  d = p.diagnose(point);
  ASSERT_TRUE(d.has_value());
  EXPECT_EQ(d->name, "l");

  point << 2.0, 1.0;
  EXPECT_FALSE(p.diagnose(point).has_value());
  point << 0.0, 1.0;
  const ExpressionProgram masked = c.compile({"atan(1/x)"});
  EXPECT_FALSE(masked.diagnose(point).has_value());  // 1/x is inf, but atan of it is finite

  point << std::nan(""), 1.0;
  d = p.diagnose(point);
  ASSERT_TRUE(d.has_value());
  EXPECT_EQ(d->message(), "input 'x' is nan");

  const ExpressionProgram overflow = c.compile({"x * 1e300 * 1e300"});
  point << 2.0, 1.0;
  d = overflow.diagnose(point);
  ASSERT_TRUE(d.has_value());
  EXPECT_EQ(d->cause, "2e+300 * 1e+300 at column 11 of output 0");
  EXPECT_THROW(p.diagnose(Eigen::Vector3d(1, 2, 3)), dcol::InputError);
}

// Random texts near the language: generated, then mutated. Each must compile or raise an
// ExpressionError; what compiles must evaluate, differentiate and diagnose consistently.
class Fuzzer {
 public:
  explicit Fuzzer(unsigned seed) : rng_(seed) {}

  std::string text() {
    const int kind = pick(10);
    if (kind == 0) return noise();
    std::string s = expression(0);
    const int mutations = pick(4);
    for (int i = 0; i < mutations; ++i) mutate(s);
    return s;
  }

 private:
  int pick(int n) { return std::uniform_int_distribution<int>(0, n - 1)(rng_); }

  std::string number() {
    static const char* forms[] = {"1", "2.5", ".5", "1e-3", "2.5E+4", "0", "3.", "1e2", "0.1"};
    return forms[pick(9)];
  }
  std::string name() {
    static const char* names[] = {"x", "y", "z", "k", "d", "pi", "xx", "q", "sin"};
    return names[pick(9)];
  }
  std::string expression(int depth) {
    if (depth > 5) return pick(2) ? number() : name();
    switch (pick(9)) {
      case 0:
        return number();
      case 1:
        return name();
      case 2:
        return "-" + expression(depth + 1);
      case 3:
        return "(" + expression(depth + 1) + ")";
      case 4:
      case 5: {
        static const char* ops[] = {" + ", " - ", "*", "/", "^"};
        return expression(depth + 1) + ops[pick(5)] + expression(depth + 1);
      }
      default: {
        static const char* functions[] = {"sin",   "cos", "tan",  "asin", "acos", "atan",
                                          "atan2", "exp", "log",  "sqrt", "abs",  "min",
                                          "max",   "pow", "sinh", "cosh", "tanh", "foo"};
        std::string s = std::string(functions[pick(18)]) + "(" + expression(depth + 1);
        const int more = pick(3);
        for (int i = 0; i < more; ++i) s += ", " + expression(depth + 1);
        return s + ")";
      }
    }
  }
  char any_character() {
    static const std::string alphabet = "0123456789.eE+-*/^(),xyzkd_ \t\n#$;=!\"\\";
    if (pick(20) == 0) return static_cast<char>(pick(256) - 128);
    return alphabet[pick(static_cast<int>(alphabet.size()))];
  }
  std::string noise() {
    std::string s;
    const int n = pick(30);
    for (int i = 0; i < n; ++i) s += any_character();
    return s;
  }
  void mutate(std::string& s) {
    if (s.empty()) {
      s += any_character();
      return;
    }
    const auto at = static_cast<std::size_t>(pick(static_cast<int>(s.size())));
    switch (pick(5)) {
      case 0:
        s.erase(at, 1);
        break;
      case 1:
        s.insert(s.begin() + static_cast<std::ptrdiff_t>(at), any_character());
        break;
      case 2:
        s[at] = any_character();
        break;
      case 3:
        s.resize(at);
        break;
      default:
        s.insert(at, s.substr(0, at));
    }
  }

  std::mt19937 rng_;
};

TEST(Expression, FuzzedTextsCompileOrRaiseExpressionError) {
  ExpressionCompiler c(3);
  c.add_input("x", 0);
  c.add_input("y", 1);
  c.add_input("z", 2);
  c.add_constant("k", 0.5);
  c.add_definition("d", "x*y + k");
  Fuzzer fuzz(20240611);
  int compiled = 0, rejected = 0;
  const std::vector<double> point = {0.3, -0.7, 1.9};
  for (int i = 0; i < 4000; ++i) {
    const std::string text = fuzz.text();
    try {
      const ExpressionProgram p = c.compile({text});
      ++compiled;
      const double v = run(p, point)[0];
      const auto d = p.diagnose(Eigen::Map<const Eigen::VectorXd>(point.data(), 3));
      EXPECT_EQ(d.has_value(), !std::isfinite(v)) << text;
      if (compiled % 20 == 0) {
        const auto f = dcol::ad::make_ad_function("fuzz", 3, 1, p);
        auto ws = f.make_workspace();
        std::vector<double> out(1), jac(f.jacobian_pattern().size());
        f.jacobian(ws, point.data(), out.data(), jac.data());
        // Dual numbers divide by multiplying with a reciprocal: equal up to rounding.
        EXPECT_EQ(std::isfinite(out[0]), std::isfinite(v)) << text;
        if (std::isfinite(v)) {
          EXPECT_NEAR(out[0], v, 1e-12 * (1 + std::abs(v))) << text;
        }
      }
    } catch (const ExpressionError& e) {
      ++rejected;
      EXPECT_EQ(e.origin(), Origin::kOutput) << text;
      EXPECT_FALSE(e.reason().empty()) << text;
      EXPECT_GE(e.column(), 0) << text;
      EXPECT_LE(e.column(), static_cast<int>(text.size()) + 1) << text;
      if (e.column() > 0) {
        EXPECT_NE(std::string(e.what()).find('^', std::string(e.what()).find('\n')),
                  std::string::npos)
            << text;
      }
    } catch (const std::exception& e) {
      ADD_FAILURE() << "'" << text << "' raised " << typeid(e).name() << ": " << e.what();
    }
  }
  // Both outcomes must be common, or the fuzzing explores nothing.
  EXPECT_GT(compiled, 400);
  EXPECT_GT(rejected, 400);
}

}  // namespace
