// BodyDistance (geometry/body_distance.hpp): routes, contact points and the derivatives through
// the relative kinematic chain of each pair; and its ad::FunctionImpl.
#include "dcol/geometry/body_distance.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <utility>

#include "dcol/ad/dual.hpp"
#include "dcol/ad/dual2.hpp"
#include "dcol/core/error.hpp"
#include "dcol/geometry/box.hpp"
#include "dcol/geometry/capsule_box_distance.hpp"
#include "dcol/geometry/point_box_distance.hpp"
#include "dcol/geometry/sphere_distance.hpp"
#include "dcol/multibody/algorithm/kinematics.hpp"
#include "dcol/multibody/data.hpp"

namespace dcol::geometry {

namespace {

using Eigen::Isometry3d;
using Eigen::Matrix3d;
using Eigen::Vector3d;
using Matrix6d = Eigen::Matrix<double, 6, 6>;

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();

enum class Analytic { kNone, kSphereSphere, kSphereBox, kCapsuleBox };

// One coordinate of a pair's relative chain, from the reference body to the moving one: a base
// translation along axis `index`, a base rotation (Tait-Bryan angle `index`) or the joint of body
// `index`. sign = -1 for the coordinates that move the reference body: seen from it, they move
// the other body backwards.
struct Step {
  enum class Type { kTranslation, kBaseRotation, kJoint };
  int coordinate = 0;
  Type type = Type::kJoint;
  int index = 0;
  double sign = 1.0;
};

struct PairPlan {
  explicit PairPlan(BodyShapePair p) : pair(std::move(p)) {}
  BodyShapePair pair;
  DistanceRoute route = DistanceRoute::kFcl;
  Analytic analytic = Analytic::kNone;
  bool reference_is_a = true;
  std::vector<Step> steps;    // the relative chain, reference side first
  std::vector<int> relative;  // the steps' coordinates, ascending
  std::optional<Box> box;     // analytic box routes: the box in its own frame

