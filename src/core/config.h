#pragma once

// Strict reading of the project's YAML files. Every config goes through here so that unknown keys,
// duplicate keys, wrong types, missing keys and out-of-range values all give a message naming the
// file, line, column, key and what was expected, e.g.
//   scenes/girder_b.yaml:12:5: key 'scene.tunnel.width': expected a positive number in metres, got
//   "wide"

#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "core/types.h"

namespace sfnn {

// What a number must be, and how to say so in a message.
struct NumberRule {
  std::string expected;  // e.g. "a positive number in metres"
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool min_exclusive = false;
  bool max_exclusive = false;
  bool integer = false;

  bool accepts(double value) const;

  static NumberRule any(const std::string& unit = "");
  static NumberRule positive(const std::string& unit = "");
  static NumberRule non_negative(const std::string& unit = "");
  // lo <= x <= hi
  static NumberRule between(double lo, double hi, const std::string& unit = "");
  static NumberRule positive_integer(const std::string& what = "");
  static NumberRule non_negative_integer(const std::string& what = "");
  // "a whole number of <unit> from lo to hi"
  static NumberRule whole_between(double lo, double hi, const std::string& unit);
};

struct ConfigOverride;

// An immutable view of one YAML node that knows its file, position and key path.
class ConfigNode {
 public:
  enum class Kind { kNull, kScalar, kSequence, kMap };

  // Throws MissingInputError if the file cannot be opened, DataError on a YAML syntax error.
  static ConfigNode parse_file(const std::string& path);
  static ConfigNode parse_string(const std::string& text, const std::string& source_name);

  Kind kind() const;
  const std::string& file() const;
  const std::string& key_path() const;  // "scene.tunnel.width", "scene.walls[2]"; "" at the root
  int line() const;                     // 1-based; 0 when unknown
  int column() const;                   // 1-based; 0 when unknown
  std::string location() const;         // "file:line:column"

  // Throws DataError "<location>: key '<path>': <what>".
  [[noreturn]] void fail(const std::string& what) const;
  // Throws DataError "<location>: key '<path>': expected <expected>, got <this value>".
  [[noreturn]] void fail_expected(const std::string& expected) const;
  // The value as it appears in a message: -3, "wide", a list, a map, nothing.
  std::string describe() const;

  double to_number(const NumberRule& rule) const;
  std::int64_t to_integer(const NumberRule& rule) const;
  // An integer that fits an int (what counts and sizes are held in).
  int to_int(const NumberRule& rule) const;
  bool to_bool() const;
  std::string to_string() const;
  // A file name, resolved against the folder of file(); throws MissingInputError naming this key
  // when there is no readable regular file there.
  std::string to_existing_file(const std::string& what) const;
  // The same for `relative`, a path this node's text names (a part of it), not the text itself.
  std::string existing_file(const std::string& relative, const std::string& what) const;
  // One of `options`, exactly.
  std::string to_choice(const std::vector<std::string>& options) const;

  // This node with values given elsewhere (a run config's `set:`) in place of its own: each
  // override names a key by its dotted path of map keys below this node
  // ("exploration.delta_q_deg"), and the readers find the given value there, whether or not the
  // file has the key, so every override is read and checked by the reader of that key. A message
  // about an overridden value names where it was given. `under` is a key path the overrides'
  // paths are relative to ("scenario"). Throws DataError (at the override) for a path that is not
  // dotted keys, or one that lies inside another.
  ConfigNode with_overrides(const std::vector<ConfigOverride>& overrides,
                            const std::string& under = "") const;

  // Sequence access; fails unless this is a sequence.
  std::size_t size() const;
  ConfigNode operator[](std::size_t index) const;
  std::vector<ConfigNode> elements() const;

  struct Impl;

