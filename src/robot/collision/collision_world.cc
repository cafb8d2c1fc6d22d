#include "robot/collision/collision_world.h"

#include <btBulletCollisionCommon.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <stdexcept>

#include "robot/collision/internal_ellipsoid_shape.h"
#include "robot/kinematics.h"
#include "world/free_space.h"

namespace sfnn::robot {
namespace {

btVector3 to_bt(const Vec3& v) {
  return btVector3(static_cast<btScalar>(v.x()), static_cast<btScalar>(v.y()),
                   static_cast<btScalar>(v.z()));
}

Vec3 from_bt(const btVector3& v) { return Vec3(v.x(), v.y(), v.z()); }

btTransform to_bt(const Pose& X) {
  const Mat3& R = X.linear();
  const btMatrix3x3 basis(static_cast<btScalar>(R(0, 0)), static_cast<btScalar>(R(0, 1)),
                          static_cast<btScalar>(R(0, 2)), static_cast<btScalar>(R(1, 0)),
                          static_cast<btScalar>(R(1, 1)), static_cast<btScalar>(R(1, 2)),
                          static_cast<btScalar>(R(2, 0)), static_cast<btScalar>(R(2, 1)),
                          static_cast<btScalar>(R(2, 2)));
  return btTransform(basis, to_bt(Vec3(X.translation())));
}

// Bullet's margin for an ellipsoid: inside the surface, below its smallest curvature radius.
constexpr btScalar kMaxMargin = 0.01f;

// Keeps the nearest (deepest) point Bullet reports for one pair of bodies.
struct NearestPointCallback : btCollisionWorld::ContactResultCallback {
  const btCollisionObject* body_a = nullptr;
  const btCollisionObject* scene = nullptr;
  bool found = false;
  double distance = 0.0;
  btVector3 point_a;
  btVector3 point_b;
  int triangle = -1;

  btScalar addSingleResult(btManifoldPoint& point, const btCollisionObjectWrapper* wrap0, int,
                           int index0, const btCollisionObjectWrapper* wrap1, int,
                           int index1) override {
    const double d = point.getDistance();
    if (found && d >= distance) return 0;
    found = true;
    distance = d;
    // positionWorldOnA lies on wrap0's body.
    const bool a_first = wrap0->getCollisionObject() == body_a;
    point_a = a_first ? point.m_positionWorldOnA : point.m_positionWorldOnB;
    point_b = a_first ? point.m_positionWorldOnB : point.m_positionWorldOnA;
    if (scene != nullptr) {
      triangle = wrap1->getCollisionObject() == scene   ? index1
                 : wrap0->getCollisionObject() == scene ? index0
                                                        : -1;
    }
    return 0;
  }
};

// True when `p`, a point on `plane`, lies inside its rectangle and outside every manhole hole
// cut in it.
bool on_steel_of(const world::GtPlane& plane, const Vec3& p, const world::GroundTruth& truth) {
  const Vec3 d = p - plane.centre;
  if (std::abs(d.dot(plane.u_axis)) > plane.half_size.x() ||
      std::abs(d.dot(plane.v_axis)) > plane.half_size.y()) {
    return false;
  }
  for (const world::GtManhole& m : truth.manholes) {
    if (!world::is_face_of(plane, m)) continue;
    const Vec3 minor = m.normal.cross(m.major_axis).normalized();
    const Vec3 r = p - m.centre;
    const double x = r.dot(m.major_axis) / m.semi_major, y = r.dot(minor) / m.semi_minor;
    if (x * x + y * y < 1.0) return false;
  }
  return true;
}

}  // namespace

const NameTable<Measure>& measures() {
  static const NameTable<Measure> kNames = {
      {"mesh", Measure::kMesh}, {"plane", Measure::kPlane}, {"wall", Measure::kWall}};
  return kNames;
}

const char* to_string(Measure measure) { return name_of(measures(), measure).c_str(); }

std::vector<int> CollisionReport::links_in_contact() const {
  std::vector<int> links;
  for (const Proximity& p : contacts) {
    links.push_back(p.link_a);
    if (p.link_b != Proximity::kScene) links.push_back(p.link_b);
  }
  std::sort(links.begin(), links.end());
  links.erase(std::unique(links.begin(), links.end()), links.end());
  return links;
}

std::string CollisionOptions::check() const {
  if (!(distance_range > 0.0) || !std::isfinite(distance_range)) {
    return "distance_range must be a positive number of metres";
  }
  if (!(contact_distance >= 0.0) || contact_distance >= distance_range) {
    return "contact_distance must be >= 0 and below distance_range";
  }
  if (!(sweep_step > 0.0) || !std::isfinite(sweep_step)) {
    return "sweep_step must be a positive number of metres";
  }
  return "";
}

struct CollisionWorld::Impl {
  RobotModel model;
  CollisionOptions options;

