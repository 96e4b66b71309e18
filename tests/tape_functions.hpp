// Functions that exercise the tape: every recorded operation, tangent supports at every offset
// of a row's chunks, a recorded branch, and the shuttle-arm model. Shared by test_tape and
// test_compiled_tape (whose compiled sweeps of them write_test_tapes writes at build time).
#pragma once

#include <algorithm>
#include <cmath>

#include "dcol/core/types.hpp"
#include "dcol/models/shuttle_arm.hpp"

namespace dcol::test {

// Every operation the tape records, with constants on either side.
struct AllOperations {
  template <class T>
  void operator()(const VecIn<T>& z, VecOut<T>& out) const {
    using std::acos;
    using std::asin;
    using std::atan;
    using std::atan2;
    using std::ceil;
    using std::cos;
    using std::cosh;
    using std::exp;
    using std::log;
    using std::pow;
    using std::sin;
    using std::sinh;
    using std::sqrt;
    using std::tan;
    using std::tanh;
    const T a = z[0], b = z[1], c = z[2], d = z[3], e = z[4];
    out[0] = a * b + sin(c) * exp(d) - b / (2.0 + a * a) + 0.0 * e;
    out[1] = sqrt(1.0 + c * c) * log(2.0 + b * b) + pow(a * a + 1.0, 1.5) - 3.0 / (1.0 + d * d);
    out[2] = atan2(a, b + 3.0) + tanh(c * d) + asin(0.3 * a) + acos(0.2 * d) + atan(b * c);
    out[3] = sinh(0.5 * a) * cosh(0.3 * b) + tan(0.4 * c) + pow(2.0, d) + pow(1.5 + a * a, b);
    // Integer and negative exponents and a base other than 2, which a compiler could fold.
    out[3] += pow(1.2 + a * a, 2.0) * pow(1.1 + b * b, -1.0) + pow(1.3 + c * c, 3.0) +
              pow(1.4 + d * d, 4.0) + pow(3.0, c) + ceil(2.0 * a) * d;
    out[4] = atan2(2.0, a * e + 3.0) + atan2(b * c, -1.5) + 1.0 * (a - 0.0) - (0.0 - e);
    T acc = a;
    acc += b;
    acc -= 0.5 * c;
    acc *= d;
    acc /= (2.0 + b * b);
    acc = -acc * -1.0 + abs(e) * c + (e * e) / e + (a / 4.0) * (c - c);
    out[5] = acc - (1.0 - a) + (2.0 * b) / 3.0 + floor(3.0 * a) * b;
    out[6] = 4.0;  // constant
    out[7] = e;    // an input
  }
};

// Intermediate values that depend on every run of consecutive inputs, of every length and at
// every offset, so that their tangents' supports start and end inside and across the tape's
// chunks of rows; and one output that depends on all inputs.
template <int N>
struct SlidingWindows {
  template <class T>
  void operator()(const VecIn<T>& z, VecOut<T>& out) const {
    using std::cos;
    using std::sin;
    for (int i = 0; i < N; ++i) out[i] = T(0.0);
    T all = T(1.0);
    for (int first = 0; first < N; ++first) {
      T window = z[first];
      for (int last = first + 1; last < N && last < first + 6; ++last) {
        window = window * z[last] + sin(z[last] - z[first]);
        out[(first + last) % N] += cos(window) / (2.0 + window * window);
      }
      all = all * (1.0 + 0.1 * z[first]);
    }
    out[N] = all;
  }
};

// Branches on its input: the tape records the branch it saw and must not be used on the other.
struct Branching {
  template <class T>
  void operator()(const VecIn<T>& z, VecOut<T>& out) const {
    out[0] = z[0] > 0.0 ? z[0] * z[0] * z[1] : -z[0] * z[0] * z[0] * z[1];
    using std::max;
    out[1] = max(z[0], z[1]) * z[1];
  }
};

// The shuttle-arm dynamics with the optimal-control layer's point layout z = [x, u, t].
struct ShuttlePoint {
  // Only the model's own capacity is compiled for the duals (a build-time saving).
  static constexpr int kAdCapacity = dcol::models::ShuttleArm::kAdCapacity;
  dcol::models::ShuttleArm arm;
  template <class T>
  void operator()(const VecIn<T>& z, VecOut<T>& out) const {
    const VecIn<T> x(z.data(), 12), u(z.data() + 12, 3), p(z.data() + 15, 0);
    arm(x, u, p, z[15], out);
  }
};

}  // namespace dcol::test
