// Scalar-generic vocabulary of the analytic distances: Vector3<T>, value() for branching, and
// the structural-dependence declaration that keeps traced sparsity patterns branch-independent.
//
// The distances are piecewise smooth: they branch on values (which face is nearest, inside or
// outside), and each branch reads only some inputs. The tracer (ad/tracer.hpp) finds patterns by
// running a function at a few nominal points, so a branch taken there would decide the pattern.
// declare_dependence() adds, for the tracer only, every input to the result's dependencies and
// every input pair to the Hessian pattern; for double and the dual numbers it does nothing.
#pragma once

#include <type_traits>

#include <Eigen/Core>

#include "dcol/ad/tracer.hpp"
#include "dcol/ad/value.hpp"

namespace dcol::geometry {

template <class T>
using Vector3 = Eigen::Matrix<T, 3, 1>;

namespace detail {

template <class T, class... Vectors>
inline void declare_dependence(T& result, const Vectors&... inputs) {
  if constexpr (std::is_same_v<T, ad::Tracer>) {
    T sum(0.0);
    ((sum += inputs[0] + inputs[1] + inputs[2]), ...);
    result += 0.0 * (sum * sum);
  } else {
    (static_cast<void>(inputs), ...);
    static_cast<void>(result);
  }
}

}  // namespace detail
}  // namespace dcol::geometry
