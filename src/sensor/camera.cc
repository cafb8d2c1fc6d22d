#include "sensor/camera.h"

#include <cmath>

#include "core/yaml_writer.h"

namespace sfnn::sensor {

Intrinsics Intrinsics::from_horizontal_fov(int width, int height, double hfov_rad, double min_range,
                                           double max_range) {
  Intrinsics k;
  k.width = width;
  k.height = height;
  k.fx = k.fy = 0.5 * width / std::tan(0.5 * hfov_rad);
  k.cx = 0.5 * (width - 1);
  k.cy = 0.5 * (height - 1);
  k.min_range = min_range;
  k.max_range = max_range;
  return k;
}

Intrinsics Intrinsics::structure_sensor() {
  return from_horizontal_fov(640, 480, deg_to_rad(58.0), 0.4, 3.5);
}

double Intrinsics::horizontal_fov() const {
  return std::atan((cx + 0.5) / fx) + std::atan((width - 0.5 - cx) / fx);
}

Intrinsics read_intrinsics(const ConfigNode& camera_node) {
  const MapReader map(camera_node);
  Intrinsics k;
  // Limits (README): below 32 x 24 the normals' smoothing border (about 10 px) leaves no inside
  // to find planes in; above 4096 a side one frame takes over 1 GB through perception.
  k.width = map.int_value("width", NumberRule::between(32, 4096, "pixels"));
  k.height = map.int_value("height", NumberRule::between(24, 4096, "pixels"));
  k.min_range = map.number("min_range", NumberRule::positive("metres"));
  k.max_range = map.number("max_range", NumberRule::positive("metres"));
  if (k.max_range <= k.min_range) {
    map.get("max_range").fail_expected("a range above 'min_range'");
  }
  const auto K = map.find("K");
  const auto fov = map.find("horizontal_fov_deg");
  if (K.has_value() == fov.has_value()) {
    camera_node.fail(
        "expected exactly one of 'K' (9 numbers, row-major) or "
        "'horizontal_fov_deg'");
  }
  if (K) {
    const auto m = read_numbers(*K, NumberRule::any(), 9);
    if (!(m[0] > 0 && m[4] > 0) || m[1] != 0 || m[3] != 0 || m[6] != 0 || m[7] != 0 || m[8] != 1) {
      K->fail("expected [fx, 0, cx, 0, fy, cy, 0, 0, 1] with fx, fy > 0");
    }
    k.fx = m[0];
    k.cx = m[2];
    k.fy = m[4];
    k.cy = m[5];
  } else {
    const double hfov = fov->to_number(NumberRule::between(1.0, 170.0, "degrees"));
    k = Intrinsics::from_horizontal_fov(k.width, k.height, deg_to_rad(hfov), k.min_range,
                                        k.max_range);
  }
  map.finish();
  return k;
}

Intrinsics load_intrinsics(const std::string& path) {
  // camera.yaml files written by `scan` carry the pose too.
  return read_intrinsics(read_section(ConfigNode::parse_file(path), "camera", {"X_WC"}));
}

std::string camera_yaml(const Intrinsics& k, const Pose& X_WC) {
  YamlWriter out;
  out.comment("Pinhole intrinsics (ROS CameraInfo convention) and the camera pose in the world");
  out.begin_map();
  out.key("camera").begin_map();
  out.key("width").value(k.width).key("height").value(k.height);
  out.key("K").numbers({k.fx, 0, k.cx, 0, k.fy, k.cy, 0, 0, 1});
  out.key("min_range").value(k.min_range).key("max_range").value(k.max_range);
  out.end_map();
  out.key("X_WC").begin_map();
  const Vec3 t = X_WC.translation();
  const Mat3 R = X_WC.rotation();
  out.key("translation").numbers({t.x(), t.y(), t.z()});
  out.key("rotation")
      .numbers({R(0, 0), R(0, 1), R(0, 2), R(1, 0), R(1, 1), R(1, 2), R(2, 0), R(2, 1), R(2, 2)});
  out.end_map();
  out.end_map();
  return out.str();
}

}  // namespace sfnn::sensor
