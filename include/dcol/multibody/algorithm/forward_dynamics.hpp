// Forward dynamics of a floating-base tree without gravity: a = M(q)^-1 (tau - c(q, v)), by the
// composite rigid body algorithm and a Cholesky (L D L^T) factorization in Data. tau's base part
// is an external wrench on the base (force, moment about its origin, base axes); zero for a
// free-floating system.
#pragma once

#include "dcol/multibody/algorithm/crba.hpp"
#include "dcol/multibody/algorithm/rnea.hpp"
#include "dcol/multibody/data.hpp"
#include "dcol/multibody/ldlt.hpp"
#include "dcol/multibody/model.hpp"

namespace dcol::multibody {

// data.ddq = dv/dt; q of size nq, v and tau of size nv.
template <class T>
const VectorX<T>& forward_dynamics(const Model& model, Data<T>& data, const ConstVectorRef<T>& q,
                                   const ConstVectorRef<T>& v, const ConstVectorRef<T>& tau) {
  detail::check_size("tau", model.nv(), tau.size());
  crba(model, data, q);
  nonlinear_effects(model, data, q, v);
  const Index nv = model.nv();
  data.factor = data.mass_matrix;
  detail::ldlt_factor(data.factor, data.factor_inverse_diagonal, nv);
  data.ddq = tau - data.nonlinear_effects;
  detail::ldlt_solve(data.factor, data.factor_inverse_diagonal, nv, data.ddq);
  return data.ddq;
}

}  // namespace dcol::multibody
