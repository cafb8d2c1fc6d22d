// MapReader: a YAML map's keys read strictly (every key known, each value checked by its rule)
// with the overrides of its tree in place, and the readers of lists built on it.

#include <optional>
#include <set>
#include <string>
#include <vector>

#include "core/config.h"
#include "core/error.h"
#include "core/format.h"
#include "core/internal_config.h"

namespace sfnn {

using namespace internal;

std::vector<double> read_numbers(const ConfigNode& node, const NumberRule& rule,
                                 std::size_t count) {
  const std::string expected =
      count == 0 ? "a list of numbers" : "a list of " + std::to_string(count) + " numbers";
  if (node.kind() != ConfigNode::Kind::kSequence) node.fail_expected(expected);
  const std::size_t n = node.size();
  if (n == 0 || (count != 0 && n != count)) {
    node.fail("expected " + expected + ", got " + std::to_string(n));
  }
  std::vector<double> values;
  values.reserve(n);
  for (std::size_t i = 0; i < n; ++i) values.push_back(node[i].to_number(rule));
  return values;
}

// ---------------------------------------------------------------------------------------------
// MapReader

MapReader::MapReader(const ConfigNode& node) : node_(node) {
  if (node_.kind() != ConfigNode::Kind::kMap) node_.fail_expected("a map");
  std::set<std::string> seen;
  const YAML::Node& map = node_.impl_->node;
  for (auto it = map.begin(); it != map.end(); ++it) {
    const ConfigNode key(make_impl(it->first, node_.impl_->file, node_.key_path()));
    if (key.kind() != ConfigNode::Kind::kScalar) key.fail_expected("a plain key");
    const std::string name = it->first.Scalar();
    if (!seen.insert(name).second) {
      const std::string path = node_.key_path().empty() ? name : node_.key_path() + "." + name;
      throw DataError(key.location() + ": duplicate key '" + path + "'");
    }
    keys_.push_back(name);
  }
  for (const std::string& key : overridden_keys(*node_.impl_, node_.key_path())) {
    if (seen.insert(key).second) {
      keys_.push_back(key);
      added_.push_back(key);
    }
  }
}

bool MapReader::has(const std::string& key) const { return find(key).has_value(); }

std::optional<ConfigNode> MapReader::find(const std::string& key) const {
  queried_.insert(key);
  const ConfigNode::Impl& here = *node_.impl_;
  const std::string path = child_path(here.path, key);
  if (const ConfigOverride* given = override_at(here, path)) return given->value;
  const ConfigOverride* below = first_override_inside(here, path);
  const YAML::Node& map = here.node;
  for (auto it = map.begin(); it != map.end(); ++it) {
    if (it->first.Scalar() != key) continue;
    if (below && it->second.IsNull()) break;  // "key:" with overrides inside: a map of them
    auto impl = make_impl(it->second, here.file, path, here.overrides);
    // An empty value ("key:") has no position of its own: point at the key instead.
    if (impl->line == 0 || it->second.IsNull()) {
      const YAML::Mark mark = it->first.Mark();
      auto fixed = std::make_shared<ConfigNode::Impl>(*impl);
      fixed->line = mark.line + 1;
      fixed->column = mark.column + 1;
      impl = fixed;
    }
    return ConfigNode(impl);
  }
  if (below) {  // only overrides give keys inside this one: a map of them, where they were given
    // A new node: assigning to a copy of the override's would write through into it.
    auto impl = std::make_shared<ConfigNode::Impl>(*make_impl(
        YAML::Node(YAML::NodeType::Map), below->value.impl_->file, path, here.overrides));
    impl->line = below->value.line();
    impl->column = below->value.column();
    return ConfigNode(impl);
  }
  return std::nullopt;
}

ConfigNode MapReader::get(const std::string& key, const std::string& expected) const {
  if (auto child = find(key)) return *child;
  const std::string path = node_.key_path().empty() ? key : node_.key_path() + "." + key;
  std::string message = node_.location() + ": missing required key '" + path + "'";
  if (!expected.empty()) message += " (expected " + expected + ")";
  throw DataError(message);
}

double MapReader::number(const std::string& key, const NumberRule& rule) const {
  return get(key, rule.expected).to_number(rule);
}

std::int64_t MapReader::integer(const std::string& key, const NumberRule& rule) const {
  return get(key, rule.expected).to_integer(rule);
}

int MapReader::int_value(const std::string& key, const NumberRule& rule) const {
  return get(key, rule.expected).to_int(rule);
}

bool MapReader::boolean(const std::string& key) const {
  return get(key, "true or false").to_bool();
}

std::string MapReader::string(const std::string& key) const {
  return get(key, "a string").to_string();
}

std::string MapReader::file(const std::string& key, const std::string& what) const {
  return get(key, "the name of a " + what).to_existing_file(what);
}

std::string MapReader::file_or(const std::string& key, const std::string& what) const {
  const auto child = find(key);
  return child ? child->to_existing_file(what) : std::string();
}

std::string MapReader::choice(const std::string& key,
                              const std::vector<std::string>& options) const {
  return get(key, "one of " + join(options)).to_choice(options);
}

Vec3 MapReader::vec3(const std::string& key, const NumberRule& rule) const {
  const auto v = read_numbers(get(key, "a list of 3 numbers"), rule, 3);
  return Vec3(v[0], v[1], v[2]);
}

Vec3 MapReader::unit_vec3(const std::string& key) const {
  const ConfigNode node = get(key, "a unit vector");
  const auto v = read_numbers(node, NumberRule::any(), 3);
  const Vec3 result(v[0], v[1], v[2]);
  if (std::abs(result.norm() - 1.0) > 1e-3) {
    node.fail("expected a unit vector, got one of length " + format_number(result.norm(), 12));
  }
  return result.normalized();
}

std::vector<double> MapReader::numbers(const std::string& key, const NumberRule& rule,
                                       std::size_t count) const {
  return read_numbers(get(key, "a list of numbers"), rule, count);
}

double MapReader::number_or(const std::string& key, const NumberRule& rule, double fallback) const {
  const auto child = find(key);
  return child ? child->to_number(rule) : fallback;
}

std::int64_t MapReader::integer_or(const std::string& key, const NumberRule& rule,
                                   std::int64_t fallback) const {
  const auto child = find(key);
  return child ? child->to_integer(rule) : fallback;
}

int MapReader::int_value_or(const std::string& key, const NumberRule& rule, int fallback) const {
  const auto child = find(key);
  return child ? child->to_int(rule) : fallback;
}

bool MapReader::boolean_or(const std::string& key, bool fallback) const {
  const auto child = find(key);
  return child ? child->to_bool() : fallback;
}

std::string MapReader::string_or(const std::string& key, const std::string& fallback) const {
  const auto child = find(key);
  return child ? child->to_string() : fallback;
}

std::string MapReader::choice_or(const std::string& key, const std::vector<std::string>& options,
                                 const std::string& fallback) const {
  const auto child = find(key);
  return child ? child->to_choice(options) : fallback;
}

Vec3 MapReader::vec3_or(const std::string& key, const NumberRule& rule,
                        const Vec3& fallback) const {
  const auto child = find(key);
  if (!child) return fallback;
  const auto v = read_numbers(*child, rule, 3);
  return Vec3(v[0], v[1], v[2]);
}

void MapReader::finish() const {
  const std::vector<std::string> known(queried_.begin(), queried_.end());
  const YAML::Node& map = node_.impl_->node;
  for (auto it = map.begin(); it != map.end(); ++it) {
    const std::string name = it->first.Scalar();
    if (queried_.count(name)) continue;
    const std::string path = node_.key_path().empty() ? name : node_.key_path() + "." + name;
    const ConfigNode key(make_impl(it->first, node_.impl_->file, ""));
    std::string message = key.location() + ": unknown key '" + path + "'";
    if (!known.empty()) message += " (expected one of: " + join(known) + ")";
    throw DataError(message);
  }
  for (const std::string& name : added_) {
    if (queried_.count(name)) continue;
    const std::string path = child_path(node_.key_path(), name);
    const ConfigOverride* given = override_at(*node_.impl_, path);
    if (!given) given = first_override_inside(*node_.impl_, path);
    std::string message = given->value.location() + ": unknown key '" + path + "'";
    if (!known.empty()) message += " (expected one of: " + join(known) + ")";
    throw DataError(message);
  }
}

ConfigNode read_section(const ConfigNode& root, const std::string& key,
                        const std::vector<std::string>& also_allowed) {
  const MapReader top(root);
  ConfigNode section = top.get(key, "a map");
  for (const auto& other : also_allowed) top.find(other);
  top.finish();
  return section;
}

}  // namespace sfnn
