#include "dcol/transcription/mesh.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "dcol/core/error.hpp"
#include "dcol/transcription/scheme.hpp"

namespace dcol::transcription {

Mesh::Mesh(VectorXd nodes) : nodes_(std::move(nodes)) {
  if (nodes_.size() < 2) throw InputError("a mesh needs at least one interval");
  if (nodes_[0] != 0.0 || nodes_[nodes_.size() - 1] != 1.0) {
    throw InputError("mesh nodes must start at 0 and end at 1");
  }
  for (Index k = 1; k < nodes_.size(); ++k) {
    if (!(nodes_[k] > nodes_[k - 1])) {
      throw InputError("mesh nodes must increase strictly (at node " + std::to_string(k) + ")");
    }
  }
}

Mesh Mesh::uniform(int intervals) {
  if (intervals < 1) {
    throw InputError("a mesh needs at least one interval (got " + std::to_string(intervals) + ")");
  }
  VectorXd nodes = VectorXd::LinSpaced(intervals + 1, 0.0, 1.0);
  nodes[intervals] = 1.0;
  return Mesh(std::move(nodes));
}

int Mesh::interval_of(double tau) const {
  const double* begin = nodes_.data();
  const double* end = begin + nodes_.size();
  const int k = static_cast<int>(std::upper_bound(begin, end, tau) - begin) - 1;
  return std::clamp(k, 0, intervals() - 1);
}

const char* to_string(Scheme scheme) {
  switch (scheme) {
    case Scheme::kTrapezoidal:
      return "trapezoidal";
    case Scheme::kHermiteSimpsonSeparated:
      return "hermite-simpson";
    case Scheme::kHermiteSimpsonCompressed:
      return "hermite-simpson-compressed";
  }
  return "unknown";
}

Scheme parse_scheme(const std::string& name) {
  if (name == "trapezoidal") return Scheme::kTrapezoidal;
  if (name == "hermite-simpson" || name == "hermite-simpson-separated") {
    return Scheme::kHermiteSimpsonSeparated;
  }
  if (name == "hermite-simpson-compressed") return Scheme::kHermiteSimpsonCompressed;
  throw InputError("unknown scheme '" + name +
                   "' (known: trapezoidal, hermite-simpson, hermite-simpson-compressed)");
}

}  // namespace dcol::transcription
