// A config's keys given elsewhere: a run config's `set:` and a robot YAML's `based_on`, each
// value read and checked later by the overridden key's own reader.

#include <memory>
#include <string>
#include <vector>

#include "core/config.h"
#include "core/error.h"
#include "core/internal_config.h"

namespace sfnn {

using namespace internal;

namespace {

void require_key_path(const ConfigOverride& o) {
  if (!is_key_path(o.path)) {
    o.value.fail("'" + o.path +
                 "' is not a key path: expected map keys joined by '.', such as "
                 "exploration.delta_q_deg");
  }
}

}  // namespace

ConfigNode ConfigNode::with_overrides(const std::vector<ConfigOverride>& overrides,
                                      const std::string& under) const {
  auto all = std::make_shared<std::vector<ConfigOverride>>();
  if (impl_->overrides) *all = *impl_->overrides;
  const std::string base = child_path(impl_->path, under);
  for (const ConfigOverride& o : overrides) {
    require_key_path(o);
    auto value = std::make_shared<Impl>(*o.value.impl_);
    value->path = child_path(base, o.path);
    value->overrides = nullptr;
    for (const ConfigOverride& other : *all) {
      if (other.path == value->path || inside(other.path, value->path) ||
          inside(value->path, other.path)) {
        const std::string earlier = inside(other.path, base) || other.path == base
                                        ? other.path.substr(base.empty() ? 0 : base.size() + 1)
                                        : other.path;
        o.value.fail("'" + o.path + "' overlaps '" + earlier +
                     "', given before: give each key once, and not inside another");
      }
    }
    all->push_back({value->path, ConfigNode(value)});
  }
  auto root = std::make_shared<Impl>(*impl_);
  root->overrides = all;
  return ConfigNode(root);
}

std::vector<ConfigOverride> read_overrides(const ConfigNode& node) {
  const MapReader map(node);  // a map, no key twice
  std::vector<ConfigOverride> overrides;
  const YAML::Node& yaml = node.impl_->node;
  for (auto it = yaml.begin(); it != yaml.end(); ++it) {
    const std::string key = it->first.Scalar();
    overrides.push_back({key, *map.find(key)});
    require_key_path(overrides.back());
  }
  return overrides;
}

std::vector<ConfigOverride> read_leaf_overrides(const ConfigNode& node) {
  const MapReader map(node);
  std::vector<ConfigOverride> overrides;
  const YAML::Node& yaml = node.impl_->node;
  for (auto it = yaml.begin(); it != yaml.end(); ++it) {
    const std::string key = it->first.Scalar();
    const ConfigNode value = *map.find(key);
    if (value.kind() != ConfigNode::Kind::kMap || value.impl_->node.size() == 0) {
      overrides.push_back({key, value});
      continue;
    }
    for (ConfigOverride& inner : read_leaf_overrides(value)) {
      overrides.push_back({key + "." + inner.path, inner.value});
    }
  }
  return overrides;
}

}  // namespace sfnn
