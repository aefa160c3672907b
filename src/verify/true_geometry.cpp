// FCL 0.7 on the true shapes. Only unsigned distances and collide() are used: Debian's FCL 0.7
// is built with assertions, and its signed distance (EPA) aborts the process on some overlapping
// capsule/box poses and is millimetres off when the shapes are apart (docs/verify.md). Overlap
// depths are computed here instead: exact for a sphere, a capsule against a box or a capsule
// (separating axes), a capsule whose axis is clear, and two boxes; else FCL's contact depth.
#include "hump/verify/true_geometry.hpp"

#include <fcl/fcl.h>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace hump {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// GJK stops when the distance improves by less than this (m); FCL's default 1e-6 leaves
// errors up to 1 mm on capsule/cylinder pairs, 1e-9 keeps them below 1e-6 m (tests).
constexpr double kGjkTolerance = 1e-9;

enum class ShapeType { kSphere, kBox, kCapsule, kCylinder, kMesh };

struct Part {
  std::string name;
  ShapeType type = ShapeType::kBox;
  std::shared_ptr<fcl::CollisionGeometryd> geometry;
  // A capsule's axis (radius 0), for exact overlap depths.
  std::shared_ptr<fcl::CollisionGeometryd> core;
  fcl::Capsuled* capsule = nullptr;  // geometry as a capsule (its length is kept up to date)
  fcl::Capsuled* core_capsule = nullptr;
  double radius = 0.0;                              // capsule, sphere, cylinder (m)
  Eigen::Vector3d half = Eigen::Vector3d::Zero();   // box half extents; cylinder (r, r, h/2)
  fcl::Transform3d X_W = fcl::Transform3d::Identity();
  double bound_radius = 0.0;  // bounding sphere about X_W · bound_center (m)
  Eigen::Vector3d bound_center = Eigen::Vector3d::Zero();  // in the part's frame; a mesh's AABB centre
};

// Robot capsule: the segment a + start·(b − a) … a + end·(b − a) between two key points.
struct CapsuleSpec {
  int point_a = 0, point_b = 0;
  double start = 0.0, end = 1.0;
};

Part make_part(std::string name, ShapeType type, double radius, const Eigen::Vector3d& half) {
  Part p;
  p.name = std::move(name);
  p.type = type;
  p.radius = radius;
  p.half = half;
  switch (type) {
    case ShapeType::kSphere:
      p.geometry = std::make_shared<fcl::Sphered>(radius);
      p.bound_radius = radius;
      break;
    case ShapeType::kBox:
      p.geometry = std::make_shared<fcl::Boxd>(2.0 * half);
      p.bound_radius = half.norm();
      break;
    case ShapeType::kCapsule: {
      auto c = std::make_shared<fcl::Capsuled>(radius, 2.0 * half.z());
      auto core = std::make_shared<fcl::Capsuled>(0.0, 2.0 * half.z());
      p.capsule = c.get();
      p.core_capsule = core.get();
      p.geometry = c;
      p.core = core;
      p.bound_radius = half.z() + radius;
      break;
    }
    case ShapeType::kCylinder:
      p.geometry = std::make_shared<fcl::Cylinderd>(radius, 2.0 * half.z());
      p.bound_radius = std::hypot(radius, half.z());
      break;
    case ShapeType::kMesh: break;  // mesh_part()
  }
  return p;
}

