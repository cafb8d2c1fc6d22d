#pragma once

// What core/config.cc's readers share (ConfigNode, its overrides, MapReader): a node's YAML with
// its file, key path, position and the overrides of its tree, and the key-path helpers. Internal
// to core/.

#include <yaml-cpp/yaml.h>

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/config.h"

namespace sfnn {

struct ConfigNode::Impl {
  YAML::Node node;
  std::shared_ptr<const std::string> file;
  std::string path;
  // Position of the node itself, or of its parent map when the node is a missing key.
  int line = 0;
  int column = 0;
  // Values given elsewhere for keys of this tree, by their full key paths; shared by every node.
  std::shared_ptr<const std::vector<ConfigOverride>> overrides;
};

namespace internal {

std::shared_ptr<const ConfigNode::Impl> make_impl(
    YAML::Node node, std::shared_ptr<const std::string> file, std::string path,
    std::shared_ptr<const std::vector<ConfigOverride>> overrides = nullptr);
std::string child_path(const std::string& parent, const std::string& key);
// `path` lies strictly inside `outer` ("a.b.c" inside "a.b"; everything inside the root "").
bool inside(const std::string& path, const std::string& outer);
// The override given for exactly `path`, and the first for a key inside it; none: nullptr.
const ConfigOverride* override_at(const ConfigNode::Impl& impl, const std::string& path);
const ConfigOverride* first_override_inside(const ConfigNode::Impl& impl, const std::string& path);
// The keys of the map at `path` that overrides name, in their order, each once.
std::vector<std::string> overridden_keys(const ConfigNode::Impl& impl, const std::string& path);
// Map keys (letters, digits, '_') joined by single dots.
bool is_key_path(const std::string& path);
// Parses a whole string as a finite double; YAML's own spellings of infinity and NaN are refused
// because no config value of this project may be infinite.
std::optional<double> parse_double(const std::string& text);

}  // namespace internal
}  // namespace sfnn
