#include "robot/attachment.h"

#include <stdexcept>

namespace sfnn::robot {

Pose attach_base(const Vec3& point, const Vec3& normal, double heading) {
  world::BaseSite site;
  site.point = point;
  site.normal = normal;
  site.heading = heading;
  return attach_base(site);
}

Pose attach_base(const world::BaseSite& site) {
  if (!(site.normal.norm() > 1e-12))
    throw std::invalid_argument("attach_base: zero surface normal");
  const Vec3 z = site.normal.normalized();
  const Vec3 x = site.forward();
  Pose X_WB = Pose::Identity();
  X_WB.linear().col(0) = x;
  X_WB.linear().col(1) = z.cross(x);
  X_WB.linear().col(2) = z;
  X_WB.translation() = site.point;
  return X_WB;
}

}  // namespace sfnn::robot
