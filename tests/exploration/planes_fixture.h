#pragma once

// A plane as perception would report it, for the exploration tests.

#include "core/types.h"
#include "perception/plane.h"

namespace sfnn::exploration::fixture {

inline perception::Plane plane(const Vec3& point, const Vec3& normal, double area) {
  perception::Plane p;
  p.point = point;
  p.normal = normal.normalized();
  p.offset = p.normal.dot(point);
  p.area = area;
  return p;
}

}  // namespace sfnn::exploration::fixture
