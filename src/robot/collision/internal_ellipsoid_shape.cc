#include "robot/collision/internal_ellipsoid_shape.h"

#include <algorithm>

namespace sfnn::robot::internal {
namespace {

const btVector3 kOrigin(0, 0, 0);
const btScalar kUnitRadius = 1;

}  // namespace

EllipsoidShape::EllipsoidShape(const btVector3& semi_axes, btScalar margin)
    : btMultiSphereShape(&kOrigin, &kUnitRadius, 1) {
  setMargin(margin);
  setLocalScaling(semi_axes);  // also recomputes the cached bounding box, with this support
}

btVector3 EllipsoidShape::support(const btVector3& direction) const {
  btVector3 v = direction;
  if (v.length2() < SIMD_EPSILON * SIMD_EPSILON) v.setValue(1, 0, 0);
  v.normalize();
  const btVector3& s = getLocalScaling();
  const btVector3 sv = s * v;
  return s * sv / sv.length() - v * getMargin();
}

btVector3 EllipsoidShape::localGetSupportingVertexWithoutMargin(const btVector3& direction) const {
  return support(direction);
}

void EllipsoidShape::batchedUnitVectorGetSupportingVertexWithoutMargin(const btVector3* directions,
                                                                       btVector3* support_out,
                                                                       int count) const {
  for (int i = 0; i < count; ++i) support_out[i] = support(directions[i]);
}

btScalar EllipsoidShape::safe_margin(const btVector3& semi_axes) {
  btScalar smallest = semi_axes.x();
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      if (i != j) smallest = std::min(smallest, semi_axes[i] * semi_axes[i] / semi_axes[j]);
    }
  }
  return btScalar(0.5) * smallest;
}

}  // namespace sfnn::robot::internal
