// Adapters from the user's function signatures to VectorFunction's single input vector.
//
// The signatures a user writes, each once as a template on the scalar type T:
//   point functions (dynamics, path constraints): f(x, u, p, t, out)
//   Lagrange integrand:                          T L(x, u, p, t)
//   boundary functions:                          b(t0, x0, tf, xf, p, out)
//   Mayer cost:                                  T M(t0, x0, tf, xf, p)
//   linkage between phases a and b:              l(xf_a, tf_a, x0_b, t0_b, p, out)
// where x, u, p, x0, xf are `const VecIn<T>&`, times are `const T&`, out is `VecOut<T>&`.
// Input layouts of the wrapped VectorFunctions:
//   point:    [x (nx), u (nu), p (np), t]
//   boundary: [t0, x0 (nx), tf, xf (nx), p (np)]
//   linkage:  [xf_a (nx_a), tf_a, x0_b (nx_b), t0_b, p (np)]
#pragma once

#include <string>
#include <utility>

#include "dcol/ad/function.hpp"

namespace dcol::ocp {

template <class F>
struct PointAdapter {
  static constexpr int kAdCapacity = ad::detail::CapacityHint<F>::value;
  F f;
  int nx, nu, np;
  template <class T>
  void operator()(const VecIn<T>& z, VecOut<T>& out) const {
    const VecIn<T> x(z.data(), nx), u(z.data() + nx, nu), p(z.data() + nx + nu, np);
    const T& t = z.data()[nx + nu + np];
    f(x, u, p, t, out);
  }
};

template <class F>
struct ScalarPointAdapter {
  static constexpr int kAdCapacity = ad::detail::CapacityHint<F>::value;
  F f;
  int nx, nu, np;
  template <class T>
  void operator()(const VecIn<T>& z, VecOut<T>& out) const {
    const VecIn<T> x(z.data(), nx), u(z.data() + nx, nu), p(z.data() + nx + nu, np);
    const T& t = z.data()[nx + nu + np];
    out[0] = f(x, u, p, t);
  }
};

template <class F>
struct BoundaryAdapter {
  static constexpr int kAdCapacity = ad::detail::CapacityHint<F>::value;
  F f;
  int nx, np;
  template <class T>
  void operator()(const VecIn<T>& z, VecOut<T>& out) const {
    const T* d = z.data();
    const VecIn<T> x0(d + 1, nx), xf(d + 2 + nx, nx), p(d + 2 + 2 * nx, np);
    f(d[0], x0, d[1 + nx], xf, p, out);
  }
};

template <class F>
struct ScalarBoundaryAdapter {
  static constexpr int kAdCapacity = ad::detail::CapacityHint<F>::value;
  F f;
  int nx, np;
  template <class T>
  void operator()(const VecIn<T>& z, VecOut<T>& out) const {
    const T* d = z.data();
    const VecIn<T> x0(d + 1, nx), xf(d + 2 + nx, nx), p(d + 2 + 2 * nx, np);
    out[0] = f(d[0], x0, d[1 + nx], xf, p);
  }
};

template <class F>
struct LinkageAdapter {
  static constexpr int kAdCapacity = ad::detail::CapacityHint<F>::value;
  F f;
  int nx_a, nx_b, np;
  template <class T>
  void operator()(const VecIn<T>& z, VecOut<T>& out) const {
    const T* d = z.data();
    const VecIn<T> xf_a(d, nx_a), x0_b(d + nx_a + 1, nx_b), p(d + nx_a + nx_b + 2, np);
    f(xf_a, d[nx_a], x0_b, d[nx_a + 1 + nx_b], p, out);
  }
};

template <class F>
ad::VectorFunction make_point_function(std::string name, int nx, int nu, int np, int outputs, F f) {
  return ad::make_ad_function(std::move(name), nx + nu + np + 1, outputs,
                              PointAdapter<F>{std::move(f), nx, nu, np});
}

template <class F>
ad::VectorFunction make_scalar_point_function(std::string name, int nx, int nu, int np, F f) {
  return ad::make_ad_function(std::move(name), nx + nu + np + 1, 1,
                              ScalarPointAdapter<F>{std::move(f), nx, nu, np});
}

template <class F>
ad::VectorFunction make_boundary_function(std::string name, int nx, int np, int outputs, F f) {
  return ad::make_ad_function(std::move(name), 2 * nx + np + 2, outputs,
                              BoundaryAdapter<F>{std::move(f), nx, np});
}

template <class F>
ad::VectorFunction make_scalar_boundary_function(std::string name, int nx, int np, F f) {
  return ad::make_ad_function(std::move(name), 2 * nx + np + 2, 1,
                              ScalarBoundaryAdapter<F>{std::move(f), nx, np});
}

template <class F>
ad::VectorFunction make_linkage_function(std::string name, int nx_a, int nx_b, int np, int outputs,
                                         F f) {
  return ad::make_ad_function(std::move(name), nx_a + nx_b + np + 2, outputs,
                              LinkageAdapter<F>{std::move(f), nx_a, nx_b, np});
}

}  // namespace dcol::ocp
