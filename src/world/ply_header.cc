#include <algorithm>

#include "world/internal_mesh_text.h"
#include "world/internal_ply_header.h"

namespace sfnn::world::internal {
namespace {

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

}  // namespace

PlyHeader read_ply_header(const std::string& path, std::string_view bytes,
                          const MeshFileLimits& limits) {
  PlyHeader header = read_ply_header_lines(path, bytes, limits);
  check_mesh_elements(path, header, limits);
  return header;
}

}  // namespace sfnn::world::internal