// A triangle mesh as an FCL BVH; its bounding sphere is about its frame's origin.
Part mesh_part(std::string name, const TriangleMesh& mesh) {
  if (mesh.vertices.empty() || mesh.triangles.empty())
    throw std::invalid_argument("TrueGeometry: mesh " + mesh.file + " of " + name + " is empty");
  Part p;
  p.name = std::move(name);
  p.type = ShapeType::kMesh;
  auto bvh = std::make_shared<fcl::BVHModel<fcl::OBBRSSd>>();
  std::vector<fcl::Triangle> triangles;
  triangles.reserve(mesh.triangles.size());
  for (const Eigen::Vector3i& t : mesh.triangles)
    triangles.emplace_back(static_cast<std::size_t>(t[0]), static_cast<std::size_t>(t[1]),
                           static_cast<std::size_t>(t[2]));
  bvh->beginModel();
  bvh->addSubModel(mesh.vertices, triangles);
  bvh->endModel();
  p.geometry = bvh;
  // Bounding sphere about the box centre: a mesh is rarely centred on its link's origin.
  Eigen::Vector3d lo = mesh.vertices.front(), hi = lo;
  for (const Eigen::Vector3d& v : mesh.vertices) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  p.bound_center = 0.5 * (lo + hi);
  for (const Eigen::Vector3d& v : mesh.vertices)
    p.bound_radius = std::max(p.bound_radius, (v - p.bound_center).norm());
  return p;
}

// A URDF link's true shape.
Part link_part(const LinkGeometry& g) {
  const std::string name = g.link;
  switch (g.kind) {
    case LinkGeometry::Kind::kBox: return make_part(name, ShapeType::kBox, 0.0, g.size / 2.0);
    case LinkGeometry::Kind::kCylinder:
      return make_part(name, ShapeType::kCylinder, g.size.x(),
                       Eigen::Vector3d(g.size.x(), g.size.x(), g.size.y() / 2.0));
    case LinkGeometry::Kind::kSphere:
      return make_part(name, ShapeType::kSphere, g.size.x(), Eigen::Vector3d::Zero());
    case LinkGeometry::Kind::kMesh: return mesh_part(name, g.mesh);
  }
  return mesh_part(name, g.mesh);
}

Part object_part(const Object& o) {
  if (const auto* box = std::get_if<Box>(&o.shape)) {
    if (!(box->size.minCoeff() > 0.0))
      throw std::invalid_argument("TrueGeometry: object " + o.name + " has a box size <= 0");
    return make_part(o.name, ShapeType::kBox, 0.0, box->size / 2.0);
  }
  if (const auto* cyl = std::get_if<Cylinder>(&o.shape)) {
    if (!(cyl->radius > 0.0 && cyl->height > 0.0))
      throw std::invalid_argument("TrueGeometry: object " + o.name + " has a cylinder size <= 0");
    return make_part(o.name, ShapeType::kCylinder, cyl->radius,
                     Eigen::Vector3d(cyl->radius, cyl->radius, cyl->height / 2.0));
  }
  const auto& sph = std::get<Sphere>(o.shape);
  if (!(sph.radius > 0.0))
    throw std::invalid_argument("TrueGeometry: object " + o.name + " has a radius <= 0");
  return make_part(o.name, ShapeType::kSphere, sph.radius, Eigen::Vector3d::Zero());
}

// Signed distance from a world point to a part (m, < 0 inside): exact for every shape here.
double point_signed_distance(const Part& s, const Eigen::Vector3d& p_W) {
  const Eigen::Vector3d p = s.X_W.inverse(Eigen::Isometry) * p_W;
  switch (s.type) {
    case ShapeType::kMesh: return (p - s.bound_center).norm() - s.bound_radius;  // a lower bound only
    case ShapeType::kSphere: return p.norm() - s.radius;
    case ShapeType::kBox: {
      const Eigen::Vector3d q = p.cwiseAbs() - s.half;
      return q.cwiseMax(0.0).norm() + std::min(q.maxCoeff(), 0.0);
    }
    case ShapeType::kCapsule: {
      const double z = std::clamp(p.z(), -s.half.z(), s.half.z());
      return (p - Eigen::Vector3d(0.0, 0.0, z)).norm() - s.radius;
    }
    case ShapeType::kCylinder: {
      const double dr = std::hypot(p.x(), p.y()) - s.radius;
      const double dz = std::abs(p.z()) - s.half.z();
      return std::hypot(std::max(dr, 0.0), std::max(dz, 0.0)) + std::min(std::max(dr, dz), 0.0);
    }
  }
  return 0.0;
}