  const BodyShape& reference() const { return reference_is_a ? pair.a : pair.b; }
  const BodyShape& moving() const { return reference_is_a ? pair.b : pair.a; }
};

// The configuration coordinates that move `body` (model.hpp's q), from the root outward: the base
// translation and angles, then the joints down to the body. The inertial frame has none.
std::vector<int> chain(const multibody::Model& model, int body) {
  std::vector<int> coordinates;
  if (body == kWorldBody) return coordinates;
  for (int i = body; i > 0; i = model.body(i).parent) coordinates.push_back(5 + i);
  for (int c = 5; c >= 0; --c) coordinates.push_back(c);
  std::reverse(coordinates.begin(), coordinates.end());
  return coordinates;
}

Step make_step(int coordinate, double sign) {
  Step s;
  s.coordinate = coordinate;
  s.sign = sign;
  if (coordinate < 3) {
    s.type = Step::Type::kTranslation;
    s.index = coordinate;
  } else if (coordinate < 6) {
    s.type = Step::Type::kBaseRotation;
    s.index = coordinate - 3;
  } else {
    s.type = Step::Type::kJoint;
    s.index = coordinate - 5;
  }
  return s;
}

// The contact of one pair at one configuration: the result, and the first-order model of the
// value in the contact points of the moving shape: d value = sum_k gradient[k] . dp_k (relative
// to the reference), with curvature d2 value / dp2 (world frame, 3 x 3 blocks) on the analytic
// routes when asked for.
struct Contact {
  PairDistance result;
  int terms = 0;
  Vector3d point[2];
  Vector3d gradient[2];
  bool has_curvature = false;
  Matrix6d curvature = Matrix6d::Zero();
};

Isometry3d isometry(const Matrix3d& rotation, const Vector3d& translation) {
  Isometry3d x = Isometry3d::Identity();
  x.linear() = rotation;
  x.translation() = translation;
  return x;
}

// ---------------------------------------------------------------------------------------------
// Separating axes

struct AxisResult {
  double separation = -std::numeric_limits<double>::infinity();
  Vector3d axis = Vector3d::UnitX();  // unit, from the reference toward the moving shape
  Vector3d point_reference = Vector3d::Zero();
  Vector3d point_moving = Vector3d::Zero();
};

Vector3d world_support(const BodyShape& shape, const Isometry3d& pose, const Vector3d& u) {
  return pose * shape.support(pose.linear().transpose() * u);
}

// The largest separation min_M(u) - max_R(u) over the candidate axes u (both signs): for two
// convex sets the signed distance is the largest separation over all directions, so this is a
// lower bound, and the exact value when the sets overlap and the candidates include every facet
// normal of their Minkowski difference (two polytopes: the face normals and the edge-pair cross
// products). Contact points: on an axis of R's faces, M's deepest point and its projection on the
// face plane; on M's faces the reverse; on a cross-product axis, the nearest points of the two
// supporting edge lines.
AxisResult separating_axes(const BodyShape& r, const Isometry3d& xr, const BodyShape& m,
                           const Isometry3d& xm, bool centre_line) {
  AxisResult best;
  enum class Source { kReferenceFace, kMovingFace, kEdges };
  auto consider = [&](const Vector3d& direction, Source source, const Vector3d& edge_r,
                      const Vector3d& edge_m) {
    for (const double sign : {1.0, -1.0}) {
      const Vector3d u = sign * direction;
      const Vector3d sr = world_support(r, xr, u);
      const Vector3d sm = world_support(m, xm, -u);
      const double separation = u.dot(sm - sr);
      if (!(separation > best.separation)) continue;
      best.separation = separation;
      best.axis = u;
      if (source == Source::kMovingFace) {
        best.point_reference = sr;
        best.point_moving = sr + separation * u;
      } else if (source == Source::kEdges) {
        // Nearest points of the lines sr + s edge_r and sm + t edge_m.
        const Vector3d w0 = sr - sm;
        const double b = edge_r.dot(edge_m), d = edge_r.dot(w0), e = edge_m.dot(w0);
        const double denominator = 1.0 - b * b;
        const double s = (b * e - d) / denominator, t = (e - b * d) / denominator;
        best.point_reference = sr + s * edge_r;
        best.point_moving = sm + t * edge_m;
      } else {
        best.point_moving = sm;
        best.point_reference = sm - separation * u;
      }
    }
  };
  const Vector3d none = Vector3d::Zero();
  for (const Vector3d& n : r.face_normals()) {
    consider(xr.linear() * n, Source::kReferenceFace, none, none);
  }
  for (const Vector3d& n : m.face_normals()) {
    consider(xm.linear() * n, Source::kMovingFace, none, none);
  }
  for (const Vector3d& er : r.edge_directions()) {
    const Vector3d edge_r = xr.linear() * er;
    for (const Vector3d& em : m.edge_directions()) {
      const Vector3d edge_m = xm.linear() * em;
      const Vector3d cross = edge_r.cross(edge_m);
      // Parallel edges add no facet of the Minkowski difference.
      if (!(cross.norm() > 1e-9)) continue;
      consider(cross.normalized(), Source::kEdges, edge_r, edge_m);
    }
  }
  // Curved shapes have few or no faces and edges (two spheres none): the line between the
  // origins, often near the best axis, and the world axes, so that there always is one.
  if (centre_line) {
    const Vector3d line = xm.translation() - xr.translation();
    if (line.norm() > 0.0) consider(line.normalized(), Source::kReferenceFace, none, none);
    for (int i = 0; i < 3; ++i) consider(Vector3d::Unit(i), Source::kReferenceFace, none, none);
  }
  return best;
}

}  // namespace

const char* to_string(DistanceRoute route) {
  switch (route) {
    case DistanceRoute::kAnalytic:
      return "analytic";
    case DistanceRoute::kSeparatingAxes:
      return "separating axes";
    case DistanceRoute::kFcl:
      return "fcl";
    case DistanceRoute::kFallback:
      return "fallback";
  }
  return "route";
}

struct BodyDistance::Impl {
  multibody::Model model;
  BodyDistanceOptions options;
  std::vector<PairPlan> plans;
};

struct BodyDistance::Scratch {
  explicit Scratch(const multibody::Model& model)
      : data(model),
        q(VectorXd::Zero(model.nq())),
        axis(model.nq()),
        origin(model.nq()),
        velocity{Eigen::Matrix3Xd::Zero(3, model.nq()), Eigen::Matrix3Xd::Zero(3, model.nq())},
        curved{Eigen::Matrix3Xd::Zero(3, model.nq()), Eigen::Matrix3Xd::Zero(3, model.nq())},
        gradient(VectorXd::Zero(model.nq())),
        hessian(MatrixXd::Zero(model.nq(), model.nq())) {}

