// An OBJ file: every coordinate finite, every face's corners in range (OBJ's forward and
// negative references included), the counts within the limits.

#include <cstdint>
#include <string>
#include <vector>

#include "world/internal_mesh_checks.h"
#include "world/internal_mesh_text.h"

namespace sfnn::world::internal {
namespace {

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

}  // namespace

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

}  // namespace sfnn::world::internal
