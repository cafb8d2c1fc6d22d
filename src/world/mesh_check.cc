#include "world/mesh_check.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstring>
#include <limits>
#include <optional>
#include <vector>

#include "core/error.h"

namespace sfnn::world {
namespace {

// The file's text split into lines, numbered from 1, without their end-of-line characters.
class Lines {
 public:
  explicit Lines(std::string_view text, std::size_t start = 0, int first_number = 1)
      : text_(text), position_(start), number_(first_number - 1) {}

  bool next(std::string_view& line) {
    if (position_ >= text_.size()) return false;
    const std::size_t end = text_.find('\n', position_);
    const std::size_t stop = end == std::string_view::npos ? text_.size() : end;
    line = text_.substr(position_, stop - position_);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    position_ = end == std::string_view::npos ? text_.size() : end + 1;
    ++number_;
    return true;
  }
  int number() const { return number_; }
  std::size_t position() const { return position_; }

 private:
  std::string_view text_;
  std::size_t position_;
  int number_;
};

std::vector<std::string_view> split_words(std::string_view line) {
  std::vector<std::string_view> words;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
    const std::size_t start = i;
    while (i < line.size() && line[i] != ' ' && line[i] != '\t') ++i;
    if (i > start) words.push_back(line.substr(start, i - start));
  }
  return words;
}

std::optional<double> parse_real(std::string_view word) {
  double value = 0;
  const char* end = word.data() + word.size();
  const auto [stop, error] = std::from_chars(word.data(), end, value);
  if (error != std::errc() || stop != end || !std::isfinite(value)) return std::nullopt;
  return value;
}

std::optional<long long> parse_integer(std::string_view word) {
  long long value = 0;
  if (!word.empty() && word.front() == '+') word.remove_prefix(1);
  const char* end = word.data() + word.size();
  const auto [stop, error] = std::from_chars(word.data(), end, value);
  if (error != std::errc() || stop != end) return std::nullopt;
  return value;
}

std::string quoted(std::string_view word) {
  constexpr std::size_t kShown = 40;
  return "'" + std::string(word.substr(0, kShown)) + (word.size() > kShown ? "...'" : "'");
}

[[noreturn]] void fail_at_line(const std::string& path, int line, const std::string& what) {
  throw DataError(path + ":" + std::to_string(line) + ": " + what);
}

void check_count(const std::string& path, int line, const char* what, std::uint64_t count,
                 std::uint64_t limit) {
  if (count > limit) {
    fail_at_line(path, line,
                 std::string(what) + " count " + std::to_string(count) + " is over the limit of " +
                     std::to_string(limit));
  }
}

// ---------------------------------------------------------------------------------------- PLY

struct PlyType {
  const char* name;
  int bytes;
  bool real;
  double min, max;
};

const PlyType* ply_type(std::string_view name) {
  static const PlyType kTypes[] = {{"char", 1, false, -128, 127},
                                   {"int8", 1, false, -128, 127},
                                   {"uchar", 1, false, 0, 255},
                                   {"uint8", 1, false, 0, 255},
                                   {"short", 2, false, -32768, 32767},
                                   {"int16", 2, false, -32768, 32767},
                                   {"ushort", 2, false, 0, 65535},
                                   {"uint16", 2, false, 0, 65535},
                                   {"int", 4, false, -2147483648.0, 2147483647.0},
                                   {"int32", 4, false, -2147483648.0, 2147483647.0},
                                   {"uint", 4, false, 0, 4294967295.0},
                                   {"uint32", 4, false, 0, 4294967295.0},
                                   {"float", 4, true, 0, 0},
                                   {"float32", 4, true, 0, 0},
                                   {"double", 8, true, 0, 0},
                                   {"float64", 8, true, 0, 0}};
  for (const PlyType& type : kTypes) {
    if (name == type.name) return &type;
  }
  return nullptr;
}

struct PlyProperty {
  std::string name;
  const PlyType* type = nullptr;
  const PlyType* count_type = nullptr;  // set for a list
};

struct PlyElement {
  std::string name;
  std::uint64_t count = 0;
  std::vector<PlyProperty> properties;
  int line = 0;
};

enum class PlyFormat { kAscii, kLittleEndian, kBigEndian };

struct PlyHeader {
  PlyFormat format = PlyFormat::kAscii;
  std::vector<PlyElement> elements;
  std::size_t body_start = 0;
  int body_first_line = 0;
};

PlyFormat ply_format(const std::string& path, int at, const std::vector<std::string_view>& words) {
  if (words.size() != 3 || words[2] != "1.0") {
    fail_at_line(path, at, "expected 'format ascii|binary_little_endian|binary_big_endian 1.0'");
  }
  if (words[1] == "ascii") return PlyFormat::kAscii;
  if (words[1] == "binary_little_endian") return PlyFormat::kLittleEndian;
  if (words[1] == "binary_big_endian") return PlyFormat::kBigEndian;
  fail_at_line(path, at, "unknown PLY format " + quoted(words[1]));
}

PlyElement ply_element(const std::string& path, int at, const std::vector<std::string_view>& words,
                       const MeshFileLimits& limits) {
  const auto count = words.size() == 3 ? parse_integer(words[2]) : std::nullopt;
  if (!count || *count < 0) fail_at_line(path, at, "expected 'element <name> <count>', count >= 0");
  PlyElement element{std::string(words[1]), static_cast<std::uint64_t>(*count), {}, at};
  // Any element, not only vertices and faces: each entry is walked, so its count is bounded.
  check_count(path, at, ("element " + element.name).c_str(), element.count,
              std::max(limits.max_vertices, limits.max_faces));
  return element;
}

PlyProperty ply_property(const std::string& path, int at,
                         const std::vector<std::string_view>& words) {
  PlyProperty property;
  if (words.size() == 5 && words[1] == "list") {
    property.count_type = ply_type(words[2]);
    property.type = ply_type(words[3]);
    property.name = std::string(words[4]);
    if (!property.count_type || property.count_type->real || !property.type) {
      fail_at_line(path, at, "expected 'property list <integer type> <type> <name>'");
    }
  } else if (words.size() == 3) {
    property.type = ply_type(words[1]);
    property.name = std::string(words[2]);
    if (!property.type) fail_at_line(path, at, "unknown property type " + quoted(words[1]));
  } else {
    fail_at_line(path, at, "expected 'property <type> <name>' or 'property list ...'");
  }
  return property;
}

// The header's lines up to end_header, each checked on its own.
PlyHeader read_ply_header_lines(const std::string& path, std::string_view bytes,
                                const MeshFileLimits& limits) {
  PlyHeader header;
  Lines lines(bytes);
  std::string_view line;
  if (!lines.next(line) || line != "ply")
    fail_at_line(path, 1, "a PLY file starts with a line 'ply'");
  bool have_format = false, ended = false;
  while (!ended && lines.next(line)) {
    const int at = lines.number();
    const std::vector<std::string_view> words = split_words(line);
    if (words.empty()) continue;
    const std::string_view keyword = words[0];
    if (keyword == "comment" || keyword == "obj_info") continue;
    if (keyword == "end_header") {
      ended = true;
    } else if (keyword == "format") {
      header.format = ply_format(path, at, words);
      have_format = true;
    } else if (keyword == "element") {
      header.elements.push_back(ply_element(path, at, words, limits));
    } else if (keyword == "property") {
      if (header.elements.empty()) fail_at_line(path, at, "a property before any element");
      header.elements.back().properties.push_back(ply_property(path, at, words));
    } else {
      fail_at_line(path, at, "unknown PLY header line " + quoted(keyword));
    }
  }
  if (!ended) fail_at_line(path, lines.number(), "the header has no 'end_header' line");
  if (!have_format) fail_at_line(path, lines.number(), "the header has no 'format' line");
  header.body_start = lines.position();
  header.body_first_line = lines.number() + 1;
  return header;
}

const PlyElement* find_element(const PlyHeader& header, const char* name) {
  const PlyElement* found = nullptr;
  for (const PlyElement& element : header.elements) {
    if (element.name == name) found = &element;  // of two with one name, the last
  }
  return found;
}

// A mesh's two elements: vertices with x, y, z and at least one face with integer indices.
void check_mesh_elements(const std::string& path, const PlyHeader& header,
                         const MeshFileLimits& limits) {
  const int end_line = header.body_first_line - 1;
  const PlyElement* vertex = find_element(header, "vertex");
  const PlyElement* face = find_element(header, "face");
  if (!vertex) fail_at_line(path, end_line, "the header declares no 'element vertex'");
  for (const char* axis : {"x", "y", "z"}) {
    bool found = false;
    for (const PlyProperty& p : vertex->properties) found |= p.name == axis && !p.count_type;
    if (!found)
      fail_at_line(path, vertex->line, std::string("element vertex has no property ") + axis);
  }
  if (!face || face->count == 0) {
    fail_at_line(path, face ? face->line : end_line,
                 "the mesh has no faces (expected 'element face <count>' with count >= 1)");
  }
  bool has_indices = false;
  for (const PlyProperty& p : face->properties) {
    if (p.count_type && (p.name == "vertex_indices" || p.name == "vertex_index")) {
      if (p.type->real)
        fail_at_line(path, face->line, "face vertex indices must be an integer type");
      has_indices = true;
    }
  }
  if (!has_indices) {
    fail_at_line(path, face->line, "element face has no 'property list ... vertex_indices'");
  }
  check_count(path, vertex->line, "vertex", vertex->count, limits.max_vertices);
  check_count(path, face->line, "face", face->count, limits.max_faces);
}

PlyHeader read_ply_header(const std::string& path, std::string_view bytes,
                          const MeshFileLimits& limits) {
  PlyHeader header = read_ply_header_lines(path, bytes, limits);
  check_mesh_elements(path, header, limits);
  return header;
}

// What a value of a vertex or face means to the checks.
enum class Role { kOther, kCoordinate, kVertexIndex };

Role role_of(const PlyElement& element, const PlyProperty& property) {
  if (element.name == "vertex" &&
      (property.name == "x" || property.name == "y" || property.name == "z")) {
    return Role::kCoordinate;
  }
  if (element.name == "face" && property.count_type &&
      (property.name == "vertex_indices" || property.name == "vertex_index")) {
    return Role::kVertexIndex;
  }
  return Role::kOther;
}

std::uint64_t vertex_count(const PlyHeader& header) {
  for (const PlyElement& element : header.elements) {
    if (element.name == "vertex") return element.count;
  }
  return 0;
}

std::string vertex_range(std::uint64_t vertices) {
  return vertices == 0 ? "the file has no vertices"
                       : "expected 0 to " + std::to_string(vertices - 1);
}

std::string instance_name(const PlyElement& element, std::uint64_t index) {
  return element.name + " " + std::to_string(index) + " of " + std::to_string(element.count);
}

// Reads one entry of `element` through `take(type, role)` (a value of the file's encoding),
// property by property; `fail` reports a bad list length where the reader stands.
template <typename Take, typename Fail>
void walk_entry(const PlyElement& element, std::uint64_t i, const MeshFileLimits& limits,
                Take&& take, Fail&& fail) {
  for (const PlyProperty& property : element.properties) {
    const Role role = role_of(element, property);
    if (!property.count_type) {
      take(*property.type, role);
      continue;
    }
    const double corners = take(*property.count_type, Role::kOther);
    // Fewer than 3 corners made Assimp's triangulation abort (ai_assert).
    const double fewest = role == Role::kVertexIndex ? 3 : 0;
    if (corners < fewest || corners > static_cast<double>(limits.max_face_corners)) {
      fail(instance_name(element, i) + " has a list of " +
           std::to_string(static_cast<long long>(corners)) + " values; expected " +
           std::to_string(static_cast<int>(fewest)) + " to " +
           std::to_string(limits.max_face_corners));
    }
    for (int k = 0; k < static_cast<int>(corners); ++k) take(*property.type, role);
  }
}

void check_ply_ascii(const std::string& path, std::string_view bytes, const PlyHeader& header,
                     const MeshFileLimits& limits) {
  const std::uint64_t vertices = vertex_count(header);
  Lines lines(bytes, header.body_start, header.body_first_line);
  std::string_view line;
  for (const PlyElement& element : header.elements) {
    for (std::uint64_t i = 0; i < element.count; ++i) {
      do {
        if (!lines.next(line)) {
          fail_at_line(path, lines.number(),
                       "the file ends before " + instance_name(element, i) +
                           " (the header promises more lines than the file holds)");
        }
      } while (split_words(line).empty());
      const int at = lines.number();
      const std::vector<std::string_view> words = split_words(line);
      std::size_t w = 0;
      auto take = [&](const PlyType& type, Role role) {
        if (w >= words.size()) {
          fail_at_line(path, at, instance_name(element, i) + " has too few values");
        }
        const std::string_view word = words[w++];
        if (type.real) {
          if (!parse_real(word)) {
            fail_at_line(
                path, at,
                instance_name(element, i) + ": " + quoted(word) + " is not a finite number");
          }
          return 0.0;
        }
        const auto value = parse_integer(word);
        if (!value || *value < type.min || *value > type.max) {
          fail_at_line(path, at,
                       instance_name(element, i) + ": " + quoted(word) +
                           " is not an integer of type " + type.name);
        }
        if (role == Role::kVertexIndex &&
            (*value < 0 || static_cast<std::uint64_t>(*value) >= vertices)) {
          fail_at_line(path, at,
                       instance_name(element, i) + " refers to vertex " + quoted(word) + "; " +
                           vertex_range(vertices));
        }
        return static_cast<double>(*value);
      };
      walk_entry(element, i, limits, take,
                 [&](const std::string& what) { fail_at_line(path, at, what); });
      if (w != words.size()) {
        fail_at_line(path, at,
                     instance_name(element, i) + " has " + std::to_string(words.size()) +
                         " values; the header's properties give " + std::to_string(w));
      }
    }
  }
  while (lines.next(line)) {
    if (!split_words(line).empty()) {
      fail_at_line(path, lines.number(), "text after the last element the header declares");
    }
  }
}

[[noreturn]] void fail_at_byte(const std::string& path, std::size_t byte, const std::string& what) {
  throw DataError(path + ": byte " + std::to_string(byte) + ": " + what);
}

// One binary value at `position`, as a double (exact for every PLY integer type).
double read_binary(std::string_view bytes, std::size_t position, const PlyType& type,
                   bool big_endian) {
  unsigned char raw[8];
  std::memcpy(raw, bytes.data() + position, type.bytes);
  const bool host_little = [] {
    const std::uint16_t one = 1;
    unsigned char first;
    std::memcpy(&first, &one, 1);
    return first == 1;
  }();
  if (big_endian == host_little) {
    for (int k = 0; k < type.bytes / 2; ++k) std::swap(raw[k], raw[type.bytes - 1 - k]);
  }
  auto as = [&raw](auto value) {
    std::memcpy(&value, raw, sizeof value);
    return static_cast<double>(value);
  };
  if (type.real) return type.bytes == 4 ? as(float{}) : as(double{});
  const bool is_signed = type.min < 0;
  switch (type.bytes) {
    case 1: return is_signed ? as(std::int8_t{}) : as(std::uint8_t{});
    case 2: return is_signed ? as(std::int16_t{}) : as(std::uint16_t{});
    default: return is_signed ? as(std::int32_t{}) : as(std::uint32_t{});
  }
}

void check_ply_binary(const std::string& path, std::string_view bytes, const PlyHeader& header,
                      const MeshFileLimits& limits) {
  const bool big_endian = header.format == PlyFormat::kBigEndian;
  const std::uint64_t vertices = vertex_count(header);
  std::size_t position = header.body_start;
  for (const PlyElement& element : header.elements) {
    // Cheap bound first, so that a huge count in a short file is refused before the walk.
    std::uint64_t fixed_bytes = 0;
    for (const PlyProperty& p : element.properties) {
      fixed_bytes += p.count_type ? p.count_type->bytes : p.type->bytes;
    }
    if (fixed_bytes > 0 && element.count > (bytes.size() - position) / fixed_bytes + 1) {
      fail_at_byte(path, position,
                   "element " + element.name + " promises " + std::to_string(element.count) +
                       " entries of at least " + std::to_string(fixed_bytes) + " bytes; " +
                       std::to_string(bytes.size() - position) + " bytes are left in the file");
    }
    for (std::uint64_t i = 0; i < element.count; ++i) {
      auto take = [&](const PlyType& type, Role role) {
        if (bytes.size() - position < static_cast<std::size_t>(type.bytes)) {
          fail_at_byte(path, position,
                       "the file ends inside " + instance_name(element, i) +
                           " (the header promises more data than the file holds)");
        }
        const double value = read_binary(bytes, position, type, big_endian);
        if (type.real && !std::isfinite(value)) {
          fail_at_byte(path, position,
                       instance_name(element, i) + " holds a value that is not finite");
        }
        if (role == Role::kVertexIndex && !(value >= 0 && value < static_cast<double>(vertices))) {
          fail_at_byte(path, position,
                       instance_name(element, i) + " refers to vertex " +
                           std::to_string(static_cast<long long>(value)) + "; " +
                           vertex_range(vertices));
        }
        position += type.bytes;
        return value;
      };
      walk_entry(element, i, limits, take,
                 [&](const std::string& what) { fail_at_byte(path, position, what); });
    }
  }
  // Trailing line ends are common after binary data; anything else means the header is wrong.
  for (std::size_t k = position; k < bytes.size(); ++k) {
    if (bytes[k] != '\n' && bytes[k] != '\r' && bytes[k] != ' ') {
      fail_at_byte(path, position,
                   std::to_string(bytes.size() - position) +
                       " bytes after the last element the header declares");
    }
  }
}

void check_ply(const std::string& path, std::string_view bytes, const MeshFileLimits& limits) {
  const PlyHeader header = read_ply_header(path, bytes, limits);
  if (header.format == PlyFormat::kAscii)
    check_ply_ascii(path, bytes, header, limits);
  else
    check_ply_binary(path, bytes, header, limits);
}

// ---------------------------------------------------------------------------------------- OBJ

// OBJ indices count from 1; negative ones count back from the last element defined so far.
void check_obj_reference(const std::string& path, int at, std::string_view word,
                         std::string_view index, const char* what, std::uint64_t so_far,
                         std::uint64_t total) {
  const auto value = parse_integer(index);
  const bool in_range = value && *value != 0 &&
                        (*value > 0 ? static_cast<std::uint64_t>(*value) <= total
                                    : static_cast<std::uint64_t>(-*value) <= so_far);
  if (!in_range) {
    std::string expected = total == 0 ? std::string("the file defines none")
                                      : "expected 1 to " + std::to_string(total);
    if (so_far > 0) expected += " or -1 to -" + std::to_string(so_far);
    fail_at_line(path, at,
                 "face corner " + quoted(word) + ": " + what + " index " + quoted(index) +
                     " is out of range; " + expected);
  }
}

// Every word from `first` on is a finite number.
void require_finite_numbers(const std::string& path, int at,
                            const std::vector<std::string_view>& words, std::size_t first) {
  for (std::size_t k = first; k < words.size(); ++k) {
    if (!parse_real(words[k])) fail_at_line(path, at, quoted(words[k]) + " is not a finite number");
  }
}

// How many of each an OBJ defines (v, vt, vn) and how many faces, so that a face may refer
// forwards.
struct ObjCounts {
  std::uint64_t defined[3] = {0, 0, 0};  // v, vt, vn
  std::uint64_t faces = 0;
};

ObjCounts count_obj(std::string_view bytes) {
  ObjCounts counts;
  Lines lines(bytes);
  std::string_view line;
  while (lines.next(line)) {
    const auto words = split_words(line);
    if (words.empty()) continue;
    if (words[0] == "v")
      ++counts.defined[0];
    else if (words[0] == "vt")
      ++counts.defined[1];
    else if (words[0] == "vn")
      ++counts.defined[2];
    else if (words[0] == "f")
      ++counts.faces;
  }
  return counts;
}

// A face, line or point statement: its corner count and each corner's references.
void check_obj_corners(const std::string& path, int at, const std::vector<std::string_view>& words,
                       const std::uint64_t so_far[3], const ObjCounts& counts,
                       const MeshFileLimits& limits) {
  const std::size_t corners = words.size() - 1;
  if (words[0] == "f" && corners < 3) fail_at_line(path, at, "a face needs at least 3 corners");
  if (corners > limits.max_face_corners) {
    fail_at_line(path, at,
                 "a face of " + std::to_string(corners) + " corners; expected at most " +
                     std::to_string(limits.max_face_corners));
  }
  static const char* kWhat[3] = {"vertex", "texture", "normal"};
  for (std::size_t k = 1; k < words.size(); ++k) {
    // v, v/vt, v//vn or v/vt/vn
    std::string_view rest = words[k];
    for (int part = 0; part < 3 && !rest.empty(); ++part) {
      const std::size_t slash = rest.find('/');
      const std::string_view index = rest.substr(0, slash);
      if (!index.empty() || part == 0) {
        check_obj_reference(path, at, words[k], index, kWhat[part], so_far[part],
                            counts.defined[part]);
      }
      if (slash == std::string_view::npos) break;
      rest = rest.substr(slash + 1);
      if (part == 2)
        fail_at_line(path, at, "face corner " + quoted(words[k]) + " has too many '/'");
    }
  }
}

void check_obj(const std::string& path, std::string_view bytes, const MeshFileLimits& limits) {
  const ObjCounts counts = count_obj(bytes);
  check_count(path, 1, "vertex", counts.defined[0], limits.max_vertices);
  check_count(path, 1, "face", counts.faces, limits.max_faces);
  if (counts.faces == 0) fail_at_line(path, 1, "the mesh has no faces (no line starts with 'f')");
  std::uint64_t so_far[3] = {0, 0, 0};
  Lines lines(bytes);
  std::string_view line;
  while (lines.next(line)) {
    const int at = lines.number();
    const auto words = split_words(line);
    if (words.empty() || words[0].front() == '#') continue;
    const std::string_view keyword = words[0];
    const int kind = keyword == "v" ? 0 : keyword == "vt" ? 1 : keyword == "vn" ? 2 : -1;
    if (kind >= 0) {
      const std::size_t needed = kind == 1 ? 2 : 4;  // the keyword and the coordinates read
      if (words.size() < needed) {
        fail_at_line(path, at,
                     std::string("'") + std::string(keyword) + "' needs " +
                         std::to_string(needed - 1) + " numbers");
      }
      require_finite_numbers(path, at, words, 1);
      ++so_far[kind];
    } else if (keyword == "f" || keyword == "l" || keyword == "p") {
      check_obj_corners(path, at, words, so_far, counts, limits);
    }
    // Other statements (o, g, s, usemtl, mtllib, ...) do not change the geometry.
  }
}

constexpr std::size_t kStlHeader = 84, kStlFacet = 50;

std::uint32_t stl_promised_facets(std::string_view bytes) {
  std::uint32_t facets = 0;
  std::memcpy(&facets, bytes.data() + 80, 4);  // STL is little-endian, as is every target here
  return facets;
}

// True when the file is a binary STL (its size is what its header promises), then checked.
bool check_binary_stl(const std::string& path, std::string_view bytes,
                      const MeshFileLimits& limits) {
  if (bytes.size() < kStlHeader) return false;
  const std::uint32_t facets = stl_promised_facets(bytes);
  if (bytes.size() != kStlHeader + kStlFacet * std::uint64_t{facets}) return false;
  check_count(path, 1, "face", facets, limits.max_faces);
  if (facets == 0) fail_at_line(path, 1, "the binary STL holds no triangles");
  for (std::uint32_t f = 0; f < facets; ++f) {
    const std::size_t start = kStlHeader + kStlFacet * f;
    for (int k = 0; k < 12; ++k) {
      float value;
      std::memcpy(&value, bytes.data() + start + 4 * k, 4);
      if (!std::isfinite(value)) {
        fail_at_byte(path, start + 4 * k,
                     "triangle " + std::to_string(f) + " of " + std::to_string(facets) +
                         " holds a value that is not finite");
      }
    }
  }
  return true;
}

[[noreturn]] void fail_not_stl(const std::string& path, int at, std::string_view bytes) {
  std::string expectation = "neither a binary STL";
  if (bytes.size() >= kStlHeader) {
    const std::uint32_t promised = stl_promised_facets(bytes);
    expectation += " (its header promises " + std::to_string(promised) + " triangles: 84 + 50 x " +
                   std::to_string(promised) + " bytes; the file has " +
                   std::to_string(bytes.size()) + ")";
  }
  fail_at_line(path, at, expectation + " nor an ASCII STL (starting with 'solid')");
}

// An ASCII STL held to its grammar (Assimp leaked the meshes of one that breaks it), line by line.
class AsciiStlGrammar {
 public:
  AsciiStlGrammar(const std::string& path, std::string_view bytes, const MeshFileLimits& limits)
      : path_(path), bytes_(bytes), limits_(limits) {}