  multibody::Data<double> data;
  VectorXd q;
  // Per step of the pair being evaluated: the signed axis (rotations; zero for translations) and
  // a point on it, or the signed direction of a translation in `origin`.
  std::vector<Vector3d> axis;
  std::vector<Vector3d> origin;
  // Per contact point, the velocity of that point relative to the reference per unit step rate,
  // and the curvature blocks applied to the velocities: curved[a].col(j) = sum_b C_ab v_b(j).
  Eigen::Matrix3Xd velocity[2];
  Eigen::Matrix3Xd curved[2];
  VectorXd gradient;  // per step
  MatrixXd hessian;   // per step pair
};

namespace {

using Impl = BodyDistance::Impl;

// ---------------------------------------------------------------------------------------------
// The kinematics

bool load_configuration(const multibody::Model& model, multibody::Data<double>& data, VectorXd& q) {
  if (!q.allFinite()) return false;
  multibody::forward_kinematics(model, data, q);
  return true;
}

Isometry3d world_from_shape(const multibody::Data<double>& data, const BodyShape& shape) {
  if (shape.body() == kWorldBody) return shape.body_from_shape();
  const multibody::SE3d& x = data.placement[shape.body()];
  return isometry(x.rotation, x.translation) * shape.body_from_shape();
}

// The axes of the steps at the current configuration.
void step_axes(const multibody::Model& model, const PairPlan& plan, BodyDistance::Scratch& s) {
  const VectorXd& q = s.q;
  const Vector3d base = q.head<3>();
  const double c1 = std::cos(q[3]), s1 = std::sin(q[3]);
  const double c2 = std::cos(q[4]), s2 = std::sin(q[4]);
  for (std::size_t k = 0; k < plan.steps.size(); ++k) {
    const Step& step = plan.steps[k];
    switch (step.type) {
      case Step::Type::kTranslation:
        s.axis[k].setZero();
        s.origin[k] = step.sign * Vector3d::Unit(step.index);
        break;
      case Step::Type::kBaseRotation: {
        // R = Rx(phi1) Ry(phi2) Rz(phi3): each angle turns about its axis as the angles before
        // it have carried it (e_x, Rx(phi1) e_y, Rx(phi1) Ry(phi2) e_z), through the base origin.
        Vector3d w;
        if (step.index == 0) {
          w = Vector3d::UnitX();
        } else if (step.index == 1) {
          w = Vector3d(0.0, c1, s1);
        } else {
          w = Vector3d(s2, -s1 * c2, c1 * c2);
        }
        s.axis[k] = step.sign * w;
        s.origin[k] = base;
        break;
      }
      case Step::Type::kJoint: {
        const multibody::SE3d& x = s.data.placement[step.index];
        s.axis[k] = step.sign * (x.rotation * model.body(step.index).axis);
        s.origin[k] = x.translation;
        break;
      }
    }
  }
}

// Gradient (and Hessian) of the value with respect to the steps, from the contact's first-order
// model (body_distance.hpp: kKinematic, plus the curvature for kExact).
void step_derivatives(const PairPlan& plan, const Contact& contact, bool second_order,
                      BodyDistance::Scratch& s) {
  const int n = static_cast<int>(plan.steps.size());
  for (int t = 0; t < contact.terms; ++t) {
    for (int k = 0; k < n; ++k) {
      if (plan.steps[k].type == Step::Type::kTranslation) {
        s.velocity[t].col(k) = s.origin[k];
      } else {
        s.velocity[t].col(k) = s.axis[k].cross(contact.point[t] - s.origin[k]);
      }
    }
  }
  for (int k = 0; k < n; ++k) {
    double g = 0.0;
    for (int t = 0; t < contact.terms; ++t) g += contact.gradient[t].dot(s.velocity[t].col(k));
    s.gradient[k] = g;
  }
  if (!second_order) return;
  // Steps i before j along the chain: d2 p / ds_i ds_j = w_i x dp/ds_j (zero for translations i).
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i <= j; ++i) {
      double h = 0.0;
      for (int t = 0; t < contact.terms; ++t) {
        h += contact.gradient[t].dot(s.axis[i].cross(s.velocity[t].col(j)));
      }
      s.hessian(i, j) = h;
      s.hessian(j, i) = h;
    }
  }
  if (!contact.has_curvature) return;
  // The distance's own curvature in the contact points: J^T C J, J the points' velocities.
  for (int a = 0; a < contact.terms; ++a) {
    for (int j = 0; j < n; ++j) {
      Vector3d w = Vector3d::Zero();
      for (int b = 0; b < contact.terms; ++b) {
        w.noalias() += contact.curvature.block<3, 3>(3 * a, 3 * b) * s.velocity[b].col(j);
      }
      s.curved[a].col(j) = w;
    }
  }
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      double h = 0.0;
      for (int a = 0; a < contact.terms; ++a) h += s.velocity[a].col(i).dot(s.curved[a].col(j));
      s.hessian(i, j) += h;
    }
  }
}

// ---------------------------------------------------------------------------------------------
// The routes

// Fills the reported points and normal (A toward B) from the reference's and moving shape's
// points and the normal from the reference toward the moving shape.
void report(const PairPlan& plan, const Vector3d& point_reference, const Vector3d& point_moving,
            const Vector3d& normal, PairDistance& r) {
  r.point_a = plan.reference_is_a ? point_reference : point_moving;
  r.point_b = plan.reference_is_a ? point_moving : point_reference;
  r.normal = plan.reference_is_a ? normal : Vector3d(-normal);
}

