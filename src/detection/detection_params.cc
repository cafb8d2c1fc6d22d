#include "detection/detection_params.h"

namespace sfnn::detection {

std::string DetectionParams::check() const { return params_problem(*this); }

bool operator==(const DetectionParams& a, const DetectionParams& b) { return same_params(a, b); }

DetectionParams read_detection_params(const ConfigNode& node) {
  return read_params<DetectionParams>(node);
}

DetectionParams load_detection_params(const std::string& path) {
  const ConfigNode root = ConfigNode::parse_file(path);
  if (root.kind() != ConfigNode::Kind::kMap) root.fail_expected("a map with 'detection'");
  const MapReader top(root);
  DetectionParams p = read_detection_params(top.get("detection", "a map"));
  top.finish();
  return p;
}

std::string detection_params_yaml(const DetectionParams& p) { return params_yaml("detection", p); }

}  // namespace sfnn::detection
