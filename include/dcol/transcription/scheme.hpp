// The collocation schemes.
//  - kTrapezoidal: states and controls at the nodes, trapezoidal defects; states quadratic and
//    controls linear between nodes. Second order.
//  - kHermiteSimpsonSeparated: states and controls at nodes and interval midpoints; Simpson and
//    Hermite interpolation defects; states cubic, controls quadratic. Fourth order.
//  - kHermiteSimpsonCompressed: DIRCOL's scheme: states and controls at the nodes only, the
//    midpoint state from the Hermite cubic, controls linear. Fourth order.
#pragma once

#include <string>

namespace dcol::transcription {

enum class Scheme { kTrapezoidal, kHermiteSimpsonSeparated, kHermiteSimpsonCompressed };

const char* to_string(Scheme scheme);
// Accepts "trapezoidal", "hermite-simpson" (separated), "hermite-simpson-compressed";
// throws InputError otherwise.
Scheme parse_scheme(const std::string& name);
inline bool has_midpoints(Scheme s) {
  return s != Scheme::kTrapezoidal;
}
inline int scheme_order(Scheme s) {
  return s == Scheme::kTrapezoidal ? 2 : 4;
}

}  // namespace dcol::transcription