  btDefaultCollisionConfiguration configuration;
  btCollisionDispatcher dispatcher{&configuration};
  btDbvtBroadphase broadphase;
  btCollisionWorld world{&dispatcher, &broadphase, &configuration};

  // The scene: Bullet reads the triangles in place, so they live here.
  std::vector<btScalar> vertices;
  std::vector<int> indices;
  std::vector<std::uint16_t> triangle_part;
  std::unique_ptr<btTriangleIndexVertexArray> mesh_arrays;
  std::unique_ptr<btBvhTriangleMeshShape> mesh_shape;
  std::unique_ptr<btCollisionObject> scene;
  // The scene's ground truth, when given: planes for exact depths, walls for the free space.
  std::optional<world::GroundTruth> truth;
  std::optional<world::TunnelWalls> walls;

  std::vector<std::unique_ptr<internal::EllipsoidShape>> shapes;  // one per link
  std::vector<std::unique_ptr<btCollisionObject>> bodies;         // one per link
  std::vector<Pose> X_LE;  // ellipsoid centre frame in its link frame
  std::vector<std::pair<int, int>> pairs;
  Eigen::VectorXd reach;
  std::vector<Pose> X_WL;              // scratch
  std::vector<Proximity> scene_found;  // scratch: Bullet's scene pairs, measured on planes

  Impl(const RobotModel& robot, const CollisionOptions& opts) : model(robot), options(opts) {
    const std::string problem = options.check();
    if (!problem.empty()) throw std::invalid_argument("CollisionOptions: " + problem);
    for (const Ellipsoid& ellipsoid : model.ellipsoids()) {
      const btVector3 semi_axes = to_bt(ellipsoid.semi_axes);
      const btScalar margin =
          std::min(kMaxMargin, internal::EllipsoidShape::safe_margin(semi_axes));
      shapes.push_back(std::make_unique<internal::EllipsoidShape>(semi_axes, margin));
      auto body = std::make_unique<btCollisionObject>();
      body->setCollisionShape(shapes.back().get());
      bodies.push_back(std::move(body));
      Pose X = Pose::Identity();
      X.translation() = ellipsoid.centre;
      X_LE.push_back(X);
    }
    reach = robot::reach_per_joint(model);
  }

  void add_scene(const world::TriangleMesh& mesh) {
    vertices.reserve(mesh.vertices.size() * 3);
    for (const Vec3f& v : mesh.vertices) {
      for (int k = 0; k < 3; ++k) vertices.push_back(static_cast<btScalar>(v[k]));
    }
    indices.reserve(mesh.triangles.size() * 3);
    for (const auto& t : mesh.triangles) {
      for (std::uint32_t i : t) indices.push_back(static_cast<int>(i));
    }
    triangle_part = mesh.triangle_part;
    mesh_arrays = std::make_unique<btTriangleIndexVertexArray>(
        static_cast<int>(mesh.triangles.size()), indices.data(), 3 * static_cast<int>(sizeof(int)),
        static_cast<int>(mesh.vertices.size()), vertices.data(),
        3 * static_cast<int>(sizeof(btScalar)));
    mesh_shape = std::make_unique<btBvhTriangleMeshShape>(mesh_arrays.get(), true);
    scene = std::make_unique<btCollisionObject>();
    scene->setCollisionShape(mesh_shape.get());
  }

  void make_pairs() {
    const int links = static_cast<int>(model.links().size());
    if (scene) {
      for (int link = 1; link < links; ++link) pairs.emplace_back(link, Proximity::kScene);
    }
    for (int a = 0; a < links; ++a) {
      for (int b = a + 2; b < links; ++b) pairs.emplace_back(a, b);
    }
  }

