#include "core/config.h"

#include <yaml-cpp/yaml.h>
#include <Eigen/Core>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <string_view>
#include <vector>

#include "core/error.h"
#include "core/files.h"
#include "core/format.h"
#include "core/internal_config.h"

namespace sfnn {

namespace internal {

std::shared_ptr<const ConfigNode::Impl> make_impl(
    YAML::Node node, std::shared_ptr<const std::string> file, std::string path,
    std::shared_ptr<const std::vector<ConfigOverride>> overrides) {
  auto impl = std::make_shared<ConfigNode::Impl>();
  const YAML::Mark mark = node.Mark();
  impl->line = mark.line >= 0 ? mark.line + 1 : 0;
  impl->column = mark.column >= 0 ? mark.column + 1 : 0;
  impl->node = std::move(node);
  impl->file = std::move(file);
  impl->path = std::move(path);
  impl->overrides = std::move(overrides);
  return impl;
}

std::string child_path(const std::string& parent, const std::string& key) {
  return parent.empty() ? key : parent + "." + key;
}

bool inside(const std::string& path, const std::string& outer) {
  if (outer.empty()) return !path.empty();
  return path.size() > outer.size() && path.compare(0, outer.size(), outer) == 0 &&
         path[outer.size()] == '.';
}

const ConfigOverride* override_at(const ConfigNode::Impl& impl, const std::string& path) {
  if (!impl.overrides) return nullptr;
  for (const ConfigOverride& o : *impl.overrides) {
    if (o.path == path) return &o;
  }
  return nullptr;
}

const ConfigOverride* first_override_inside(const ConfigNode::Impl& impl, const std::string& path) {
  if (!impl.overrides) return nullptr;
  for (const ConfigOverride& o : *impl.overrides) {
    if (inside(o.path, path)) return &o;
  }
  return nullptr;
}

std::vector<std::string> overridden_keys(const ConfigNode::Impl& impl, const std::string& path) {
  std::vector<std::string> keys;
  if (!impl.overrides) return keys;
  for (const ConfigOverride& o : *impl.overrides) {
    if (!inside(o.path, path)) continue;
    const std::size_t begin = path.empty() ? 0 : path.size() + 1;
    const std::string key = o.path.substr(begin, o.path.find('.', begin) - begin);
    if (std::find(keys.begin(), keys.end(), key) == keys.end()) keys.push_back(key);
  }
  return keys;
}

bool is_key_path(const std::string& path) {
  if (path.empty() || path.front() == '.' || path.back() == '.') return false;
  for (std::size_t i = 0; i < path.size(); ++i) {
    const char c = path[i];
    const bool word = std::isalnum(static_cast<unsigned char>(c)) || c == '_';
    if (!word && !(c == '.' && path[i + 1] != '.')) return false;
  }
  return true;
}

std::optional<double> parse_double(const std::string& text) {
  double value = 0.0;
  const char* begin = text.data();
  const char* end = begin + text.size();
  if (begin != end && *begin == '+') ++begin;
  const auto [ptr, ec] = std::from_chars(begin, end, value);
  if (ec != std::errc() || ptr != end || !std::isfinite(value)) return std::nullopt;
  return value;
}

}  // namespace internal

using namespace internal;

// ---------------------------------------------------------------------------------------------
// ConfigNode

namespace {

bool is_marker(std::string_view line, std::string_view marker) {
  return line.substr(0, 3) == marker && (line.size() == 3 || line[3] == ' ' || line[3] == '\t');
}

// The 1-based line where a second YAML document starts, or 0. Documents are told apart by their
// markers, not by YAML::LoadAll: yaml-cpp 0.7's LoadAll never returns on a document that starts
// with a stray ',' (it yields empty documents without consuming it; docs/dependencies-notes.md).
// A marker at column 0 ends any block scalar, so lines need no YAML context.
int second_document_line(std::string_view text) {
  bool content = false;  // the first document has begun
  bool ended = false;    // ... and was closed by '...'
  int number = 0;
  std::size_t start = 0;
  while (start < text.size()) {
    const std::size_t end = std::min(text.find('\n', start), text.size());
    const std::string_view line = text.substr(start, end - start);
    start = end + 1;
    ++number;
    if (is_marker(line, "---")) {
      if (content) return number;
      content = true;  // an explicit start: what follows is the first document
      continue;
    }
    if (is_marker(line, "...")) {
      ended = content;
      continue;
    }
    const std::size_t first = line.find_first_not_of(" \t\r");
    if (first == std::string_view::npos || line[first] == '#') continue;
    if (line[0] == '%' && !content) continue;  // a directive before the first document
    if (ended) return number;
    content = true;
  }
  return 0;
}

}  // namespace

ConfigNode ConfigNode::parse_string(const std::string& text, const std::string& source_name) {
  auto file = std::make_shared<const std::string>(source_name);
  if (const int line = second_document_line(text); line > 0) {
    throw DataError(source_name + ":" + std::to_string(line) +
                    ": a second YAML document; a config file holds one (no '---' after it)");
  }
  try {
    return ConfigNode(make_impl(YAML::Load(text), file, ""));
  } catch (const YAML::ParserException& e) {
    throw DataError(source_name + ":" + std::to_string(e.mark.line + 1) + ":" +
                    std::to_string(e.mark.column + 1) + ": YAML syntax error: " + e.msg);
  }
}

ConfigNode ConfigNode::parse_file(const std::string& path) {
  return parse_string(read_text_file(path, "config file"), path);
}

ConfigNode::Kind ConfigNode::kind() const {
  switch (impl_->node.Type()) {
    case YAML::NodeType::Scalar: return Kind::kScalar;
    case YAML::NodeType::Sequence: return Kind::kSequence;
    case YAML::NodeType::Map: return Kind::kMap;
    default: return Kind::kNull;
  }
}

const std::string& ConfigNode::file() const { return *impl_->file; }
const std::string& ConfigNode::key_path() const { return impl_->path; }
int ConfigNode::line() const { return impl_->line; }
int ConfigNode::column() const { return impl_->column; }

std::string ConfigNode::location() const {
  std::string loc = file();
  if (line() > 0) loc += ":" + std::to_string(line()) + ":" + std::to_string(column());
  return loc;
}

void ConfigNode::fail(const std::string& what) const {
  std::string message = location() + ": ";
  if (!key_path().empty()) message += "key '" + key_path() + "': ";
  throw DataError(message + what);
}

void ConfigNode::fail_expected(const std::string& expected) const {
  fail("expected " + expected + ", got " + describe());
}

std::string ConfigNode::describe() const {
  switch (kind()) {
    case Kind::kNull: return "nothing";
    case Kind::kSequence: {
      // A short list of plain values is shown (an inverted range says which way round it was).
      const std::vector<ConfigNode> items = elements();
      const bool plain = items.size() <= 8 &&
                         std::all_of(items.begin(), items.end(),
                                     [](const ConfigNode& i) { return i.kind() == Kind::kScalar; });
      if (!plain || items.empty()) return "a list";
      std::string out = "[";
      for (std::size_t i = 0; i < items.size(); ++i) out += (i ? ", " : "") + items[i].describe();
      return out + "]";
    }
    case Kind::kMap: return "a map";
    case Kind::kScalar: break;
  }
  const std::string& text = impl_->node.Scalar();
  const bool quoted = impl_->node.Tag() == "!";
  if (!quoted && parse_double(text)) return text;
  return "\"" + text + "\"";
}

double ConfigNode::to_number(const NumberRule& rule) const {
  // A quoted scalar is a string in YAML, even when it spells a number.
  if (kind() != Kind::kScalar || impl_->node.Tag() == "!") fail_expected(rule.expected);
  const auto value = parse_double(impl_->node.Scalar());
  if (!value || !rule.accepts(*value)) fail_expected(rule.expected);
  return *value;
}

std::int64_t ConfigNode::to_integer(const NumberRule& rule) const {
  NumberRule integer_rule = rule;
  integer_rule.integer = true;
  const double value = to_number(integer_rule);
  // Beyond, a YAML number is a double that no longer holds every integer.
  if (std::abs(value) > 9.0e15) fail_expected(rule.expected + ", at most 9e15 in size");
  return static_cast<std::int64_t>(value);
}

int ConfigNode::to_int(const NumberRule& rule) const {
  const std::int64_t value = to_integer(rule);
  if (value < std::numeric_limits<int>::min() || value > std::numeric_limits<int>::max()) {
    fail_expected(rule.expected + " below 2^31");
  }
  return static_cast<int>(value);
}

bool ConfigNode::to_bool() const {
  if (kind() == Kind::kScalar && impl_->node.Tag() != "!") {
    const std::string& text = impl_->node.Scalar();
    if (text == "true") return true;
    if (text == "false") return false;
  }
  fail_expected("true or false");
}

std::string ConfigNode::to_string() const {
  if (kind() != Kind::kScalar) fail_expected("a string");
  return impl_->node.Scalar();
}

std::string ConfigNode::to_existing_file(const std::string& what) const {
  return existing_file(to_string(), what);
}

std::string ConfigNode::existing_file(const std::string& relative, const std::string& what) const {
  const std::string path = resolve_relative_to(file(), relative);
  try {
    require_readable_file(path, what);
  } catch (const MissingInputError& e) {
    std::string message = location() + ": ";
    if (!key_path().empty()) message += "key '" + key_path() + "': ";
    throw MissingInputError(message + e.what());
  }
  return path;
}

std::string ConfigNode::to_choice(const std::vector<std::string>& options) const {
  const std::string expected = "one of " + join(options);
  if (kind() != Kind::kScalar) fail_expected(expected);
  const std::string& text = impl_->node.Scalar();
  for (const auto& option : options) {
    if (option == text) return text;
  }
  fail_expected(expected);
}

std::size_t ConfigNode::size() const {
  if (kind() != Kind::kSequence) fail_expected("a list");
  return impl_->node.size();
}

ConfigNode ConfigNode::operator[](std::size_t index) const {
  if (index >= size()) fail("has no element " + std::to_string(index));
  const YAML::Node& node = impl_->node;
  return ConfigNode(make_impl(node[index], impl_->file,
                              impl_->path + "[" + std::to_string(index) + "]", impl_->overrides));
}

std::vector<ConfigNode> ConfigNode::elements() const {
  std::vector<ConfigNode> result;
  const std::size_t n = size();
  result.reserve(n);
  for (std::size_t i = 0; i < n; ++i) result.push_back((*this)[i]);
  return result;
}

// ---------------------------------------------------------------------------------------------

Vec3 parse_vec3_argument(const std::string& option, const std::string& text) {
  Vec3 result;
  std::size_t start = 0;
  for (int i = 0; i < 3; ++i) {
    const std::size_t comma = text.find(',', start);
    const bool last = i == 2;
    if ((comma == std::string::npos) != last) {
      throw UsageError(option + ": expected X,Y,Z (three numbers in metres), got \"" + text + "\"");
    }
    const std::string part = text.substr(start, last ? std::string::npos : comma - start);
    const auto value = parse_double(part);
    if (!value) {
      throw UsageError(option + ": expected X,Y,Z (three numbers in metres), got \"" + text + "\"");
    }
    result[i] = *value;
    start = comma + 1;
  }
  return result;
}

std::string yaml_cpp_version() { return SFNN_YAML_CPP_VERSION; }

std::string eigen_version() {
  return std::to_string(EIGEN_WORLD_VERSION) + "." + std::to_string(EIGEN_MAJOR_VERSION) + "." +
         std::to_string(EIGEN_MINOR_VERSION);
}

}  // namespace sfnn