 private:
  explicit ConfigNode(std::shared_ptr<const Impl> impl) : impl_(std::move(impl)) {}
  std::shared_ptr<const Impl> impl_;
  friend class MapReader;
  friend std::vector<ConfigOverride> read_overrides(const ConfigNode& node);
  friend std::vector<ConfigOverride> read_leaf_overrides(const ConfigNode& node);
};

// A value for the key at `path` (dotted map keys), given by `value` (which knows where it was
// written).
struct ConfigOverride {
  std::string path;
  ConfigNode value;
};

// A map of key paths to values (a run config's `set: {exploration.delta_q_deg: 5, ...}`), in
// file order, for ConfigNode::with_overrides. Throws DataError unless `node` is such a map and
// each key a path of map keys joined by '.'.
std::vector<ConfigOverride> read_overrides(const ConfigNode& node);

// The leaves of a map as overrides, nested maps joined into key paths ({frames: {hand: x}} gives
// frames.hand); a list is a leaf. For a file that is another with some keys changed.
std::vector<ConfigOverride> read_leaf_overrides(const ConfigNode& node);

// Reads the keys of one YAML map. Every key asked for is recorded; finish() rejects any other key.
// Duplicate keys are rejected at construction (yaml-cpp would silently keep one of them).
class MapReader {
 public:
  explicit MapReader(const ConfigNode& node);

  const ConfigNode& node() const { return node_; }
  bool has(const std::string& key) const;

  // Required keys: missing is an error naming the key and what was expected.
  ConfigNode get(const std::string& key, const std::string& expected = "") const;
  double number(const std::string& key, const NumberRule& rule) const;
  std::int64_t integer(const std::string& key, const NumberRule& rule) const;
  int int_value(const std::string& key, const NumberRule& rule) const;
  bool boolean(const std::string& key) const;
  std::string string(const std::string& key) const;
  std::string choice(const std::string& key, const std::vector<std::string>& options) const;
  // A file the config names (ConfigNode::to_existing_file); `what` as in "a noise config".
  std::string file(const std::string& key, const std::string& what) const;
  Vec3 vec3(const std::string& key, const NumberRule& rule = NumberRule::any()) const;
  // A direction: three numbers of length 1 (within 1e-3), returned normalised.
  Vec3 unit_vec3(const std::string& key) const;
  // A list of numbers; `count` 0 means any length (but at least one).
  std::vector<double> numbers(const std::string& key, const NumberRule& rule,
                              std::size_t count = 0) const;

  // Optional keys.
  std::optional<ConfigNode> find(const std::string& key) const;
  double number_or(const std::string& key, const NumberRule& rule, double fallback) const;
  std::int64_t integer_or(const std::string& key, const NumberRule& rule,
                          std::int64_t fallback) const;
  int int_value_or(const std::string& key, const NumberRule& rule, int fallback) const;
  bool boolean_or(const std::string& key, bool fallback) const;
  std::string string_or(const std::string& key, const std::string& fallback) const;
  // "" when the key is absent.
  std::string file_or(const std::string& key, const std::string& what) const;
  std::string choice_or(const std::string& key, const std::vector<std::string>& options,
                        const std::string& fallback) const;
  Vec3 vec3_or(const std::string& key, const NumberRule& rule, const Vec3& fallback) const;

  // Throws DataError for the first key that was never read.
  void finish() const;

 private:
  ConfigNode node_;
  std::vector<std::string> keys_;   // in file order, then keys only overrides give
  std::vector<std::string> added_;  // keys only overrides give
  mutable std::set<std::string> queried_;
};

// The one top-level section of a config file, e.g. the `scene:` map of a scene file. Any other
// top-level key is an error unless listed in `also_allowed` (those are left for the caller).
ConfigNode read_section(const ConfigNode& root, const std::string& key,
                        const std::vector<std::string>& also_allowed = {});

// Reads a list of numbers of fixed length from a node (used by MapReader::vec3 and friends).
std::vector<double> read_numbers(const ConfigNode& node, const NumberRule& rule, std::size_t count);

// Parses "X,Y,Z" as given on a command line (no YAML); throws UsageError naming `option`.
Vec3 parse_vec3_argument(const std::string& option, const std::string& text);

// The version of yaml-cpp, as CMake found it, for the provenance of results (run.yaml).
std::string yaml_cpp_version();

// The version of Eigen, from its headers, for the provenance of results (run.yaml).
std::string eigen_version();

}  // namespace sfnn