Matrix3d unpack(const double* packed) {
  Matrix3d h;
  for (int i = 0, k = 0; i < 3; ++i) {
    for (int j = 0; j <= i; ++j, ++k) h(i, j) = h(j, i) = packed[k];
  }
  return h;
}

void sphere_sphere(const PairPlan& plan, const Isometry3d& xr, const Isometry3d& xm, bool curvature,
                   Contact& c) {
  const double rr = plan.reference().radius(), rm = plan.moving().radius();
  const Vector3d cr = xr.translation(), cm = xm.translation();
  Vector3d gr, gm;
  c.result.distance = sphere_sphere_signed_distance(cr, rr, cm, rm, &gr, &gm);
  c.result.has_gradient = true;
  c.terms = 1;
  c.point[0] = cm;
  c.gradient[0] = gm;
  report(plan, cr + rr * gm, cm - rm * gm, gm, c.result);
  const double length = (cm - cr).norm();
  if (curvature && length > 0.0) {
    c.has_curvature = true;
    c.curvature.topLeftCorner<3, 3>() = (Matrix3d::Identity() - gm * gm.transpose()) / length;
  }
}

void sphere_box(const PairPlan& plan, const Isometry3d& xr, const Isometry3d& xm, bool curvature,
                Contact& c) {
  const Box& box = *plan.box;
  const double radius = plan.moving().radius();
  const Vector3d centre = xm.translation();
  const Vector3d local = xr.inverse() * centre;
  const Matrix3d& rotation = xr.linear();
  double point_distance = 0.0;
  Vector3d g;
  if (curvature) {
    using D = ad::Dual2<3>;
    const D d =
        point_box_signed_distance(box, Vector3<D>(D(local[0], 0), D(local[1], 1), D(local[2], 2)));
    point_distance = d.v;
    g = rotation * Vector3d(d.g[0], d.g[1], d.g[2]);
    c.has_curvature = true;
    c.curvature.topLeftCorner<3, 3>() = rotation * unpack(d.h.data()) * rotation.transpose();
  } else {
    Vector3d local_gradient;
    point_distance = point_box_signed_distance(box, local, &local_gradient);
    g = rotation * local_gradient;
  }
  c.result.distance = point_distance - radius;
  c.result.has_gradient = true;
  c.terms = 1;
  c.point[0] = centre;
  c.gradient[0] = g;
  report(plan, centre - point_distance * g, centre - radius * g, g, c.result);
}

void capsule_box(const PairPlan& plan, const Isometry3d& xr, const Isometry3d& xm, bool curvature,
                 Contact& c) {
  const Box& box = *plan.box;
  const BodyShape& capsule = plan.moving();
  const double radius = capsule.radius();
  const Vector3d half(0.0, 0.0, 0.5 * capsule.length());
  const Vector3d a = xm * Vector3d(-half), b = xm * half;
  const Isometry3d box_from_world = xr.inverse();
  const Vector3d la = box_from_world * a, lb = box_from_world * b;
  const Matrix3d& rotation = xr.linear();
  double segment_distance = 0.0;
  Vector3d ga, gb;
  if (curvature) {
    using D = ad::Dual2<6>;
    const D d = segment_box_signed_distance(box, Vector3<D>(D(la[0], 0), D(la[1], 1), D(la[2], 2)),
                                            Vector3<D>(D(lb[0], 3), D(lb[1], 4), D(lb[2], 5)));
    segment_distance = d.v;
    ga = rotation * Vector3d(d.g[0], d.g[1], d.g[2]);
    gb = rotation * Vector3d(d.g[3], d.g[4], d.g[5]);
    Matrix6d local;
    for (int i = 0, k = 0; i < 6; ++i) {
      for (int j = 0; j <= i; ++j, ++k) local(i, j) = local(j, i) = d.h[k];
    }
    Matrix6d rotate = Matrix6d::Zero();
    rotate.topLeftCorner<3, 3>() = rotation;
    rotate.bottomRightCorner<3, 3>() = rotation;
    c.has_curvature = true;
    c.curvature = rotate * local * rotate.transpose();
  } else {
    Vector3d la_gradient, lb_gradient;
    segment_distance = capsule_box_signed_distance(box, la, lb, 0.0, &la_gradient, &lb_gradient);
    ga = rotation * la_gradient;
    gb = rotation * lb_gradient;
  }
  c.result.distance = segment_distance - radius;
  c.result.has_gradient = true;
  c.terms = 2;
  c.point[0] = a;
  c.point[1] = b;
  c.gradient[0] = ga;
  c.gradient[1] = gb;
  // The gradients of the two ends sum to the normal (the value's translation derivative), and
  // the share of b is the nearest segment point's parameter when separated.
  Vector3d normal = ga + gb;
  const double norm = normal.norm();
  if (norm > 0.0) normal /= norm;
  const double t = norm > 0.0 ? std::clamp(gb.dot(normal) / norm, 0.0, 1.0) : 0.5;
  const Vector3d core = a + t * (b - a);
  report(plan, core - segment_distance * normal, core - radius * normal, normal, c.result);
}

