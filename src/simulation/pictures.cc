#include "simulation/pictures.h"

#include <algorithm>

#include "robot/kinematics.h"

namespace sfnn::experiment {

sensor::Intrinsics snapshot_intrinsics() {
  return sensor::Intrinsics::from_horizontal_fov(640, 480, deg_to_rad(70.0), 0.05, 20.0);
}

Pose snapshot_camera(const LoadedScenario& loaded, const sensor::RayCaster& caster,
                     const robot::JointVector& q) {
  const std::vector<Pose> X_WL = robot::link_poses(loaded.model, loaded.X_WB, q);
  Vec3 middle = Vec3::Zero();
  for (const Pose& X : X_WL) middle += X.translation();
  middle /= static_cast<double>(X_WL.size());
  const Vec3 view = robot::camera_pose(loaded.model, loaded.X_WB, q).linear().col(2);
  if (!loaded.scene.truth.tunnel) {
    return look_at(middle - 2.0 * view + Vec3(0, 0, 0.5), middle);
  }
  const world::GtTunnel& t = *loaded.scene.truth.tunnel;
  const Vec3 up = t.axis.cross(t.width_axis).normalized();
  const double sign = view.dot(t.axis) >= 0 ? 1.0 : -1.0;
  Vec3 eye = middle - 1.9 * sign * t.axis + 0.35 * t.width_axis + 0.3 * up;
  // Inside the tunnel, 0.1 m from its walls.
  const Vec3 rel = eye - t.centre;
  const double y = std::clamp(rel.dot(t.width_axis), -0.5 * t.width + 0.1, 0.5 * t.width - 0.1);
  const double z = std::clamp(rel.dot(up), -0.5 * t.height + 0.1, 0.5 * t.height - 0.1);
  eye = t.centre + rel.dot(t.axis) * t.axis + y * t.width_axis + z * up;
  // Not behind a diaphragm or a wall: 0.1 m before the first surface between robot and eye.
  const Vec3 away = eye - middle;
  if (const auto hit = caster.cast(middle, away.normalized(), away.norm())) {
    eye = middle + std::max(0.3, hit->distance - 0.1) * away.normalized();
  }
  return look_at(eye, middle, up);
}

render::SnapshotScene snapshot_scene(const LoadedScenario& loaded, const robot::JointVector& q,
                                     const sensor::DepthImage& image,
                                     const perception::PlaneFrame& frame,
                                     const detection::FrameDetection& found) {
  render::SnapshotScene scene;
  scene.mesh = &loaded.scene.mesh;
  const std::vector<Pose> X_WL = robot::link_poses(loaded.model, loaded.X_WB, q);
  for (const robot::Ellipsoid& e : loaded.model.ellipsoids()) {
    const Pose& X = X_WL[static_cast<std::size_t>(e.link)];
    render::SnapshotScene::Body body;
    body.centre = X * e.centre;
    body.rotation = X.linear();
    body.semi_axes = e.semi_axes;
    scene.bodies.push_back(body);
  }
  // The camera's frustum to 0.6 m, in yellow.
  for (const auto& line :
       render::frustum_lines(image.intrinsics, image.X_WC, 0.6, {255, 220, 40})) {
    scene.lines.push_back(line);
  }
  // Every fourth pixel of the scan, by plane (grey for none).
  const auto& k = image.intrinsics;
  for (int v = 0; v < k.height; v += 4) {
    for (int u = 0; u < k.width; u += 4) {
      const float d = image.at(u, v);
      if (!(d > 0)) continue;
      const std::int32_t id = frame.labels.empty()
                                  ? perception::kNoPlane
                                  : frame.labels[static_cast<std::size_t>(v) * k.width + u];
      scene.points.push_back({image.X_WC * (k.ray(u, v) * static_cast<double>(d)),
                              id >= 0 ? render::plane_colour(id) : render::Rgb{200, 200, 200}});
    }
  }
  // The detected tunnel: its four corner lines over 2 m along the axis from the centre, in green.
  const auto& t = found.tunnel;
  if (t.found()) {
    const Vec3 w = 0.5 * t.width * t.width_axis, h = 0.5 * t.height * t.height_axis;
    for (const Vec3& corner : {Vec3(w + h), Vec3(w - h), Vec3(-w - h), Vec3(-w + h)}) {
      scene.lines.push_back({t.centre + corner, t.centre + corner + 2.0 * t.axis, {60, 230, 90}});
    }
    for (const double s : {0.0, 2.0}) {
      const Vec3 c = t.centre + s * t.axis;
      const Vec3 corners[4] = {c + w + h, c + w - h, c - w - h, c - w + h};
      for (int i = 0; i < 4; ++i)
        scene.lines.push_back({corners[i], corners[(i + 1) % 4], {60, 230, 90}});
    }
  }
  // The manhole's fitted ellipse, in cyan (a candidate in magenta).
  const auto& m = found.manhole;
  if (m.has_centre() && m.outline.size() > 1) {
    const render::Rgb colour = m.found() ? render::Rgb{40, 230, 255} : render::Rgb{230, 60, 230};
    for (std::size_t i = 0; i < m.outline.size(); ++i) {
      scene.lines.push_back({m.outline[i], m.outline[(i + 1) % m.outline.size()], colour});
    }
  }
  return scene;
}

std::vector<std::uint8_t> render_trial_snapshot(const LoadedScenario& loaded,
                                                const sensor::RayCaster& caster,
                                                const robot::JointVector& q,
                                                const sensor::DepthImage& image,
                                                const perception::PlaneFrame& frame,
                                                const detection::FrameDetection& found) {
  return render::render_snapshot(snapshot_scene(loaded, q, image, frame, found),
                                 snapshot_intrinsics(), snapshot_camera(loaded, caster, q));
}

}  // namespace sfnn::experiment
