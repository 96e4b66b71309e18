// Eigen aliases used across dcol, and the argument types of user functions.
//
// User functions (dynamics, path constraints, costs, boundary functions) are written once as
// templates on the scalar type T. Their vector arguments are Eigen maps over storage owned by the
// caller: `VecIn<T>` is read-only, `VecOut<T>` is written in place and must not be resized.
#pragma once

#include <Eigen/Core>

namespace dcol {

using Index = Eigen::Index;
using VectorXd = Eigen::VectorXd;
using MatrixXd = Eigen::MatrixXd;

template <class T>
using VectorX = Eigen::Matrix<T, Eigen::Dynamic, 1>;
template <class T>
using MatrixX = Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic>;

template <class T>
using VecIn = Eigen::Map<const VectorX<T>>;
template <class T>
using VecOut = Eigen::Map<VectorX<T>>;

}  // namespace dcol