// The separating-axis value with its contact: the moving shape's point (its core point for a
// sphere or capsule) and the axis as the gradient.
void axis_contact(const PairPlan& plan, const Isometry3d& xr, const Isometry3d& xm,
                  bool centre_line, Contact& c) {
  const AxisResult axes = separating_axes(plan.reference(), xr, plan.moving(), xm, centre_line);
  c.result.distance = axes.separation;
  c.result.has_gradient = true;
  c.terms = 1;
  const double core_offset = plan.moving().ball_swept() ? plan.moving().radius() : 0.0;
  c.point[0] = axes.point_moving + core_offset * axes.axis;
  c.gradient[0] = axes.axis;
  report(plan, axes.point_reference, axes.point_moving, axes.axis, c.result);
}

Contact contact(const Impl& impl, const PairPlan& plan, const multibody::Data<double>& data,
                bool curvature) {
  Contact c;
  c.result.route = plan.route;
  const Isometry3d xr = world_from_shape(data, plan.reference());
  const Isometry3d xm = world_from_shape(data, plan.moving());
  switch (plan.analytic) {
    case Analytic::kSphereSphere:
      sphere_sphere(plan, xr, xm, curvature, c);
      break;
    case Analytic::kSphereBox:
      sphere_box(plan, xr, xm, curvature, c);
      break;
    case Analytic::kCapsuleBox:
      capsule_box(plan, xr, xm, curvature, c);
      break;
    case Analytic::kNone: {
      if (plan.route == DistanceRoute::kSeparatingAxes) {
        axis_contact(plan, xr, xm, false, c);
        // An axis separates them: the distance is GJK's (exact, no EPA); overlapping, the
        // separating-axis depth is exact for polytopes.
        if (c.result.distance <= 0.0) break;
      }
      const Isometry3d& xa = plan.reference_is_a ? xr : xm;
      const Isometry3d& xb = plan.reference_is_a ? xm : xr;
      DistanceResult fcl;
      try {
        fcl = signed_distance(plan.pair.a.collision_shape(), xa, plan.pair.b.collision_shape(), xb,
                              impl.options.fcl);
      } catch (const EvaluationError&) {
        // EPA broke down (fcl_distance.hpp): the separating-axis bound, conservative.
        c = Contact();
        axis_contact(plan, xr, xm, true, c);
        c.result.route = DistanceRoute::kFallback;
        break;
      }
      c = Contact();
      c.result.route = DistanceRoute::kFcl;
      c.result.distance = fcl.distance;
      c.result.point_a = fcl.point_a;
      c.result.point_b = fcl.point_b;
      c.result.normal = fcl.normal;
      // FCL withholds the gradient of EPA depths (their normal is only as good as the EPA
      // tolerance); a solver inside the shape is better served by that normal than by none.
      c.result.has_gradient = fcl.has_gradient || !fcl.normal.isZero(0.0);
      if (c.result.has_gradient) {
        // The moving shape's contact point, on its core for a sphere or capsule.
        const BodyShape& m = plan.moving();
        const double core = m.ball_swept() ? m.radius() : 0.0;
        c.terms = 1;
        if (plan.reference_is_a) {
          c.point[0] = fcl.point_b + core * fcl.normal;
          c.gradient[0] = fcl.normal;
        } else {
          c.point[0] = fcl.point_a - core * fcl.normal;
          c.gradient[0] = -fcl.normal;
        }
      }
      break;
    }
  }
  c.result.value = c.result.distance - plan.pair.margin;
  return c;
}

