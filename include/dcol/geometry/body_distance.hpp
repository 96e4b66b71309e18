// BodyDistance: signed distances between convex shapes fixed to the bodies of a multibody model
// (body_shape.hpp), with their derivatives with respect to the model's configuration; and the
// ad::FunctionImpl that makes a list of them a path constraint of an optimal control phase.
//
// Values and signs. Pair k of shapes (A, B) gives value_k = d(A, B) - margin_k, d the signed
// distance of fcl_distance.hpp: the Euclidean distance when separated, minus the penetration depth
// when they overlap. The normal points from A toward B. A constraint value >= 0 keeps the shapes
// at least the margin apart.
//
// Configuration. q is the model's (model.hpp): base position r, base x-y-z Tait-Bryan angles phi,
// joint angles theta; size nq. A pair's distance depends only on one shape's pose relative to the
// other, i.e. on its relative coordinates: the joints on the tree path between the two bodies,
// and the base coordinates when exactly one shape is on the inertial frame (kWorldBody). The
// derivatives are structurally zero in every other coordinate, and the patterns leave them out.
//
// Routes, fixed per pair by the shapes' kinds:
//  - sphere-sphere, sphere-box, capsule-box (either order): the analytic distances, exact on both
//    sides of contact at any depth, and cheaper than FCL (a penetrating capsule-box query with
//    its gradient: 0.55 us against FCL's EPA 11 us, bench/bench_body_distance.cpp);
//  - box or mesh against box or mesh: the separating-axis test over the face normals and the
//    cross products of edge directions, which is the exact depth when they overlap; when an axis
//    separates them, FCL's GJK (which then needs no EPA);
//  - every other pair (cylinders; capsule-capsule, sphere-capsule; spheres and capsules against
//    meshes): FCL's signed_distance(), exact except where it needs EPA (fcl_distance.hpp). When
//    FCL fails (EPA not converging or returning an impossible depth), the separating-axis value
//    over the shapes' face normals, edge cross products, the line between their origins and the
//    world axes is used instead: a lower bound on the signed distance, so conservative, with its
//    gradient (approximate: the axis is held fixed).
// So evaluation does not throw for any finite configuration. A non-finite q gives NaN values,
// which the transcription reports as a failed evaluation (Ipopt then shortens its step). What no
// route can catch is an assertion inside FCL's EPA, which aborts the process (fcl_distance.hpp):
// the routes keep spheres and capsules against boxes, and all polytope pairs, away from EPA.
//
// Gradient. One shape of each pair is the reference R, the other the moving shape M (below).
// With the unit normal n from R toward M and a contact point p of M, by the envelope theorem
// d value = n . (v_M(p) - v_R(p)), where v_X(p) is the velocity of the point of body X at p: the
// velocity of p relative to R's body. For spheres and capsules p is the core point (the centre,
// the nearest point of the segment: the capsule's two ends carry the analytic gradient), so that
// the sphere's rolling does not enter. The relative velocity is the sum over the relative
// coordinates of their axes' contributions (w x (p - o) for a rotation about w through o, the
// direction for a translation), each joint on R's side counted with its axis reversed.
//
// Hessian (FCL gives no second derivatives), by options.hessian:
//  - kNone: an empty pattern. The Lagrangian's Hessian then lacks the constraints' curvature
//    entirely, including the joints' (first-order kinematics only).
//  - kKinematic: the Hessian of the first-order model value0 + n . (p(q) - p(q0)), with n fixed in
//    R's frame and p moved by the exact relative kinematics: sum over contact points of
//    n . d2p/dq2, where d2p/dq_i dq_j = w_i x (w_j x (p - o_j)) for coordinates i before j along
//    the relative chain from R to M. It is exact where the distance is affine in the contact
//    point and the normal is fixed in R: a sphere's centre or capsule end against a face of the
//    reference polytope (the shuttle's hull in its face regions). It misses the surfaces'
//    curvature (1/distance near box edges and corners, 1/|c2 - c1| for two spheres) and the
//    normal's turning with M.
//  - kExact (default): kKinematic plus the curvature of the analytic distances in their contact
//    points, J^T (d2 d / dp2) J: the exact Hessian on the analytic routes (where the distance is
//    twice differentiable); the FCL and separating-axis routes get kKinematic.
// Measured on the shuttle's minimum-energy problem with the hull (models/shuttle_hull.hpp) in
// place of the wall, re-solving on 20 intervals from the 10-interval solutions of Table 1's 11
// starts (all three modes then reach the same optimum from 9 of them): 784 Ipopt iterations in all
// with kNone, 847 with kKinematic (the active contact is at the sill's edge, where the 1/distance
// curvature it lacks dominates), 641 with kExact. Hence the default.
// Reference shape: the box on the analytic box routes; otherwise A, unless A is a sphere or a
// capsule and B is not, then B. Put the shape with the flat faces first for kKinematic to be
// exact on FCL routes.
//
// A BodyDistance is immutable and cheap to copy (copies share the model and the pairs). Evaluation
// scratch lives in a Workspace, one per thread; FCL allocates inside each of its queries, the
// rest of the evaluation does not allocate.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "dcol/ad/function.hpp"
#include "dcol/core/types.hpp"
#include "dcol/geometry/body_shape.hpp"
#include "dcol/geometry/fcl_distance.hpp"
#include "dcol/multibody/model.hpp"

