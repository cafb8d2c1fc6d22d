#include "exploration/objective.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"

namespace sfnn::exploration {

double TunnelObjective::plane_score(const robot::CameraRay& camera,
                                    const perception::Plane& plane) {
  const double phi = std::abs(camera.direction.dot(plane.normal));  // eq. 3
  const double d1 = (camera.centre - plane.point).norm();           // eq. 4
  if (!(d1 > 0.0)) return 0.0;
  return std::abs(plane.area * (1.0 - phi) / d1);  // eq. 5
}

double TunnelObjective::score(const robot::CameraRay& camera, const ObjectiveInput& input) const {
  double g = 0.0;  // eq. 6
  for (const perception::Plane& plane : input.planes) g += plane_score(camera, plane);
  return g;
}

double ManholeObjective::angle_score(double angle) {
  // Eq. 7 as printed, |acos(|n_c . n|) - pi/4| / (pi/4), on [0, pi/4], where the sentence and the
  // formula agree (1 head-on, 0 at 45 degrees); beyond, 0, as the sentence says ("desirable to
  // undesirable"), where the printed formula would rise again to 1 at 90 degrees.
  return std::max(0.0, 1.0 - angle / (kPi / 4));
}

double ManholeObjective::distance_score(const robot::CameraRay& camera,
                                        const perception::Plane& plane) const {
  const double d2 = std::abs(plane.normal.dot(camera.centre - plane.point));  // eq. 8, read
  return std::max(0.0, 1.0 - std::abs(d2 - params_.d_star));                  // eq. 9
}

double ManholeObjective::centre_score(const robot::CameraRay& camera,
                                      const std::optional<Vec3>& p_mc) {
  if (!p_mc) return 0.0;  // no a-priori context
  const Vec3 offset = *p_mc - camera.centre;
  const double along = offset.dot(camera.direction);
  if (along <= 0.0) return 0.0;  // behind the camera: the centre ray cannot point at it
  const double off_ray = (offset - along * camera.direction).norm();
  return std::max(0.0, 1.0 - off_ray);  // eq. 10, read
}

double ManholeObjective::angle_score_printed(double angle) {
  return std::abs(angle - kPi / 4) / (kPi / 4);  // eq. 7 as printed
}

double ManholeObjective::distance_score_printed(const robot::CameraRay& camera,
                                                const perception::Plane& plane) const {
  const double d2 = 1.0 - (plane.normal.dot(camera.centre - plane.point) - params_.d_star);
  return std::max(0.0, 1.0 - std::abs(d2 - params_.d_star));  // eq. 8 and 9 as printed
}

double ManholeObjective::centre_score_printed(const robot::CameraRay& camera,
                                              const std::optional<Vec3>& p_mc) {
  if (!p_mc) return 0.0;
  return 1.0 - (camera.centre - *p_mc).norm();  // eq. 10 as printed
}

bool ManholeObjective::kept(const robot::CameraRay& camera, const perception::Plane& plane) const {
  const double phi = std::clamp(std::abs(camera.direction.dot(plane.normal)), 0.0, 1.0);
  const double angle = std::acos(phi);
  return angle <= deg_to_rad(params_.theta_ignore_deg) &&
         (camera.centre - plane.point).norm() <= params_.d_max;
}

double ManholeObjective::plane_score(const robot::CameraRay& camera, const perception::Plane& plane,
                                     const std::optional<Vec3>& p_mc) const {
  if (!kept(camera, plane)) return 0.0;
  const double angle =
      std::acos(std::clamp(std::abs(camera.direction.dot(plane.normal)), 0.0, 1.0));
  const bool printed7 = params_.eq7 == Reading::kPrinted;
  const bool printed8_10 = params_.eq8_10 == Reading::kPrinted;
  const double s_angle = printed7 ? angle_score_printed(angle) : angle_score(angle);
  const double s_dist =
      printed8_10 ? distance_score_printed(camera, plane) : distance_score(camera, plane);
  const double s_centre =
      printed8_10 ? centre_score_printed(camera, p_mc) : centre_score(camera, p_mc);
  return plane.area * (s_angle + s_dist + s_centre);  // eq. 11
}

double ManholeObjective::score(const robot::CameraRay& camera, const ObjectiveInput& input) const {
  double g = 0.0;  // eq. 12
  for (const perception::Plane& plane : input.planes) {
    g += plane_score(camera, plane, input.manhole_centre);
  }
  return g;
}

WeightedObjective::WeightedObjective(const ObjectiveParams& params) {
  for (const ObjectiveParams::Term& term : params.weighted.terms) {
    if (term.objective == "weighted") throw UsageError("a weighted objective cannot hold itself");
    terms_.emplace_back(term.weight, make_objective(term.objective, params));
  }
}

double WeightedObjective::score(const robot::CameraRay& camera, const ObjectiveInput& input) const {
  double g = 0.0;
  for (const auto& [weight, objective] : terms_) g += weight * objective->score(camera, input);
  return g;
}

}  // namespace sfnn::exploration