  // A link's ellipsoid as placed by the last link_poses().
  world::EllipsoidBody body_of(int link) const {
    const auto l = static_cast<std::size_t>(link);
    const Ellipsoid& e = model.ellipsoids()[l];
    world::EllipsoidBody body;
    body.centre = X_WL[l] * e.centre;
    body.rotation = X_WL[l].linear();
    body.semi_axes = e.semi_axes;
    return body;
  }

  // Bullet's distance to a triangle of a planar part is the distance to that triangle alone: a
  // small triangle of a finely meshed plate, or a backing skin, reports a depth that is not the
  // depth past the plate's face. Where the part is planar, the link's centre is on the plane's
  // free side and the link's deepest point lies over the plate's steel (inside its rectangle, not
  // over a hole), the depth is measured from the plane instead. Wall plates are left to the wall
  // model. The result waits in scene_found until add_scene_proximity.
  void measure_on_plane(Proximity p) {
    const world::Part* part = truth->part(p.part);
    const world::GtPlane* plane = part ? truth->plane(part->plane_id) : nullptr;
    if (plane != nullptr && part->kind == world::PartKind::kWallPlate && walls && !walls->empty()) {
      return;  // the wall model measures it
    }
    if (plane != nullptr) {
      const world::EllipsoidBody body = body_of(p.link_a);
      const world::SurfaceDepth d = world::depth_past_plane(body, *plane);
      if (plane->signed_distance(body.centre) > 0.0 && on_steel_of(*plane, d.deepest, *truth)) {
        p.distance = d.depth;
        p.point_a = d.deepest;
        p.point_b = d.deepest - d.depth * plane->normal;
        p.measure = Measure::kPlane;
      }
    }
    scene_found.push_back(p);
  }

  // The link's proximity to the scene: what the triangles gave, or the wall model when that is
  // nearer (or deeper), within the distance range.
  void add_scene_proximity(int link, CollisionReport& report) {
    std::optional<Proximity> best;
    for (const Proximity& p : scene_found) {
      if (p.link_a == link) best = p;
    }
    if (walls && !walls->empty()) {
      const world::SurfaceDepth d = walls->deepest(body_of(link));
      if (d.depth <= options.distance_range && (!best || d.depth < best->distance)) {
        const world::GtPlane* plane = truth->plane(d.plane_id);
        Proximity p;
        p.link_a = link;
        p.distance = d.depth;
        p.point_a = d.deepest;
        p.point_b = d.deepest - d.depth * plane->normal;
        p.part = static_cast<std::uint16_t>(plane->id);
        p.measure = Measure::kWall;
        best = p;
      }
    }
    if (best && best->distance <= options.distance_range) report.near.push_back(*best);
  }

  CollisionReport check(const Pose& X_WB, const JointVector& q) {
    link_poses(model, X_WB, q, X_WL);
    for (std::size_t i = 0; i < bodies.size(); ++i) {
      bodies[i]->setWorldTransform(to_bt(X_WL[i] * X_LE[i]));
    }
    CollisionReport report;
    for (const auto& [a, b] : pairs) {
      NearestPointCallback callback;
      callback.m_closestDistanceThreshold = static_cast<btScalar>(options.distance_range);
      callback.body_a = bodies[static_cast<std::size_t>(a)].get();
      btCollisionObject* other =
          b == Proximity::kScene ? scene.get() : bodies[static_cast<std::size_t>(b)].get();
      if (b == Proximity::kScene) callback.scene = scene.get();
      world.contactPairTest(bodies[static_cast<std::size_t>(a)].get(), other, callback);
      if (!callback.found || callback.distance > options.distance_range) continue;
      Proximity p;
      p.link_a = a;
      p.link_b = b;
      p.distance = callback.distance;
      p.point_a = from_bt(callback.point_a);
      p.point_b = from_bt(callback.point_b);
      if (b == Proximity::kScene && callback.triangle >= 0 &&
          callback.triangle < static_cast<int>(triangle_part.size())) {
        p.triangle = callback.triangle;
        p.part = triangle_part[static_cast<std::size_t>(callback.triangle)];
      }
      if (b == Proximity::kScene && truth) {
        measure_on_plane(p);
      } else {
        report.near.push_back(p);
      }
    }
    if (truth) {
      for (const auto& [a, b] : pairs) {
        if (b == Proximity::kScene) add_scene_proximity(a, report);
      }
      scene_found.clear();
    }
    std::stable_sort(
        report.near.begin(), report.near.end(),
        [](const Proximity& x, const Proximity& y) { return x.distance < y.distance; });
    for (const Proximity& p : report.near) {
      if (p.distance <= options.contact_distance) report.contacts.push_back(p);
    }
    if (!report.near.empty()) report.min_distance = report.near.front().distance;
    return report;
  }