// A lower bound on the signed distance of two parts (m) from their bounding spheres: a part
// inside a ball of radius R about c is at least sd(c) − R from a convex shape, overlaps
// included (the ball leaves the shape after a translation of R − sd(c)).
double lower_bound(const Part& a, const Part& b) {
  const Eigen::Vector3d ca = a.X_W * a.bound_center, cb = b.X_W * b.bound_center;
  double lb = (ca - cb).norm() - a.bound_radius - b.bound_radius;
  lb = std::max(lb, point_signed_distance(b, ca) - a.bound_radius);
  lb = std::max(lb, point_signed_distance(a, cb) - b.bound_radius);
  return lb;
}

const char* shape_name(ShapeType t) {
  switch (t) {
    case ShapeType::kSphere: return "sphere";
    case ShapeType::kBox: return "box";
    case ShapeType::kCapsule: return "capsule";
    case ShapeType::kCylinder: return "cylinder";
    case ShapeType::kMesh: return "mesh";
  }
  return "?";
}

// "capsule r=… half=… at [x y z] q=[w x y z]": enough to rebuild a failing query in a test.
std::string describe(const Part& s) {
  std::ostringstream out;
  out.precision(17);
  const Eigen::Quaterniond q(s.X_W.linear());
  out << s.name << " (" << shape_name(s.type) << " radius " << s.radius << ", half extents ["
      << s.half.transpose() << "]) at [" << s.X_W.translation().transpose() << "] quaternion ["
      << q.w() << " " << q.x() << " " << q.y() << " " << q.z() << "]";
  return out.str();
}

// Unsigned FCL distance of two geometries (m); −1 when they overlap.
double fcl_distance(const fcl::CollisionGeometryd* a, const fcl::Transform3d& Xa,
                    const fcl::CollisionGeometryd* b, const fcl::Transform3d& Xb,
                    Eigen::Vector3d* pa = nullptr, Eigen::Vector3d* pb = nullptr) {
  fcl::DistanceRequestd request;
  request.enable_nearest_points = pa != nullptr;
  request.enable_signed_distance = false;
  request.gjk_solver_type = fcl::GST_LIBCCD;
  request.distance_tolerance = kGjkTolerance;
  fcl::DistanceResultd result;
  const double d = fcl::distance(a, Xa, b, Xb, request, result);
  if (pa) *pa = result.nearest_points[0];
  if (pb) *pb = result.nearest_points[1];
  return d;
}

// Overlap depth of two boxes (m, ≥ 0): the smallest overlap over the 15 separating axes is the
// minimum translation distance of two convex polyhedra whose Minkowski difference's face
// normals are those axes.
double box_box_depth(const Part& a, const Part& b) {
  const Eigen::Matrix3d Ra = a.X_W.linear(), Rb = b.X_W.linear();
  const Eigen::Vector3d t = b.X_W.translation() - a.X_W.translation();
  double depth = kInf;
  auto test = [&](Eigen::Vector3d axis) {
    const double n = axis.norm();
    if (n < 1e-9) return;  // parallel edges: covered by the face axes
    axis /= n;
    const double ra = (Ra.transpose() * axis).cwiseAbs().dot(a.half);
    const double rb = (Rb.transpose() * axis).cwiseAbs().dot(b.half);
    depth = std::min(depth, ra + rb - std::abs(t.dot(axis)));
  };
  for (int i = 0; i < 3; ++i) {
    test(Ra.col(i));
    test(Rb.col(i));
    for (int j = 0; j < 3; ++j) test(Ra.col(i).cross(Rb.col(j)));
  }
  return std::max(0.0, depth);
}

