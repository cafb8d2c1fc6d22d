// The body of a PLY file, ASCII or binary, held to its header: every value present and of its
// type, every coordinate finite, every vertex index in range, nothing after the last element.

#include <cmath>
#include <cstring>
#include <string>
#include <utility>

#include "world/internal_mesh_checks.h"
#include "world/internal_mesh_text.h"
#include "world/internal_ply_header.h"

namespace sfnn::world::internal {
namespace {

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

}  // namespace

void check_ply(const std::string& path, std::string_view bytes, const MeshFileLimits& limits) {
  const PlyHeader header = read_ply_header(path, bytes, limits);
  if (header.format == PlyFormat::kAscii)
    check_ply_ascii(path, bytes, header, limits);
  else
    check_ply_binary(path, bytes, header, limits);
}

}  // namespace sfnn::world::internal
