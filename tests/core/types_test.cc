#include "core/types.h"

#include <gtest/gtest.h>

namespace sfnn {
namespace {

TEST(LookAt, OpticalFrameLooksDownXWithZUp) {
  const Pose X_WC = look_at(Vec3(1, 2, 3), Vec3(5, 2, 3));
  // z forward = +x, x right = -y (facing +x with z up), y down = -z.
  EXPECT_TRUE(X_WC.linear().col(2).isApprox(Vec3(1, 0, 0)));
  EXPECT_TRUE(X_WC.linear().col(0).isApprox(Vec3(0, -1, 0)));
  EXPECT_TRUE(X_WC.linear().col(1).isApprox(Vec3(0, 0, -1)));
  EXPECT_TRUE(X_WC.translation().isApprox(Vec3(1, 2, 3)));
  EXPECT_NEAR(X_WC.linear().determinant(), 1.0, 1e-12);
}

TEST(LookAt, StraightUpStillGivesARotation) {
  const Pose X_WC = look_at(Vec3(0, 0, 0), Vec3(0, 0, 2));
  EXPECT_TRUE(X_WC.linear().col(2).isApprox(Vec3(0, 0, 1)));
  EXPECT_TRUE((X_WC.linear().transpose() * X_WC.linear()).isIdentity(1e-12));
  EXPECT_NEAR(X_WC.linear().determinant(), 1.0, 1e-12);
}

TEST(Angles, DegreesRadians) {
  EXPECT_DOUBLE_EQ(deg_to_rad(180.0), kPi);
  EXPECT_DOUBLE_EQ(rad_to_deg(kPi / 2), 90.0);
}

}  // namespace
}  // namespace sfnn