// Overlap depth of a segment p0–p1 and a box (m, ≥ 0): the segment swept against the box is a
// zonotope whose face normals are the box's axes and the segment × each box axis, so the
// smallest overlap over those six axes is the exact minimum translation.
double segment_box_depth(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1, const Part& box) {
  const Eigen::Matrix3d R = box.X_W.linear();
  const Eigen::Vector3d c = box.X_W.translation(), u = p1 - p0;
  double depth = kInf;
  auto test = [&](Eigen::Vector3d axis) {
    const double n = axis.norm();
    if (n < 1e-9) return;
    axis /= n;
    const double a0 = p0.dot(axis), a1 = p1.dot(axis);
    const double rb = (R.transpose() * axis).cwiseAbs().dot(box.half), cb = c.dot(axis);
    depth = std::min(depth, std::min(std::max(a0, a1), cb + rb) - std::max(std::min(a0, a1), cb - rb));
  };
  for (int i = 0; i < 3; ++i) {
    test(R.col(i));
    test(u.cross(R.col(i)));
  }
  return std::max(0.0, depth);
}

}  // namespace

struct TrueGeometry::Impl {
  Kinematics kin;
  KinematicsData data;
  std::vector<Part> robot;  // capsules, then the palm
  std::vector<CapsuleSpec> capsules;
  std::vector<bool> hand;
  Eigen::Isometry3d palm_box_P = Eigen::Isometry3d::Identity();
  std::vector<Part> bodies;
  std::vector<Part> objects;
  std::vector<bool> support;
  std::vector<Eigen::Isometry3d> X_WO;  // objects' world poses when not held
  std::vector<GeometryPair> pairs;
  // Each pair's last exact positive distance and the two parts' poses then (see pair_distance).
  struct Measured {
    double distance = -1.0;  // < 0: none
    fcl::Transform3d X_a, X_b;
  };
  std::vector<Measured> measured;
  int held = -1;
  Eigen::Isometry3d X_PO = Eigen::Isometry3d::Identity();
  int palm_part = -1;
  // URDF links: for each robot part from link_part_begin on, its frame and pose in it.
  int link_part_begin = 0;
  std::vector<std::pair<int, Eigen::Isometry3d>> link_frames;

  explicit Impl(const RobotModel& model) : kin(model), data(kin.make_data()) {}

  const Part& part_a(const GeometryPair& p) const {
    return p.kind == PairKind::kObjectObject || p.kind == PairKind::kObjectBody ? objects[p.a]
                                                                                : robot[p.a];
  }
  const Part& part_b(const GeometryPair& p) const {
    switch (p.kind) {
      case PairKind::kRobotObject:
      case PairKind::kObjectObject: return objects[p.b];
      case PairKind::kRobotBody:
      case PairKind::kObjectBody: return bodies[p.b];
      case PairKind::kRobotSelf: return robot[p.b];
    }
    return robot[p.b];
  }

  void update_object(int i) {
    const Eigen::Isometry3d X = i == held ? Eigen::Isometry3d(data.X_WF[kin.palm_frame()] * X_PO)
                                          : X_WO[i];
    objects[i].X_W.matrix() = X.matrix();
  }