  SweepReport check_motion(const Pose& X_WB, const JointVector& q, const JointVector& dq) {
    if (dq.size() != q.size()) {
      throw std::invalid_argument("check_motion: dq has " + std::to_string(dq.size()) +
                                  " values, q has " + std::to_string(q.size()));
    }
    // No robot point moves farther than `travel` over the whole motion.
    const double travel = reach.dot(dq.cwiseAbs());
    SweepReport sweep;
    double v = 0.0;
    for (;;) {
      CollisionReport report = check(X_WB, q + v * dq);
      ++sweep.samples;
      if (report.closest() && report.min_distance < sweep.min_distance) {
        sweep.min_distance = report.min_distance;
        sweep.closest = *report.closest();
        sweep.closest_v = v;
      }
      if (report.in_contact()) {
        sweep.first_contact_v = v;
        sweep.at_first_contact = std::move(report);
        break;
      }
      if (v >= 1.0 || travel <= 0.0) break;
      // Conservative advancement: nothing can close a gap larger than the step.
      const double clearance = std::min(report.min_distance, options.distance_range);
      const double step = std::max(clearance - options.contact_distance, options.sweep_step);
      v = std::min(1.0, v + step / travel);
    }
    return sweep;
  }
};

CollisionWorld::CollisionWorld(const RobotModel& model, const CollisionOptions& options)
    : impl_(std::make_unique<Impl>(model, options)) {
  impl_->make_pairs();
}

CollisionWorld::CollisionWorld(const RobotModel& model, const world::TriangleMesh& scene,
                               const CollisionOptions& options)
    : impl_(std::make_unique<Impl>(model, options)) {
  if (scene.triangles.empty())
    throw std::invalid_argument("CollisionWorld: the scene has no triangles");
  impl_->add_scene(scene);
  impl_->make_pairs();
}

CollisionWorld::CollisionWorld(const RobotModel& model, const world::TriangleMesh& scene,
                               const world::GroundTruth& truth, const CollisionOptions& options)
    : CollisionWorld(model, scene, options) {
  impl_->truth = truth;
  impl_->walls.emplace(truth);
}

CollisionWorld::~CollisionWorld() = default;
CollisionWorld::CollisionWorld(CollisionWorld&&) noexcept = default;
CollisionWorld& CollisionWorld::operator=(CollisionWorld&&) noexcept = default;

const RobotModel& CollisionWorld::model() const { return impl_->model; }
const CollisionOptions& CollisionWorld::options() const { return impl_->options; }
bool CollisionWorld::has_free_space() const { return impl_->walls && !impl_->walls->empty(); }
const std::vector<std::pair<int, int>>& CollisionWorld::pairs() const { return impl_->pairs; }
const Eigen::VectorXd& CollisionWorld::reach_per_joint() const { return impl_->reach; }

CollisionReport CollisionWorld::check(const Pose& X_WB, const JointVector& q) {
  return impl_->check(X_WB, q);
}

SweepReport CollisionWorld::check_motion(const Pose& X_WB, const JointVector& q,
                                         const JointVector& dq) {
  return impl_->check_motion(X_WB, q, dq);
}

std::string describe(const Proximity& proximity, const RobotModel& model,
                     const std::string& part_name) {
  const auto& links = model.links();
  std::string text = links[static_cast<std::size_t>(proximity.link_a)].name + " - ";
  if (proximity.link_b == Proximity::kScene) {
    text += "scene";
    if (!part_name.empty()) text += " part '" + part_name + "'";
    if (proximity.triangle >= 0) text += " (triangle " + std::to_string(proximity.triangle) + ")";
    if (proximity.measure == Measure::kWall) text += " (wall face)";
  } else {
    text += links[static_cast<std::size_t>(proximity.link_b)].name;
  }
  char distance[32];
  std::snprintf(distance, sizeof distance, ": %.4f m", proximity.distance);
  return text + distance;
}

std::string bullet_version() {
  const int v = btGetVersion();
  return std::to_string(v / 100) + "." + std::to_string(v % 100);
}

}  // namespace sfnn::robot
