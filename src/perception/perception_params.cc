#include "perception/perception_params.h"

#include "core/error.h"
#include "core/yaml_writer.h"

namespace sfnn::perception {

const char* to_string(AreaMethod method) {
  switch (method) {
    case AreaMethod::kFootprint:
      return "footprint";
    case AreaMethod::kMesh:
      return "mesh";
    case AreaMethod::kBoth:
      return "both";
  }
  return "?";
}

PerceptionParams read_perception_params(const ConfigNode& node) {
  PerceptionParams p;
  const MapReader map(node);
  if (const auto n = map.find("normals")) {
    const MapReader m(*n);
    auto& q = p.normals;
    q.smoothing_size =
        m.number_or("smoothing_size", NumberRule::between(3, 50, "pixels"), q.smoothing_size);
    q.max_depth_change_factor =
        m.number_or("max_depth_change_factor", NumberRule::positive(), q.max_depth_change_factor);
    q.bands =
        static_cast<int>(m.integer_or("bands", NumberRule::positive_integer("bands"), q.bands));
    if (q.bands > 16) m.get("bands").fail_expected("at most 16 bands");
    q.decimation = static_cast<int>(
        m.integer_or("decimation", NumberRule::between(1, 4, "pixels"), q.decimation));
    if (q.smoothing_size / q.decimation < 3) {
      m.get("decimation").fail_expected("a decimation that leaves a window of 3 samples or more");
    }
    m.finish();
  }
  if (const auto n = map.find("dropouts")) {
    const MapReader m(*n);
    p.dropouts.fill = m.boolean_or("fill", p.dropouts.fill);
    p.dropouts.radius = static_cast<int>(
        m.integer_or("radius", NumberRule::positive_integer("pixels"), p.dropouts.radius));
    if (p.dropouts.radius > 10) m.get("radius").fail_expected("at most 10 pixels");
    m.finish();
  }
  if (const auto n = map.find("planes")) {
    const MapReader m(*n);
    auto& q = p.planes;
    q.min_inliers = static_cast<int>(
        m.integer_or("min_inliers", NumberRule::positive_integer("pixels"), q.min_inliers));
    q.angle_threshold_deg = m.number_or(
        "angle_threshold_deg", NumberRule::between(0.1, 45, "degrees"), q.angle_threshold_deg);
    q.distance_threshold =
        m.number_or("distance_threshold", NumberRule::positive("metres"), q.distance_threshold);
    q.distance_threshold_quadratic = m.number_or(
        "distance_threshold_quadratic", NumberRule::non_negative("metres per square metre"),
        q.distance_threshold_quadratic);
    q.seed_angle_deg =
        m.number_or("seed_angle_deg", NumberRule::between(0.1, 45, "degrees"), q.seed_angle_deg);
    q.refine_steps = static_cast<int>(m.integer_or(
        "refine_steps", NumberRule::non_negative_integer("pixel steps"), q.refine_steps));
    m.finish();
  }
  if (const auto n = map.find("area")) {
    const MapReader m(*n);
    const std::string method = m.choice_or("method", {"footprint", "mesh", "both"}, "footprint");
    p.area.method = method == "mesh"   ? AreaMethod::kMesh
                    : method == "both" ? AreaMethod::kBoth
                                       : AreaMethod::kFootprint;
    m.finish();
  }
  if (const auto n = map.find("plane_set")) {
    const MapReader m(*n);
    auto& q = p.plane_set;
    q.merge = m.boolean_or("merge", q.merge);
    q.merge_angle_deg =
        m.number_or("merge_angle_deg", NumberRule::between(0, 90, "degrees"), q.merge_angle_deg);
    q.merge_offset =
        m.number_or("merge_offset", NumberRule::non_negative("metres"), q.merge_offset);
    m.finish();
  }
  map.finish();
  return p;
}

PerceptionParams load_perception_params(const std::string& path) {
  const ConfigNode root = ConfigNode::parse_file(path);
  if (root.kind() != ConfigNode::Kind::kMap) root.fail_expected("a map with 'perception'");
  const MapReader top(root);
  PerceptionParams p = read_perception_params(top.get("perception", "a map"));
  top.finish();
  return p;
}

std::string perception_params_yaml(const PerceptionParams& p) {
  YamlWriter out;
  out.begin_map().key("perception").begin_map();
  out.key("normals").begin_map();
  out.key("smoothing_size").value(p.normals.smoothing_size);
  out.key("max_depth_change_factor").value(p.normals.max_depth_change_factor);
  out.key("bands").value(p.normals.bands);
  out.key("decimation").value(p.normals.decimation);
  out.end_map();
  out.key("dropouts").begin_map();
  out.key("fill").value(p.dropouts.fill);
  out.key("radius").value(p.dropouts.radius);
  out.end_map();
  out.key("planes").begin_map();
  out.key("min_inliers").value(p.planes.min_inliers);
  out.key("angle_threshold_deg").value(p.planes.angle_threshold_deg);
  out.key("distance_threshold").value(p.planes.distance_threshold);
  out.key("distance_threshold_quadratic").value(p.planes.distance_threshold_quadratic);
  out.key("seed_angle_deg").value(p.planes.seed_angle_deg);
  out.key("refine_steps").value(p.planes.refine_steps);
  out.end_map();
  out.key("area").begin_map().key("method").value(to_string(p.area.method)).end_map();
  out.key("plane_set").begin_map();
  out.key("merge").value(p.plane_set.merge);
  out.key("merge_angle_deg").value(p.plane_set.merge_angle_deg);
  out.key("merge_offset").value(p.plane_set.merge_offset);
  out.end_map();
  out.end_map().end_map();
  return out.str();
}

}  // namespace sfnn::perception