  // Depth of an overlap (m, ≥ 0); exact = false when it is FCL's contact estimate, which is
  // clamped to what the bounding spheres allow (libccd's MPR depth can be far too deep).
  double overlap_depth(const Part& a, const Part& b, bool& exact) const {
    exact = true;
    const bool mesh = a.type == ShapeType::kMesh || b.type == ShapeType::kMesh;
    if (!mesh) {  // exact depths of primitives; a mesh's comes from FCL's contacts
      if (a.type == ShapeType::kBox && b.type == ShapeType::kBox) return box_box_depth(a, b);
      // A sphere: radius minus the signed distance of its centre.
      if (a.type == ShapeType::kSphere)
        return std::max(0.0, a.radius - point_signed_distance(b, a.X_W.translation()));
      if (b.type == ShapeType::kSphere)
        return std::max(0.0, b.radius - point_signed_distance(a, b.X_W.translation()));
      // A capsule is its axis grown by its radius: radius minus the axis' signed distance.
      const Part* cap = a.type == ShapeType::kCapsule ? &a : b.type == ShapeType::kCapsule ? &b : nullptr;
      if (cap) {
        const Part& other = cap == &a ? b : a;
        const double d = fcl_distance(cap->core.get(), cap->X_W, other.geometry.get(), other.X_W);
        if (d > 0.0) return std::max(0.0, cap->radius - d);
        const Eigen::Vector3d axis = cap->X_W.linear().col(2) * cap->half.z();
        const Eigen::Vector3d p0 = cap->X_W.translation() - axis, p1 = cap->X_W.translation() + axis;
        if (other.type == ShapeType::kBox) return cap->radius + segment_box_depth(p0, p1, other);
        if (other.type == ShapeType::kCapsule) {
          // Two axes that meet: the capsules overlap by both radii (less any axis clearance).
          const double dc = fcl_distance(a.core.get(), a.X_W, b.core.get(), b.X_W);
          return a.radius + b.radius - std::max(dc, 0.0);
        }
      }
    }
    exact = false;
    fcl::CollisionRequestd request;
    request.enable_contact = true;
    request.num_max_contacts = 4;
    request.gjk_solver_type = fcl::GST_LIBCCD;
    fcl::CollisionResultd result;
    fcl::collide(a.geometry.get(), a.X_W, b.geometry.get(), b.X_W, request, result);
    double depth = 0.0;
    for (size_t k = 0; k < result.numContacts(); ++k)
      depth = std::max(depth, result.getContact(k).penetration_depth);
    return std::clamp(depth, 0.0, std::max(0.0, -lower_bound(a, b)));
  }
};

