#pragma once

// A Bullet ellipsoid (robot/collision internal; includes Bullet).
//
// The usual Bullet ellipsoid is a btMultiSphereShape of one unit sphere with setLocalScaling(a,
// b, c) (a scaled btSphereShape silently keeps only the x scale). Its support mapping, though,
// returns the surface point (a v_x, b v_y, c v_z), which is the farthest point along v only on the
// principal axes: off-axis GJK sees a smaller body, 9 mm short at 45 degrees for a
// 0.07 x 0.07 x 0.19 m link ellipsoid. This subclass keeps the shape type and the scaling and
// returns the true support point diag(s)^2 v / |diag(s) v|.

#include <btBulletCollisionCommon.h>

namespace sfnn::robot::internal {

class EllipsoidShape : public btMultiSphereShape {
 public:
  // The margin lies inside the surface (Bullet subtracts it from the support point and adds it
  // back), so it does not change the shape; it must stay below the smallest radius of curvature,
  // min s_i^2 / s_j, or GJK's inner shape folds over.
  EllipsoidShape(const btVector3& semi_axes, btScalar margin);

  btVector3 localGetSupportingVertexWithoutMargin(const btVector3& direction) const override;
  void batchedUnitVectorGetSupportingVertexWithoutMargin(const btVector3* directions,
                                                         btVector3* support_out,
                                                         int count) const override;

  // The largest margin this ellipsoid takes: half its smallest radius of curvature.
  static btScalar safe_margin(const btVector3& semi_axes);

 private:
  btVector3 support(const btVector3& direction) const;
};

}  // namespace sfnn::robot::internal
