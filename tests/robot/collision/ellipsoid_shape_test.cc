// Why robot/collision has its own Bullet ellipsoid: the plain scaled btMultiSphereShape is exact
// on its principal axes only.

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "robot/collision/internal_ellipsoid_shape.h"

namespace sfnn::robot::internal {
namespace {

// Signed distance Bullet measures between `shape` at `pose` and the plane z = 0.
double distance_to_floor(btConvexShape& shape, const btTransform& pose) {
  btDefaultCollisionConfiguration configuration;
  btCollisionDispatcher dispatcher(&configuration);
  btDbvtBroadphase broadphase;
  btCollisionWorld world(&dispatcher, &broadphase, &configuration);
  std::vector<btScalar> vertices = {-5, -5, 0, 5, -5, 0, 5, 5, 0, -5, 5, 0};
  std::vector<int> indices = {0, 1, 2, 0, 2, 3};
  btTriangleIndexVertexArray arrays(2, indices.data(), 3 * sizeof(int), 4, vertices.data(),
                                    3 * sizeof(btScalar));
  btBvhTriangleMeshShape mesh(&arrays, true);
  btCollisionObject floor;
  floor.setCollisionShape(&mesh);
  btCollisionObject body;
  body.setCollisionShape(&shape);
  body.setWorldTransform(pose);
  struct Nearest : btCollisionWorld::ContactResultCallback {
    double distance = 1e9;
    btScalar addSingleResult(btManifoldPoint& p, const btCollisionObjectWrapper*, int, int,
                             const btCollisionObjectWrapper*, int, int) override {
      distance = std::min(distance, static_cast<double>(p.getDistance()));
      return 0;
    }
  } nearest;
  nearest.m_closestDistanceThreshold = 0.1f;
  world.contactPairTest(&body, &floor, nearest);
  return nearest.distance;
}

// An ellipsoid (0.07, 0.07, 0.19) turned by `tilt` about y, its lowest point `gap` above z = 0:
// that point is sqrt((a sin t)^2 + (c cos t)^2) below the centre.
btTransform tilted(double tilt, double gap) {
  const double a = 0.07;
  const double c = 0.19;
  const double depth =
      std::sqrt(a * a * std::sin(tilt) * std::sin(tilt) + c * c * std::cos(tilt) * std::cos(tilt));
  btTransform pose;
  pose.setIdentity();
  pose.setRotation(btQuaternion(btVector3(0, 1, 0), static_cast<btScalar>(tilt)));
  pose.setOrigin(btVector3(0.3f, 0.2f, static_cast<btScalar>(depth + gap)));
  return pose;
}

TEST(EllipsoidShape, ExactAtEveryTilt) {
  const btVector3 axes(0.07f, 0.07f, 0.19f);
  EllipsoidShape shape(axes, std::min(btScalar(0.01), EllipsoidShape::safe_margin(axes)));
  for (double tilt_deg : {0.0, 20.0, 45.0, 70.0, 90.0}) {
    for (double gap : {0.05, 0.0, -0.02}) {
      EXPECT_NEAR(distance_to_floor(shape, tilted(tilt_deg * M_PI / 180, gap)), gap, 1e-4)
          << tilt_deg << " deg, gap " << gap;
    }
  }
}

TEST(EllipsoidShape, PlainScaledMultiSphereIsShortOffAxis) {
  const btVector3 centre(0, 0, 0);
  const btScalar radius = 1;
  btMultiSphereShape plain(&centre, &radius, 1);
  plain.setMargin(0.01f);
  plain.setLocalScaling(btVector3(0.07f, 0.07f, 0.19f));
  // Right on the axes it agrees...
  EXPECT_NEAR(distance_to_floor(plain, tilted(0.0, -0.02)), -0.02, 1e-4);
  // ...at 45 degrees a touching ellipsoid looks 9 mm clear and a 2 cm overlap 8 mm shallow.
  EXPECT_GT(distance_to_floor(plain, tilted(M_PI / 4, 0.0)), 0.005);
  EXPECT_GT(distance_to_floor(plain, tilted(M_PI / 4, -0.02)), -0.015);
}

TEST(EllipsoidShape, MarginStaysBelowTheCurvature) {
  // Smallest radius of curvature of (0.07, 0.07, 0.19) is 0.07^2 / 0.19 at the side.
  EXPECT_NEAR(EllipsoidShape::safe_margin(btVector3(0.07f, 0.07f, 0.19f)), 0.5 * 0.07 * 0.07 / 0.19,
              1e-7);
  // The cached box follows the scaling set after construction; Bullet widens it by the margin.
  EllipsoidShape shape(btVector3(0.1f, 0.2f, 0.3f), 0.01f);
  btVector3 lo;
  btVector3 hi;
  btTransform identity;
  identity.setIdentity();
  shape.getAabb(identity, lo, hi);
  EXPECT_NEAR(hi.x(), 0.1 + 0.01, 1e-6);
  EXPECT_NEAR(hi.y(), 0.2 + 0.01, 1e-6);
  EXPECT_NEAR(hi.z(), 0.3 + 0.01, 1e-6);
  EXPECT_NEAR(lo.z(), -0.3 - 0.01, 1e-6);
}

}  // namespace
}  // namespace sfnn::robot::internal