TrueGeometry::TrueGeometry(const RobotModel& robot, const Scene& scene)
    : impl_(std::make_unique<Impl>(robot)) {
  Impl& m = *impl_;
  const LinkShapes& shapes = robot.shapes;
  auto is_finger_point = [](int key) { return key >= kFingerBase; };
  for (const CapsuleLink& c : shapes.capsules) {
    if (!(c.radius > 0.0))
      throw std::invalid_argument("TrueGeometry: capsule " + c.name + " has a radius <= 0");
    // Length at home; set_posture() keeps it current.
    m.robot.push_back(make_part(c.name, ShapeType::kCapsule, c.radius, Eigen::Vector3d::Zero()));
    m.capsules.push_back({c.point_a, c.point_b, c.start, c.end});
    m.hand.push_back(is_finger_point(c.point_a) || is_finger_point(c.point_b));
  }
  if (!robot.is_chain()) {
    if (!(shapes.palm.half_extents.minCoeff() > 0.0))
      throw std::invalid_argument("TrueGeometry: the palm box has a size <= 0");
    m.palm_part = static_cast<int>(m.robot.size());
    m.robot.push_back(make_part("palm", ShapeType::kBox, 0.0, shapes.palm.half_extents));
    m.hand.push_back(true);
    m.palm_box_P.translation() = shapes.palm.center_P;
  }
  m.link_part_begin = static_cast<int>(m.robot.size());
  for (const LinkGeometry& g : shapes.geometry) {
    m.robot.push_back(link_part(g));
    m.hand.push_back(m.kin.is_hand_frame(g.frame));
    m.link_frames.emplace_back(g.frame, g.X_FG);
  }
  for (const BodyBox& b : shapes.body) {
    if (!(b.half_extents.minCoeff() > 0.0))
      throw std::invalid_argument("TrueGeometry: body box " + b.name + " has a size <= 0");
    Part p = make_part(b.name, ShapeType::kBox, 0.0, b.half_extents);
    p.X_W.matrix() = b.X_WB.matrix();
    m.bodies.push_back(std::move(p));
  }
  for (const Object& o : scene.objects) {
    m.objects.push_back(object_part(o));
    m.objects.back().X_W.matrix() = o.X_WO.matrix();
    m.support.push_back(o.support);
    m.X_WO.push_back(o.X_WO);
  }

  // Pairs. Self pairs skip neighbours: two parts of the hand (one mechanism), an arm capsule
  // and a part it shares a key point with, and the hand against the capsule ending at the palm.
  const int nr = static_cast<int>(m.robot.size());
  auto touches_palm = [&](int i) {
    return i < m.palm_part && (m.capsules[i].point_a == kPalm || m.capsules[i].point_b == kPalm);
  };
  // URDF links: only the robot's self pairs (neither adjacent nor disabled by the SRDF).
  auto self_pair = [&](int i, int j) {
    for (const auto& [x, y] : shapes.self_pairs)
      if ((m.robot[i].name == x && m.robot[j].name == y) ||
          (m.robot[i].name == y && m.robot[j].name == x))
        return true;
    return false;
  };
  auto neighbours = [&](int i, int j) {
    if (i >= m.link_part_begin || j >= m.link_part_begin) return !self_pair(i, j);
    if (m.hand[i] && m.hand[j]) return true;
    if (m.hand[i] || m.hand[j]) return touches_palm(m.hand[i] ? j : i);
    const CapsuleSpec &a = m.capsules[i], &b = m.capsules[j];
    return a.point_a == b.point_a || a.point_a == b.point_b || a.point_b == b.point_a ||
           a.point_b == b.point_b;
  };
  for (int i = 0; i < nr; ++i) {
    for (int o = 0; o < static_cast<int>(m.objects.size()); ++o)
      m.pairs.push_back({PairKind::kRobotObject, i, o, m.robot[i].name, m.objects[o].name, m.hand[i]});
    for (int b = 0; b < static_cast<int>(m.bodies.size()); ++b)
      m.pairs.push_back({PairKind::kRobotBody, i, b, m.robot[i].name, m.bodies[b].name, m.hand[i]});
  }
  for (int i = 0; i < nr; ++i)
    for (int j = i + 1; j < nr; ++j)
      if (!neighbours(i, j))
        m.pairs.push_back({PairKind::kRobotSelf, i, j, m.robot[i].name, m.robot[j].name, m.hand[i]});
  for (int i = 0; i < static_cast<int>(m.objects.size()); ++i) {
    for (int j = i + 1; j < static_cast<int>(m.objects.size()); ++j)
      m.pairs.push_back({PairKind::kObjectObject, i, j, m.objects[i].name, m.objects[j].name, false});
    for (int b = 0; b < static_cast<int>(m.bodies.size()); ++b)
      m.pairs.push_back({PairKind::kObjectBody, i, b, m.objects[i].name, m.bodies[b].name, false});
  }
  set_posture(robot.home);
}

TrueGeometry::~TrueGeometry() = default;
TrueGeometry::TrueGeometry(TrueGeometry&&) noexcept = default;
TrueGeometry& TrueGeometry::operator=(TrueGeometry&&) noexcept = default;

int TrueGeometry::robot_part_count() const { return static_cast<int>(impl_->robot.size()); }
const std::string& TrueGeometry::robot_part_name(int part) const { return impl_->robot.at(part).name; }
bool TrueGeometry::is_hand_part(int part) const { return impl_->hand.at(part); }
int TrueGeometry::object_count() const { return static_cast<int>(impl_->objects.size()); }
int TrueGeometry::object_index(const std::string& name) const {
  for (size_t i = 0; i < impl_->objects.size(); ++i)
    if (impl_->objects[i].name == name) return static_cast<int>(i);
  return -1;
}
const std::string& TrueGeometry::object_name(int object) const { return impl_->objects.at(object).name; }
bool TrueGeometry::is_support(int object) const { return impl_->support.at(object); }
int TrueGeometry::body_count() const { return static_cast<int>(impl_->bodies.size()); }

