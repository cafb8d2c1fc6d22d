#include "detection/detection_params.h"

#include "core/yaml_writer.h"

namespace sfnn::detection {
namespace {

Range read_range(const MapReader& map, const std::string& key, const Range& fallback) {
  const auto node = map.find(key);
  if (!node) return fallback;
  const auto values = read_numbers(*node, NumberRule::positive("metres"), 2);
  if (values[1] < values[0]) node->fail_expected("[min, max] with min <= max");
  return Range{values[0], values[1]};
}

}  // namespace

DetectionParams read_detection_params(const ConfigNode& node) {
  DetectionParams p;
  const MapReader map(node);
  if (const auto n = map.find("tunnel")) {
    const MapReader m(*n);
    auto& t = p.tunnel;
    t.min_wall_area =
        m.number_or("min_wall_area", NumberRule::positive("square metres"), t.min_wall_area);
    t.wall_merge_angle_deg = m.number_or(
        "wall_merge_angle_deg", NumberRule::between(0, 45, "degrees"), t.wall_merge_angle_deg);
    t.wall_merge_offset =
        m.number_or("wall_merge_offset", NumberRule::non_negative("metres"), t.wall_merge_offset);
    t.opposite_tolerance_deg = m.number_or(
        "opposite_tolerance_deg", NumberRule::between(0, 45, "degrees"), t.opposite_tolerance_deg);
    t.perpendicular_tolerance_deg =
        m.number_or("perpendicular_tolerance_deg", NumberRule::between(0, 45, "degrees"),
                    t.perpendicular_tolerance_deg);
    t.width = read_range(m, "width", t.width);
    t.height = read_range(m, "height", t.height);
    m.finish();
  }
  if (const auto n = map.find("manhole")) {
    const MapReader m(*n);
    auto& h = p.manhole;
    h.min_plate_area =
        m.number_or("min_plate_area", NumberRule::positive("square metres"), h.min_plate_area);
    h.across_tolerance_deg = m.number_or(
        "across_tolerance_deg", NumberRule::between(0, 90, "degrees"), h.across_tolerance_deg);
    h.min_hole_pixels = static_cast<int>(
        m.integer_or("min_hole_pixels", NumberRule::positive_integer("pixels"), h.min_hole_pixels));
    h.min_edge_points = static_cast<int>(
        m.integer_or("min_edge_points", NumberRule::positive_integer("points"), h.min_edge_points));
    if (h.min_edge_points < 5) {
      m.get("min_edge_points").fail_expected("at least 5 points (an ellipse has 5 parameters)");
    }
    h.max_ams_disagreement = m.number_or(
        "max_ams_disagreement", NumberRule::positive("(a fraction)"), h.max_ams_disagreement);
    h.semi_major = read_range(m, "semi_major", h.semi_major);
    h.semi_minor = read_range(m, "semi_minor", h.semi_minor);
    h.max_residual = m.number_or("max_residual", NumberRule::positive("metres"), h.max_residual);
    m.finish();
  }
  map.finish();
  return p;
}

DetectionParams load_detection_params(const std::string& path) {
  const ConfigNode root = ConfigNode::parse_file(path);
  if (root.kind() != ConfigNode::Kind::kMap) root.fail_expected("a map with 'detection'");
  const MapReader top(root);
  DetectionParams p = read_detection_params(top.get("detection", "a map"));
  top.finish();
  return p;
}

std::string detection_params_yaml(const DetectionParams& p) {
  YamlWriter out;
  out.begin_map().key("detection").begin_map();
  const auto& t = p.tunnel;
  out.key("tunnel").begin_map();
  out.key("min_wall_area").value(t.min_wall_area);
  out.key("wall_merge_angle_deg").value(t.wall_merge_angle_deg);
  out.key("wall_merge_offset").value(t.wall_merge_offset);
  out.key("opposite_tolerance_deg").value(t.opposite_tolerance_deg);
  out.key("perpendicular_tolerance_deg").value(t.perpendicular_tolerance_deg);
  out.key("width").numbers({t.width.min, t.width.max});
  out.key("height").numbers({t.height.min, t.height.max});
  out.end_map();
  const auto& h = p.manhole;
  out.key("manhole").begin_map();
  out.key("min_plate_area").value(h.min_plate_area);
  out.key("across_tolerance_deg").value(h.across_tolerance_deg);
  out.key("min_hole_pixels").value(h.min_hole_pixels);
  out.key("min_edge_points").value(h.min_edge_points);
  out.key("max_ams_disagreement").value(h.max_ams_disagreement);
  out.key("semi_major").numbers({h.semi_major.min, h.semi_major.max});
  out.key("semi_minor").numbers({h.semi_minor.min, h.semi_minor.max});
  out.key("max_residual").value(h.max_residual);
  out.end_map();
  out.end_map().end_map();
  return out.str();
}

}  // namespace sfnn::detection
