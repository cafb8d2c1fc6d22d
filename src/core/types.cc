#include "core/types.h"

#include <cmath>
#include <stdexcept>

namespace sfnn {

Pose look_at(const Vec3& eye, const Vec3& target, const Vec3& world_up) {
  const Vec3 forward_raw = target - eye;
  if (forward_raw.norm() < 1e-12) throw std::invalid_argument("look_at: eye and target coincide");
  const Vec3 forward = forward_raw.normalized();
  Vec3 up = world_up.normalized();
  // Looking (almost) straight along `up`: any perpendicular will do; take the world axis least
  // aligned with the view so the result is stable.
  if (std::abs(forward.dot(up)) > 1.0 - 1e-9) {
    Eigen::Index axis = 0;
    forward.cwiseAbs().minCoeff(&axis);
    up = Vec3::Unit(axis);
  }
  const Vec3 right = forward.cross(up).normalized();
  const Vec3 down = forward.cross(right);
  Pose X_WC = Pose::Identity();
  X_WC.linear().col(0) = right;
  X_WC.linear().col(1) = down;
  X_WC.linear().col(2) = forward;
  X_WC.translation() = eye;
  return X_WC;
}

}  // namespace sfnn