void TrueGeometry::set_held(const std::string& object, const Eigen::Isometry3d& X_PO) {
  const int i = object_index(object);
  if (i < 0) throw std::invalid_argument("TrueGeometry::set_held: no object named " + object);
  clear_held();
  impl_->held = i;
  impl_->X_PO = X_PO;
  impl_->update_object(i);
}

void TrueGeometry::clear_held() {
  Impl& m = *impl_;
  if (m.held < 0) return;
  m.X_WO[m.held] = m.data.X_WF[m.kin.palm_frame()] * m.X_PO;
  m.held = -1;
}

int TrueGeometry::held() const { return impl_->held; }

void TrueGeometry::set_object_pose(const std::string& object, const Eigen::Isometry3d& X_WO) {
  const int i = object_index(object);
  if (i < 0) throw std::invalid_argument("TrueGeometry::set_object_pose: no object named " + object);
  if (i == impl_->held) impl_->held = -1;
  impl_->X_WO[i] = X_WO;
  impl_->update_object(i);
}

Eigen::Isometry3d TrueGeometry::object_pose(int object) const {
  Eigen::Isometry3d X;
  X.matrix() = impl_->objects.at(object).X_W.matrix();
  return X;
}

void TrueGeometry::set_posture(const Eigen::VectorXd& q) {
  Impl& m = *impl_;
  if (q.size() != m.kin.dof())
    throw std::invalid_argument("TrueGeometry::set_posture: posture of size " +
                                std::to_string(q.size()) + ", expected " +
                                std::to_string(m.kin.dof()));
  m.kin.forward(q, m.data);
  for (size_t i = 0; i < m.capsules.size(); ++i) {
    const CapsuleSpec& c = m.capsules[i];
    const Eigen::Vector3d a = m.kin.point(m.data, c.point_a), b = m.kin.point(m.data, c.point_b);
    const Eigen::Vector3d p0 = a + c.start * (b - a), p1 = a + c.end * (b - a);
    const double length = (p1 - p0).norm();
    Part& p = m.robot[i];
    if (std::abs(length - p.capsule->lz) > 1e-12) {
      p.capsule->lz = length;
      p.core_capsule->lz = length;
      p.capsule->computeLocalAABB();
      p.core_capsule->computeLocalAABB();
      p.half.z() = length / 2.0;
      p.bound_radius = length / 2.0 + p.radius;
    }
    // Any rotation taking z to the axis: a capsule is symmetric about it.
    p.X_W.linear() = length > 1e-12 ? Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(),
                                                                         (p1 - p0) / length)
                                          .toRotationMatrix()
                                    : Eigen::Matrix3d::Identity();
    p.X_W.translation() = 0.5 * (p0 + p1);
  }
  if (m.palm_part >= 0)
    m.robot[m.palm_part].X_W.matrix() = (m.data.X_WF[m.kin.palm_frame()] * m.palm_box_P).matrix();
  for (std::size_t k = 0; k < m.link_frames.size(); ++k) {
    const auto& [frame, X_FG] = m.link_frames[k];
    m.robot[static_cast<std::size_t>(m.link_part_begin) + k].X_W.matrix() =
        (m.data.X_WF[static_cast<std::size_t>(frame)] * X_FG).matrix();
  }
  if (m.held >= 0) m.update_object(m.held);
}

const Kinematics& TrueGeometry::kinematics() const { return impl_->kin; }
const KinematicsData& TrueGeometry::kinematics_data() const { return impl_->data; }

int TrueGeometry::pair_count() const { return static_cast<int>(impl_->pairs.size()); }
const GeometryPair& TrueGeometry::pair(int i) const { return impl_->pairs.at(i); }

bool TrueGeometry::pair_active(int i) const {
  const GeometryPair& p = impl_->pairs[i];
  const int held = impl_->held;
  switch (p.kind) {
    case PairKind::kObjectObject: return held >= 0 && (p.a == held || p.b == held);
    case PairKind::kObjectBody: return held >= 0 && p.a == held;
    default: return true;
  }
}

