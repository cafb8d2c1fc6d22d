#include "perception/perception_params.h"

namespace sfnn::perception {

const NameTable<AreaMethod>& area_methods() {
  static const NameTable<AreaMethod> kNames = {{"footprint", AreaMethod::kFootprint},
                                               {"mesh", AreaMethod::kMesh},
                                               {"both", AreaMethod::kBoth}};
  return kNames;
}

const char* to_string(AreaMethod method) { return name_of(area_methods(), method).c_str(); }

std::string PerceptionParams::check() const { return params_problem(*this); }

bool operator==(const PerceptionParams& a, const PerceptionParams& b) { return same_params(a, b); }

PerceptionParams read_perception_params(const ConfigNode& node) {
  return read_params<PerceptionParams>(node);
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
  return params_yaml("perception", p);
}

}  // namespace sfnn::perception