  void line(int at, const std::vector<std::string_view>& words) {
    const std::string_view keyword = words[0];
    if (!started_) {
      if (keyword != "solid") fail_not_stl(path_, at, bytes_);
      started_ = true;
    } else if (ended_) {
      fail_at_line(path_, at, "text after 'endsolid'");
    } else if (keyword == "facet") {
      facet(at, words);
    } else if (keyword == "vertex") {
      if (!facet_line_) fail_at_line(path_, at, "'vertex' outside a facet");
      if (words.size() != 4) fail_at_line(path_, at, "expected 'vertex <x> <y> <z>'");
      require_finite_numbers(path_, at, words, 1);
      ++corners_;
    } else if (keyword == "endfacet") {
      if (!facet_line_ || corners_ != 3) {
        fail_at_line(path_, at,
                     "a facet needs exactly 3 vertices; it has " + std::to_string(corners_));
      }
      facet_line_ = 0;
      check_count(path_, at, "face", ++facets_, limits_.max_faces);
    } else if (keyword == "endsolid") {
      if (facet_line_) fail_at_line(path_, at, "'endsolid' inside " + this_facet());
      ended_ = true;
    } else if (keyword == "outer" || keyword == "endloop") {
      const bool whole =
          keyword == "outer" ? words.size() == 2 && words[1] == "loop" : words.size() == 1;
      if (!whole)
        fail_at_line(path_, at,
                     keyword == "outer" ? "expected 'outer loop'" : "expected 'endloop' alone");
      if (!facet_line_) fail_at_line(path_, at, quoted(keyword) + " outside a facet");
    } else {
      fail_at_line(path_, at, "unknown ASCII STL line " + quoted(keyword));
    }
  }

