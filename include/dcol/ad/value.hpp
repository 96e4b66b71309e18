// value(x): the plain double inside a scalar, for code templated on the scalar type that must
// branch on values (piecewise functions: min/max choices, region tests).
//
// The AD scalars (Dual, Dual2, Tracer) provide their own value() next to their definitions; this
// header adds the overload for double. Bring it in with `using dcol::ad::value;` and call
// value(x) unqualified, so argument-dependent lookup finds the AD overloads as well.
#pragma once

namespace dcol::ad {

inline double value(double x) {
  return x;
}

}  // namespace dcol::ad
