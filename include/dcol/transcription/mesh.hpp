// A mesh of one phase: nodes on the normalised time interval [0, 1], strictly increasing, first 0
// and last 1. Absolute time is t = t0 + tau (tf - t0), so free times leave the mesh fixed.
#pragma once

#include "dcol/core/types.hpp"

namespace dcol::transcription {

class Mesh {
 public:
  Mesh() : Mesh(uniform(10)) {}
  explicit Mesh(VectorXd nodes);
  static Mesh uniform(int intervals);

  int intervals() const { return static_cast<int>(nodes_.size()) - 1; }
  const VectorXd& nodes() const { return nodes_; }
  double node(int k) const { return nodes_[k]; }
  double width(int k) const { return nodes_[k + 1] - nodes_[k]; }
  double midpoint(int k) const { return 0.5 * (nodes_[k] + nodes_[k + 1]); }
  // The interval containing tau (clamped to the mesh).
  int interval_of(double tau) const;
  // The same nodes, bit for bit (then solutions on the two meshes correspond entry by entry).
  bool operator==(const Mesh& other) const {
    return nodes_.size() == other.nodes_.size() && nodes_ == other.nodes_;
  }
  bool operator!=(const Mesh& other) const { return !(*this == other); }

 private:
  VectorXd nodes_;
};

}  // namespace dcol::transcription