  void end(int last_line) const {
    if (!started_) fail_at_line(path_, 1, "the file is empty");
    if (facet_line_) fail_at_line(path_, last_line, "the file ends inside " + this_facet());
    if (facets_ == 0) fail_at_line(path_, last_line, "the ASCII STL holds no facets");
  }

 private:
  void facet(int at, const std::vector<std::string_view>& words) {
    if (facet_line_) fail_at_line(path_, at, "'facet' inside " + this_facet());
    if (words.size() != 5 || words[1] != "normal") {
      fail_at_line(path_, at, "expected 'facet normal <nx> <ny> <nz>'");
    }
    require_finite_numbers(path_, at, words, 2);
    facet_line_ = at;
    corners_ = 0;
  }
  std::string this_facet() const { return "the facet of line " + std::to_string(facet_line_); }

  const std::string& path_;
  std::string_view bytes_;
  const MeshFileLimits& limits_;
  std::uint64_t facets_ = 0;
  int corners_ = 0;
  int facet_line_ = 0;  // the open facet's line, 0 outside one
  bool started_ = false, ended_ = false;
};

void check_stl(const std::string& path, std::string_view bytes, const MeshFileLimits& limits) {
  if (check_binary_stl(path, bytes, limits)) return;
  AsciiStlGrammar grammar(path, bytes, limits);
  Lines lines(bytes);
  std::string_view line;
  while (lines.next(line)) {
    const auto words = split_words(line);
    if (!words.empty()) grammar.line(lines.number(), words);
  }
  grammar.end(lines.number());
}

}  // namespace

void check_mesh_file(const std::string& path, std::string_view bytes, const std::string& format,
                     const MeshFileLimits& limits) {
  if (bytes.size() > limits.max_bytes) {
    throw DataError(path + ": " + std::to_string(bytes.size()) + " bytes is over the limit of " +
                    std::to_string(limits.max_bytes) + " for a mesh file");
  }
  if (format == "ply")
    check_ply(path, bytes, limits);
  else if (format == "obj")
    check_obj(path, bytes, limits);
  else if (format == "stl")
    check_stl(path, bytes, limits);
  else
    throw DataError(path + ": expected a mesh file ending in .ply, .obj or .stl");
}

}  // namespace sfnn::world