namespace dcol::geometry {

struct BodyShapePair {
  std::string name;
  BodyShape a;
  BodyShape b;
  double margin = 0.0;  // value = distance - margin [m]
};

enum class DistanceHessian { kNone, kKinematic, kExact };

struct BodyDistanceOptions {
  DistanceHessian hessian = DistanceHessian::kExact;
  // false: every pair through FCL (and the separating-axis fallback), for comparisons.
  bool analytic = true;
  DistanceOptions fcl;
};

enum class DistanceRoute { kAnalytic, kSeparatingAxes, kFcl, kFallback };

const char* to_string(DistanceRoute route);

// One pair at one configuration, in the inertial frame: the signed distance, the value (minus the
// margin), the nearest points (deepest points when overlapping; approximate on the fallback route
// and for a capsule overlapping a box) and the unit normal from A toward B. On FCL routes the
// normal and the gradient are zero where no direction is defined (the cores of two balls meeting,
// a sphere's centre on a capsule's segment); an EPA depth gets the gradient of EPA's normal and
// points, which FCL itself withholds: approximate (within 1e-3 relative of central differences in
// the tests, mostly 1e-5), but a direction out. The analytic routes always give a one-sided
// gradient by their tie-breaks (point_box_distance.hpp, sphere_distance.hpp).
struct PairDistance {
  double distance = 0.0;
  double value = 0.0;
  Eigen::Vector3d point_a = Eigen::Vector3d::Zero();
  Eigen::Vector3d point_b = Eigen::Vector3d::Zero();
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();
  bool has_gradient = false;
  DistanceRoute route = DistanceRoute::kAnalytic;
};

struct ConfigurationMap;

class BodyDistance {
 public:
  // Opaque, defined in body_distance.cpp: the model, the options and the pairs' plans; the
  // kinematics and derivative buffers of one evaluation.
  struct Impl;
  struct Scratch;

  // Evaluation scratch for one thread: the model's kinematics and the pairs' derivative blocks.
  class Workspace {
   public:
    ~Workspace();
    Workspace(Workspace&&) noexcept;
    Workspace& operator=(Workspace&&) noexcept;

   private:
    explicit Workspace(std::unique_ptr<Scratch> scratch);
    std::unique_ptr<Scratch> scratch_;
    friend class BodyDistance;
  };

  // Copies the model. Throws InputError for an empty pair list, a body index outside the model,
  // a non-finite margin or non-positive FCL tolerances.
  BodyDistance(const multibody::Model& model, std::vector<BodyShapePair> pairs,
               const BodyDistanceOptions& options = BodyDistanceOptions());

  const multibody::Model& model() const;
  const BodyDistanceOptions& options() const;
  int num_pairs() const;
  const BodyShapePair& pair(int k) const;
  // The route pair k takes: kAnalytic, kSeparatingAxes (polytope pairs; FCL's GJK when an axis
  // separates them) or kFcl; PairDistance::route says which one a query took, kFallback included.
  DistanceRoute route(int k) const;
  // The relative coordinates of pair k (indices into q), ascending.
  const std::vector<int>& relative_coordinates(int k) const;

  Workspace make_workspace() const;

  // Pair k at configuration q (size nq). gradient, when given, receives d value / dq (size nq,
  // zero outside the relative coordinates); hessian, when given, the symmetric nq x nq Hessian of
  // options().hessian (zero for kNone). Both are resized if needed. Throws InputError on a wrong
  // size of q or k out of range.
  PairDistance evaluate(Workspace& ws, const Eigen::Ref<const VectorXd>& q, int k,
                        VectorXd* gradient = nullptr, MatrixXd* hessian = nullptr) const;

 private:
  class Function;  // the ad::FunctionImpl of make_body_distance_function
  std::shared_ptr<const Impl> impl_;
  friend ad::VectorFunction make_body_distance_function(std::string name,
                                                        const BodyDistance& distance,
                                                        const ConfigurationMap& map);
};

// How the point-function input z = [x, u, p, t] of a phase (ocp/functions.hpp) gives the model's
// configuration: q[i] = z[input[i]] where input[i] >= 0, q[i] = fixed[i] where input[i] < 0.
struct ConfigurationMap {
  int num_inputs = 0;      // nx + nu + np + 1
  std::vector<int> input;  // size nq
  VectorXd fixed;          // size nq

  // The joint angles from the states x[first_state], ..., x[first_state + num_joints - 1], the
  // base held at the origin with zero angles: the inertial frame is then the base frame, and the
  // distances between shapes on the base and on the arm are those of a base-relative
  // configuration (the shuttle's: frame S, theta = (q1, q2, q3) = x[3..5]).
  static ConfigurationMap joints(const multibody::Model& model, int num_inputs, int first_state);
};

// The pairs' values as a VectorFunction of z, one output per pair, for
// Phase::add_path_constraint. Jacobian pattern: in row k, the inputs that feed pair k's relative
// coordinates. Hessian pattern: for kNone empty; otherwise the lower triangle over those inputs,
// united over the pairs. Throws InputError when the map does not fit the model or an input index
// is outside [0, num_inputs).
ad::VectorFunction make_body_distance_function(std::string name, const BodyDistance& distance,
                                               const ConfigurationMap& map);

}  // namespace dcol::geometry