PairPlan make_plan(const multibody::Model& model, const BodyDistanceOptions& options,
                   BodyShapePair pair) {
  using Kind = BodyShape::Kind;
  PairPlan plan(std::move(pair));
  const Kind ka = plan.pair.a.kind(), kb = plan.pair.b.kind();
  const BodyShape& a = plan.pair.a;
  const BodyShape& b = plan.pair.b;
  auto is = [&](Kind x, Kind y) { return (ka == x && kb == y) || (ka == y && kb == x); };
  if (options.analytic && ka == Kind::kSphere && kb == Kind::kSphere) {
    plan.route = DistanceRoute::kAnalytic;
    plan.analytic = Analytic::kSphereSphere;
  } else if (options.analytic &&
             (is(Kind::kSphere, Kind::kBox) || is(Kind::kCapsule, Kind::kBox))) {
    plan.route = DistanceRoute::kAnalytic;
    plan.analytic =
        ka == Kind::kSphere || kb == Kind::kSphere ? Analytic::kSphereBox : Analytic::kCapsuleBox;
    plan.reference_is_a = ka == Kind::kBox;
    plan.box = Box::centered(plan.reference_is_a ? a.half_extents() : b.half_extents());
  } else if (options.analytic && a.polytope() && b.polytope()) {
    plan.route = DistanceRoute::kSeparatingAxes;
  } else {
    plan.route = DistanceRoute::kFcl;
    plan.reference_is_a = !(a.ball_swept() && !b.ball_swept());
  }

  const std::vector<int> r = chain(model, plan.reference().body());
  const std::vector<int> m = chain(model, plan.moving().body());
  std::size_t common = 0;
  while (common < r.size() && common < m.size() && r[common] == m[common]) ++common;
  for (std::size_t k = r.size(); k > common; --k) plan.steps.push_back(make_step(r[k - 1], -1.0));
  for (std::size_t k = common; k < m.size(); ++k) plan.steps.push_back(make_step(m[k], 1.0));
  for (const Step& s : plan.steps) plan.relative.push_back(s.coordinate);
  std::sort(plan.relative.begin(), plan.relative.end());
  return plan;
}