bool TrueGeometry::pair_is_grasp(int i) const {
  const GeometryPair& p = impl_->pairs[i];
  return p.kind == PairKind::kRobotObject && p.a_hand && p.b == impl_->held;
}

double TrueGeometry::pair_distance(int i, double skip_above, DistanceRecord* record) {
  Impl& m = *impl_;
  const GeometryPair& pr = m.pairs.at(i);
  const Part& a = m.part_a(pr);
  const Part& b = m.part_b(pr);
  double lb = lower_bound(a, b);
  if (lb > skip_above) return lb;
  // Since its last exact distance d, no point of a rigid part has moved more than
  // |Δt| + θ·reach (θ the rotation's angle, reach the farthest point from its frame's origin),
  // so the pair is at least d − that − the other's: near poses need no new query.
  m.measured.resize(m.pairs.size());
  Impl::Measured& last = m.measured[static_cast<std::size_t>(i)];
  const auto moved = [](const Part& p, const fcl::Transform3d& then) {
    const double c = std::clamp(((p.X_W.linear() * then.linear().transpose()).trace() - 1.0) / 2.0, -1.0, 1.0);
    const double angle = std::acos(c) + 1e-7;  // acos loses ~1e-8 rad near 1
    return (p.X_W.translation() - then.translation()).norm() +
           angle * (p.bound_center.norm() + p.bound_radius);
  };
  if (last.distance > 0.0 && a.type != ShapeType::kCapsule && b.type != ShapeType::kCapsule) {
    lb = std::max(lb, last.distance - moved(a, last.X_a) - moved(b, last.X_b));
    if (lb > skip_above) return lb;
  }
  Eigen::Vector3d pa = Eigen::Vector3d::Zero(), pb = Eigen::Vector3d::Zero();
  double d = 0.0;
  bool exact = true;
  try {
    d = fcl_distance(a.geometry.get(), a.X_W, b.geometry.get(), b.X_W, record ? &pa : nullptr,
                     record ? &pb : nullptr);
    last = {d, a.X_W, b.X_W};
    if (d < 0.0) d = -m.overlap_depth(a, b, exact);
  } catch (const std::exception& e) {
    throw std::runtime_error("TrueGeometry: FCL failed on " + describe(a) + " and " +
                             describe(b) + ": " + e.what());
  }
  if (record) {
    record->distance = d;
    record->pair = i;
    record->depth_exact = exact;
    record->p_part_W = pa;
    record->p_other_W = pb;
    record->part = pr.a_name;
    record->other = pr.b_name;
    // The carried object is the robot's side of its pairs.
    if (pr.kind == PairKind::kObjectObject && pr.b == m.held) {
      record->part = pr.b_name;
      record->other = pr.a_name;
      std::swap(record->p_part_W, record->p_other_W);
    }
    if (pr.kind == PairKind::kObjectObject || pr.kind == PairKind::kObjectBody)
      record->part = "held:" + record->part;
  }
  return d;
}

double TrueGeometry::min_distance(const Eigen::VectorXd& q, DistanceRecord* worst) {
  set_posture(q);
  double best = kInf;
  int best_pair = -1;
  for (int i = 0; i < pair_count(); ++i) {
    if (!pair_active(i) || pair_is_grasp(i)) continue;
    const double d = pair_distance(i, best);
    if (d < best) {
      best = d;
      best_pair = i;
    }
  }
  // Once more for the record: nearest points and names only for the winner.
  if (worst && best_pair >= 0) pair_distance(best_pair, kInf, worst);
  return best;
}

bool TrueGeometry::collision_free(const Eigen::VectorXd& q, double margin) {
  set_posture(q);
  for (int i = 0; i < pair_count(); ++i) {
    if (!pair_active(i) || pair_is_grasp(i)) continue;
    if (pair_distance(i, margin) < margin) return false;
  }
  return true;
}

}  // namespace hump
