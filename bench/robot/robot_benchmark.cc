// The robot's per-step costs in girder_b: forward kinematics, the eq. 13 safety check of the 14
// neighbour candidates of one step (Algorithm 1: +-5 deg on each of the 7 joints) against 100k
// map points, and the Bullet ground-truth contact test of one pose, beside raw Bullet
// contactPairTest loops over the same pairs (with Bullet's stock scaled btMultiSphereShape and
// with the exact ellipsoid the project uses). Target: the 14 candidates in under 1 ms.
//
//   build/bin/bench/robot --benchmark_min_time=1

#include <benchmark/benchmark.h>
#include <btBulletCollisionCommon.h>

#include <memory>
#include <string>
#include <vector>

#include "core/random.h"
#include "robot/attachment.h"
#include "robot/collision/collision_world.h"
#include "robot/collision/internal_ellipsoid_shape.h"
#include "robot/ellipsoids.h"
#include "robot/kinematics.h"
#include "robot/robot_model.h"
#include "world/scene.h"

namespace {

using sfnn::Pose;
using sfnn::Vec3;
namespace robot = sfnn::robot;

constexpr int kMapPoints = 100000;

struct Fixture {
  robot::RobotModel model;
  sfnn::world::Scene scene;
  Pose X_WB;
  robot::JointVector q;
  std::vector<robot::JointVector> candidates;  // the 14 neighbours of q
  robot::PointMatrix points;                   // the map: obstacles and unknown voxels
  std::unique_ptr<robot::PointGrid> grid;
};

// 60k points on the tunnel's four walls (what the map knows as obstacles) and 40k in the
// unexplored volume beyond x = 3 m (unknown voxels), both as eq. 13 counts them.
robot::PointMatrix map_points(const sfnn::world::Scene& scene) {
  const auto& tunnel = *scene.truth.tunnel;
  const double length = tunnel.length;
  const double half_width = 0.5 * tunnel.width;
  const double height = tunnel.height;
  sfnn::Rng rng(2024);
  robot::PointMatrix points(3, kMapPoints);
  for (int i = 0; i < kMapPoints; ++i) {
    Vec3 p;
    if (i < 60000) {
      const double along = rng.uniform(0.0, length);
      const double around = rng.uniform(0.0, 2.0 * (tunnel.width + height));
      if (around < tunnel.width) {
        p = Vec3(along, around - half_width, 0.0);
      } else if (around < tunnel.width + height) {
        p = Vec3(along, half_width, around - tunnel.width);
      } else if (around < 2.0 * tunnel.width + height) {
        p = Vec3(along, around - tunnel.width - height - half_width, height);
      } else {
        p = Vec3(along, -half_width, around - 2.0 * tunnel.width - height);
      }
    } else {
      p = Vec3(rng.uniform(3.0, length), rng.uniform(-half_width, half_width),
               rng.uniform(0.0, height));
    }
    points.col(i) = p.cast<float>();
  }
  return points;
}

const Fixture& fixture() {
  static std::unique_ptr<Fixture> f;
  if (!f) {
    const std::string root = SFNN_SOURCE_DIR;
    f = std::make_unique<Fixture>(Fixture{robot::load_robot(root + "/robots/climber.urdf"),
                                          sfnn::world::load_scene(root + "/scenes/girder_b.yaml"),
                                          Pose::Identity(),
                                          robot::JointVector(),
                                          {},
                                          {},
                                          nullptr});
    f->X_WB = robot::attach_base(f->scene.bases.front());
    f->q = f->model.default_q();
    for (int joint = 0; joint < f->model.dof(); ++joint) {
      for (double sign : {-1.0, 1.0}) {
        robot::JointVector c = f->q;
        c[joint] += sign * sfnn::deg_to_rad(5.0);
        f->candidates.push_back(c);
      }
    }
    f->points = map_points(f->scene);
    f->grid = std::make_unique<robot::PointGrid>(f->points);
  }
  return *f;
}

void BM_ForwardKinematics(benchmark::State& state) {
  const Fixture& f = fixture();
  std::vector<Pose> X_WL;
  for (auto _ : state) {
    robot::link_poses(f.model, f.X_WB, f.q, X_WL);
    benchmark::DoNotOptimize(X_WL.data());
  }
  state.SetItemsProcessed(state.iterations());
}

void BM_CameraPose(benchmark::State& state) {
  const Fixture& f = fixture();
  for (auto _ : state) {
    Pose X_WC = robot::camera_pose(f.model, f.X_WB, f.q);
    benchmark::DoNotOptimize(X_WC);
  }
  state.SetItemsProcessed(state.iterations());
}

// One step of Algorithm 1's safety check: FK, ellipsoids and eq. 13 for all 14 candidates, with
// the map's grid built once per map update (BM_BuildPointGrid).
void BM_Eq13_14Candidates_Grid(benchmark::State& state) {
  const Fixture& f = fixture();
  std::vector<Pose> X_WL;
  std::vector<robot::PlacedEllipsoid> placed;
  int safe = 0;
  for (auto _ : state) {
    safe = 0;
    for (const robot::JointVector& q : f.candidates) {
      robot::link_poses(f.model, f.X_WB, q, X_WL);
      robot::place_ellipsoids(f.model, X_WL, robot::EllipsoidSet::kMovingLinks, placed);
      const robot::Clearance c = robot::min_algebraic_distance(placed, *f.grid);
      safe += c.safe();
    }
    benchmark::DoNotOptimize(safe);
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(f.candidates.size()));
  state.SetLabel(std::to_string(safe) + " of 14 safe, 100k points");
}

// The same against every point: eq. 13 exactly as printed, vectorised over the points.
void BM_Eq13_14Candidates_AllPoints(benchmark::State& state) {
  const Fixture& f = fixture();
  std::vector<Pose> X_WL;
  std::vector<robot::PlacedEllipsoid> placed;
  int safe = 0;
  for (auto _ : state) {
    safe = 0;
    for (const robot::JointVector& q : f.candidates) {
      robot::link_poses(f.model, f.X_WB, q, X_WL);
      robot::place_ellipsoids(f.model, X_WL, robot::EllipsoidSet::kMovingLinks, placed);
      safe += robot::min_algebraic_distance(placed, f.points).safe();
    }
    benchmark::DoNotOptimize(safe);
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(f.candidates.size()));
  state.SetLabel(std::to_string(safe) + " of 14 safe, 100k points");
}

void BM_BuildPointGrid(benchmark::State& state) {
  const Fixture& f = fixture();
  for (auto _ : state) {
    robot::PointGrid grid(f.points);
    benchmark::DoNotOptimize(grid.size());
  }
  state.SetItemsProcessed(state.iterations() * kMapPoints);
}

// The ground-truth audit of one pose: 7 link ellipsoids against girder_b's mesh and 21 pairs of
// non-adjacent links, with FK and the report.
void BM_BulletCheckPose(benchmark::State& state) {
  const Fixture& f = fixture();
  robot::CollisionWorld world(f.model, f.scene.mesh);
  std::size_t near = 0;
  for (auto _ : state) {
    const robot::CollisionReport report = world.check(f.X_WB, f.q);
    near = report.near.size();
    benchmark::DoNotOptimize(report.min_distance);
  }
  state.SetItemsProcessed(state.iterations());
  state.SetLabel(std::to_string(f.scene.mesh.triangle_count()) + " triangles, " +
                 std::to_string(near) + " pairs within 0.1 m");
}

// One candidate move audited: the sweep over a 5 deg step of the base yaw.
void BM_BulletCheckMotion5deg(benchmark::State& state) {
  const Fixture& f = fixture();
  robot::CollisionWorld world(f.model, f.scene.mesh);
  robot::JointVector dq = robot::JointVector::Zero(f.model.dof());
  dq[0] = sfnn::deg_to_rad(5.0);
  int samples = 0;
  for (auto _ : state) {
    const robot::SweepReport sweep = world.check_motion(f.X_WB, f.q, dq);
    samples = sweep.samples;
    benchmark::DoNotOptimize(sweep.min_distance);
  }
  state.SetItemsProcessed(state.iterations());
  state.SetLabel(std::to_string(samples) + " samples");
}

// Raw Bullet: the same 28 contactPairTest calls on bodies already placed, with a callback that
// keeps the smallest distance. range(0): 0 = stock scaled btMultiSphereShape, 1 = the exact
// ellipsoid (robot/collision's shape).
void BM_RawBulletContactPairTests(benchmark::State& state) {
  const Fixture& f = fixture();
  const bool exact = state.range(0) == 1;
  const auto& mesh = f.scene.mesh;
  std::vector<btScalar> vertices;
  for (const auto& v : mesh.vertices) vertices.insert(vertices.end(), {v.x(), v.y(), v.z()});
  std::vector<int> indices;
  for (const auto& t : mesh.triangles) {
    for (auto i : t) indices.push_back(static_cast<int>(i));
  }
  btTriangleIndexVertexArray arrays(static_cast<int>(mesh.triangles.size()), indices.data(),
                                    3 * sizeof(int), static_cast<int>(mesh.vertices.size()),
                                    vertices.data(), 3 * sizeof(btScalar));
  btBvhTriangleMeshShape mesh_shape(&arrays, true);
  btCollisionObject scene;
  scene.setCollisionShape(&mesh_shape);
  btDefaultCollisionConfiguration configuration;
  btCollisionDispatcher dispatcher(&configuration);
  btDbvtBroadphase broadphase;
  btCollisionWorld world(&dispatcher, &broadphase, &configuration);

  const auto X_WL = robot::link_poses(f.model, f.X_WB, f.q);
  std::vector<std::unique_ptr<btConvexShape>> shapes;
  std::vector<std::unique_ptr<btCollisionObject>> bodies;
  const btVector3 origin(0, 0, 0);
  const btScalar unit = 1;
  for (const robot::Ellipsoid& e : f.model.ellipsoids()) {
    const btVector3 axes(static_cast<btScalar>(e.semi_axes.x()),
                         static_cast<btScalar>(e.semi_axes.y()),
                         static_cast<btScalar>(e.semi_axes.z()));
    if (exact) {
      shapes.push_back(std::make_unique<robot::internal::EllipsoidShape>(axes, 0.01f));
    } else {
      auto plain = std::make_unique<btMultiSphereShape>(&origin, &unit, 1);
      plain->setMargin(0.01f);
      plain->setLocalScaling(axes);
      shapes.push_back(std::move(plain));
    }
    const Pose X = X_WL[static_cast<std::size_t>(e.link)] * Eigen::Translation3d(e.centre);
    btTransform T;
    T.setIdentity();
    const Eigen::Matrix3f R = X.linear().cast<float>();
    T.setBasis(btMatrix3x3(R(0, 0), R(0, 1), R(0, 2), R(1, 0), R(1, 1), R(1, 2), R(2, 0), R(2, 1),
                           R(2, 2)));
    T.setOrigin(btVector3(static_cast<btScalar>(X.translation().x()),
                          static_cast<btScalar>(X.translation().y()),
                          static_cast<btScalar>(X.translation().z())));
    bodies.push_back(std::make_unique<btCollisionObject>());
    bodies.back()->setCollisionShape(shapes.back().get());
    bodies.back()->setWorldTransform(T);
  }
  struct Nearest : btCollisionWorld::ContactResultCallback {
    double distance = 1e9;
    btScalar addSingleResult(btManifoldPoint& p, const btCollisionObjectWrapper*, int, int,
                             const btCollisionObjectWrapper*, int, int) override {
      distance = std::min(distance, static_cast<double>(p.getDistance()));
      return 0;
    }
  };
  const int links = static_cast<int>(bodies.size());
  double nearest = 0.0;
  for (auto _ : state) {
    Nearest callback;
    callback.m_closestDistanceThreshold = 0.1f;
    for (int a = 1; a < links; ++a)
      world.contactPairTest(bodies[static_cast<std::size_t>(a)].get(), &scene, callback);
    for (int a = 0; a < links; ++a) {
      for (int b = a + 2; b < links; ++b) {
        world.contactPairTest(bodies[static_cast<std::size_t>(a)].get(),
                              bodies[static_cast<std::size_t>(b)].get(), callback);
      }
    }
    // DoNotOptimize(double&) ("+m,r") zeroed the double here with GCC 12 -O2; pass the object.
    benchmark::DoNotOptimize(callback);
    nearest = callback.distance;
  }
  state.SetItemsProcessed(state.iterations());
  state.SetLabel(std::string(exact ? "exact ellipsoid" : "stock btMultiSphereShape") +
                 ", nearest " + std::to_string(nearest) + " m");
}

}  // namespace

BENCHMARK(BM_ForwardKinematics);
BENCHMARK(BM_CameraPose);
BENCHMARK(BM_Eq13_14Candidates_Grid)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Eq13_14Candidates_AllPoints)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_BuildPointGrid)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_BulletCheckPose)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_BulletCheckMotion5deg)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_RawBulletContactPairTests)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

BENCHMARK_MAIN();