void check_shape(const multibody::Model& model, const std::string& pair, const char* which,
                 const BodyShape& shape) {
  if (shape.body() >= model.num_bodies()) {
    throw InputError("BodyDistance: pair '" + pair + "': shape " + which + " is on body " +
                     std::to_string(shape.body()) + ", but the model has " +
                     std::to_string(model.num_bodies()) + " bodies");
  }
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// BodyDistance

BodyDistance::Workspace::Workspace(std::unique_ptr<Scratch> scratch)
    : scratch_(std::move(scratch)) {}
BodyDistance::Workspace::~Workspace() = default;
BodyDistance::Workspace::Workspace(Workspace&&) noexcept = default;
BodyDistance::Workspace& BodyDistance::Workspace::operator=(Workspace&&) noexcept = default;

BodyDistance::BodyDistance(const multibody::Model& model, std::vector<BodyShapePair> pairs,
                           const BodyDistanceOptions& options) {
  if (pairs.empty()) throw InputError("BodyDistance: no pairs");
  if (!(options.fcl.gjk_tolerance > 0.0) || !(options.fcl.epa_tolerance > 0.0)) {
    throw InputError("BodyDistance: the FCL tolerances must be positive");
  }
  auto impl = std::make_shared<Impl>(Impl{model, options, {}});
  for (BodyShapePair& pair : pairs) {
    check_shape(model, pair.name, "A", pair.a);
    check_shape(model, pair.name, "B", pair.b);
    if (!std::isfinite(pair.margin)) {
      throw InputError("BodyDistance: pair '" + pair.name + "' has a non-finite margin");
    }
    impl->plans.push_back(make_plan(model, options, std::move(pair)));
  }
  impl_ = std::move(impl);
}

const multibody::Model& BodyDistance::model() const {
  return impl_->model;
}
const BodyDistanceOptions& BodyDistance::options() const {
  return impl_->options;
}
int BodyDistance::num_pairs() const {
  return static_cast<int>(impl_->plans.size());
}
const BodyShapePair& BodyDistance::pair(int k) const {
  return impl_->plans.at(k).pair;
}
DistanceRoute BodyDistance::route(int k) const {
  return impl_->plans.at(k).route;
}
const std::vector<int>& BodyDistance::relative_coordinates(int k) const {
  return impl_->plans.at(k).relative;
}

BodyDistance::Workspace BodyDistance::make_workspace() const {
  return Workspace(std::make_unique<Scratch>(impl_->model));
}

PairDistance BodyDistance::evaluate(Workspace& ws, const Eigen::Ref<const VectorXd>& q, int k,
                                    VectorXd* gradient, MatrixXd* hessian) const {
  const Impl& impl = *impl_;
  multibody::detail::check_size("q", impl.model.nq(), q.size());
  if (k < 0 || k >= num_pairs()) {
    throw InputError("BodyDistance::evaluate: no pair " + std::to_string(k) + " (there are " +
                     std::to_string(num_pairs()) + ")");
  }
  Scratch& s = *ws.scratch_;
  const int nq = impl.model.nq();
  if (gradient != nullptr) gradient->setZero(nq);
  if (hessian != nullptr) hessian->setZero(nq, nq);
  s.q = q;
  if (!load_configuration(impl.model, s.data, s.q)) {
    PairDistance nan;
    nan.distance = nan.value = kNan;
    if (gradient != nullptr) gradient->setConstant(kNan);
    if (hessian != nullptr) hessian->setConstant(kNan);
    return nan;
  }
  const PairPlan& plan = impl.plans[k];
  const bool second_order = hessian != nullptr && impl.options.hessian != DistanceHessian::kNone;
  const Contact c =
      contact(impl, plan, s.data, second_order && impl.options.hessian == DistanceHessian::kExact);
  if (gradient == nullptr && !second_order) return c.result;
  step_axes(impl.model, plan, s);
  step_derivatives(plan, c, second_order, s);
  const int n = static_cast<int>(plan.steps.size());
  for (int i = 0; i < n; ++i) {
    const int ci = plan.steps[i].coordinate;
    if (gradient != nullptr) (*gradient)[ci] += s.gradient[i];
    if (!second_order) continue;
    for (int j = 0; j < n; ++j) (*hessian)(ci, plan.steps[j].coordinate) += s.hessian(i, j);
  }
  return c.result;
}

// ---------------------------------------------------------------------------------------------
// The FunctionImpl

ConfigurationMap ConfigurationMap::joints(const multibody::Model& model, int num_inputs,
                                          int first_state) {
  const int joints = model.num_joints();
  if (first_state < 0 || first_state + joints > num_inputs) {
    throw InputError("ConfigurationMap::joints: the " + std::to_string(joints) +
                     " joint angles from input " + std::to_string(first_state) + " do not fit " +
                     std::to_string(num_inputs) + " inputs");
  }
  ConfigurationMap map;
  map.num_inputs = num_inputs;
  map.input.assign(model.nq(), -1);
  map.fixed = VectorXd::Zero(model.nq());
  for (int j = 0; j < joints; ++j) map.input[6 + j] = first_state + j;
  return map;
}

class BodyDistance::Function final : public ad::FunctionImpl {
 public:
  Function(std::string name, std::shared_ptr<const Impl> impl, ConfigurationMap map)
      : FunctionImpl(std::move(name), map.num_inputs, static_cast<int>(impl->plans.size())),
        impl_(std::move(impl)),
        map_(std::move(map)) {
    const int m = num_outputs_;
    // Jacobian: row k, the inputs of pair k's relative coordinates.
    std::vector<std::vector<int>> columns(m);
    for (int k = 0; k < m; ++k) {
      for (const Step& s : impl_->plans[k].steps) {
        if (map_.input[s.coordinate] >= 0) columns[k].push_back(map_.input[s.coordinate]);
      }
      std::sort(columns[k].begin(), columns[k].end());
      columns[k].erase(std::unique(columns[k].begin(), columns[k].end()), columns[k].end());
      for (const int c : columns[k]) jacobian_pattern_.push_back({k, c});
    }
    step_jacobian_entry_.resize(m);
    for (int k = 0; k < m; ++k) {
      for (const Step& s : impl_->plans[k].steps) {
        const int input = map_.input[s.coordinate];
        int entry = -1;
        if (input >= 0) {
          const SparseEntry key{k, input};
          entry = static_cast<int>(
              std::lower_bound(jacobian_pattern_.begin(), jacobian_pattern_.end(), key) -
              jacobian_pattern_.begin());
        }
        step_jacobian_entry_[k].push_back(entry);
      }
    }
    if (impl_->options.hessian == DistanceHessian::kNone) return;
    // Hessian: the lower triangle over each pair's inputs, united; then every ordered step pair
    // (i, j) whose inputs satisfy input_i >= input_j adds its entry (so a diagonal entry fed by
    // two steps gets both orders).
    for (int k = 0; k < m; ++k) {
      for (const int r : columns[k]) {
        for (const int c : columns[k]) {
          if (r >= c) hessian_pattern_.push_back({r, c});
        }
      }
    }
    std::sort(hessian_pattern_.begin(), hessian_pattern_.end());
    hessian_pattern_.erase(std::unique(hessian_pattern_.begin(), hessian_pattern_.end()),
                           hessian_pattern_.end());
    step_hessian_entries_.resize(m);
    for (int k = 0; k < m; ++k) {
      const std::vector<Step>& steps = impl_->plans[k].steps;
      const int n = static_cast<int>(steps.size());
      for (int i = 0; i < n; ++i) {
        for (int j = 0; j < n; ++j) {
          const int ri = map_.input[steps[i].coordinate], cj = map_.input[steps[j].coordinate];
          if (ri < 0 || cj < 0 || ri < cj) continue;
          const SparseEntry key{ri, cj};
          const int entry = static_cast<int>(
              std::lower_bound(hessian_pattern_.begin(), hessian_pattern_.end(), key) -
              hessian_pattern_.begin());
          step_hessian_entries_[k].push_back({i, j, entry});
        }
      }
    }
  }

  std::unique_ptr<ad::FunctionWorkspace> make_workspace() const override {
    return std::make_unique<FunctionScratch>(impl_->model);
  }

  void eval(ad::FunctionWorkspace& ws, const double* z, double* out) const override {
    Scratch& s = static_cast<FunctionScratch&>(ws).scratch;
    if (!load(s, z)) {
      std::fill(out, out + num_outputs_, kNan);
      return;
    }
    for (int k = 0; k < num_outputs_; ++k) {
      out[k] = contact(*impl_, impl_->plans[k], s.data, false).result.value;
    }
  }

  void jacobian(ad::FunctionWorkspace& ws, const double* z, double* out,
                double* jac) const override {
    Scratch& s = static_cast<FunctionScratch&>(ws).scratch;
    if (!load(s, z)) {
      std::fill(out, out + num_outputs_, kNan);
      std::fill(jac, jac + jacobian_pattern_.size(), kNan);
      return;
    }
    std::fill(jac, jac + jacobian_pattern_.size(), 0.0);
    for (int k = 0; k < num_outputs_; ++k) {
      const PairPlan& plan = impl_->plans[k];
      const Contact c = contact(*impl_, plan, s.data, false);
      out[k] = c.result.value;
      step_axes(impl_->model, plan, s);
      step_derivatives(plan, c, false, s);
      for (std::size_t i = 0; i < plan.steps.size(); ++i) {
        const int entry = step_jacobian_entry_[k][i];
        if (entry >= 0) jac[entry] += s.gradient[static_cast<Index>(i)];
      }
    }
  }

  void hessian(ad::FunctionWorkspace& ws, const double* z, const double* weights,
               double* hess) const override {
    if (hessian_pattern_.empty()) return;
    Scratch& s = static_cast<FunctionScratch&>(ws).scratch;
    if (!load(s, z)) {
      std::fill(hess, hess + hessian_pattern_.size(), kNan);
      return;
    }
    std::fill(hess, hess + hessian_pattern_.size(), 0.0);
    const bool curvature = impl_->options.hessian == DistanceHessian::kExact;
    for (int k = 0; k < num_outputs_; ++k) {
      if (weights[k] == 0.0) continue;
      const PairPlan& plan = impl_->plans[k];
      const Contact c = contact(*impl_, plan, s.data, curvature);
      step_axes(impl_->model, plan, s);
      step_derivatives(plan, c, true, s);
      for (const HessianEntry& e : step_hessian_entries_[k]) {
        hess[e.entry] += weights[k] * s.hessian(e.i, e.j);
      }
    }
  }

 private:
  struct FunctionScratch : ad::FunctionWorkspace {
    explicit FunctionScratch(const multibody::Model& model) : scratch(model) {}
    Scratch scratch;
  };
  struct HessianEntry {
    int i;
    int j;
    int entry;
  };

  bool load(Scratch& s, const double* z) const {
    for (int i = 0; i < static_cast<int>(map_.input.size()); ++i) {
      s.q[i] = map_.input[i] >= 0 ? z[map_.input[i]] : map_.fixed[i];
    }
    return load_configuration(impl_->model, s.data, s.q);
  }

  std::shared_ptr<const Impl> impl_;
  ConfigurationMap map_;
  std::vector<std::vector<int>> step_jacobian_entry_;
  std::vector<std::vector<HessianEntry>> step_hessian_entries_;
};

ad::VectorFunction make_body_distance_function(std::string name, const BodyDistance& distance,
                                               const ConfigurationMap& map) {
  const multibody::Model& model = distance.model();
  const std::string where = "make_body_distance_function('" + name + "')";
  if (map.num_inputs < 1) throw InputError(where + ": the map has no inputs");
  if (static_cast<int>(map.input.size()) != model.nq() || map.fixed.size() != model.nq()) {
    throw InputError(where + ": the configuration map has " + std::to_string(map.input.size()) +
                     " inputs and " + std::to_string(map.fixed.size()) +
                     " fixed values; the model's configuration has " + std::to_string(model.nq()));
  }
  for (int i = 0; i < model.nq(); ++i) {
    if (map.input[i] >= map.num_inputs) {
      throw InputError(where + ": configuration entry " + std::to_string(i) + " reads input " +
                       std::to_string(map.input[i]) + " of " + std::to_string(map.num_inputs));
    }
    if (map.input[i] < 0 && !std::isfinite(map.fixed[i])) {
      throw InputError(where + ": configuration entry " + std::to_string(i) +
                       " is fixed at a non-finite value");
    }
  }
  return ad::VectorFunction(
      std::make_shared<BodyDistance::Function>(std::move(name), distance.impl_, map));
}

}  // namespace dcol::geometry
