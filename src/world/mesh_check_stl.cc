// An STL file, binary (its size what its header promises, every value finite) or ASCII (held to
// its grammar).

#include <cmath>
#include <cstring>
#include <string>
#include <vector>

#include "world/internal_mesh_checks.h"
#include "world/internal_mesh_text.h"

namespace sfnn::world::internal {
namespace {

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

}  // namespace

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

}  // namespace sfnn::world::internal
