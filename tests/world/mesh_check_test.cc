// Mesh files that crashed, aborted, hung or were silently clamped by Assimp 5.2 (issue 10) are
// refused with the file, the line (or byte) and what was expected; valid files still load.

#include "world/mesh_check.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <limits>
#include <string>

#include "support/error_matchers.h"
#include "support/test_support.h"
#include "world/mesh_io.h"

namespace sfnn::world {
namespace {

using test::error_of;

const std::string kAsciiHeader =
    "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
    "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n";
const std::string kVertices = "0 0 0\n1 0 0\n0 1 0\n";

std::string binary_ply(std::uint32_t last_index, std::size_t keep_body_bytes = std::string::npos) {
  std::string body;
  const float vertices[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  body.append(reinterpret_cast<const char*>(vertices), sizeof vertices);
  body.push_back(3);
  const std::int32_t indices[3] = {0, 1, static_cast<std::int32_t>(last_index)};
  body.append(reinterpret_cast<const char*>(indices), sizeof indices);
  std::string header = kAsciiHeader;
  header.replace(header.find("ascii"), 5, "binary_little_endian");
  return header + body.substr(0, keep_body_bytes);
}

// Writes `content` as <fresh dir>/<name> and returns the message read_mesh_file gives, with the
// folder taken off the front.
std::string read_error(const std::string& name, const std::string& content) {
  const std::string dir = test::fresh_temp_dir() + "/";
  test::write_file(dir + name, content);
  const std::string message = error_of([&] { read_mesh_file(dir + name); });
  return message.rfind(dir, 0) == 0 ? message.substr(dir.size()) : message;
}

TEST(MeshCheck, ValidFilesOfEachFormatLoad) {
  const std::string dir = test::fresh_temp_dir();
  const std::pair<const char*, std::string> files[] = {
      {"ascii.ply", kAsciiHeader + kVertices + "3 0 1 2\n"},
      {"binary.ply", binary_ply(2)},
      {"negative.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1/1 2/1 -1/1\nvt 0 0\n"},
      {"ascii.stl",
       "solid s\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\n"
       "vertex 0 1 0\nendloop\nendfacet\nendsolid s\n"}};
  for (const auto& [name, content] : files) {
    test::write_file(dir + "/" + name, content);
    EXPECT_EQ(read_mesh_file(dir + "/" + name).triangle_count(), 1u) << name;
  }
}

TEST(MeshCheck, PlyCasesThatCrashedAssimpAreRefusedWithTheLine) {
  // Segfaults in Assimp 5.2.4: a face index of -1 or -1e308, a header with no data.
  EXPECT_EQ((read_error("neg.ply", kAsciiHeader + kVertices + "3 0 1 -1\n")),
            "neg.ply:13: face 0 of 1 refers to vertex '-1'; expected 0 to 2");
  EXPECT_EQ((read_error("huge.ply", kAsciiHeader + kVertices + "3 0 1 -1e308\n")),
            "huge.ply:13: face 0 of 1: '-1e308' is not an integer of type int");
  EXPECT_EQ((read_error("header_only.ply", kAsciiHeader)),
            "header_only.ply:9: the file ends before vertex 0 of 3 (the header promises more "
            "lines than the file holds)");
  // ai_assert abort in TriangulateProcess: a vertex line missing, so a face is read as a vertex.
  EXPECT_EQ((read_error("missing.ply", kAsciiHeader + "0 0 0\n1 0 0\n3 0 1 2\n")),
            "missing.ply:12: vertex 2 of 3 has 4 values; the header's properties give 3");
  // ai_assert abort (found by mutating an exported mesh): a face of no corners.
  EXPECT_EQ((read_error("empty_face.ply", kAsciiHeader + kVertices + "0\n")),
            "empty_face.ply:13: face 0 of 1 has a list of 0 values; expected 3 to 256");
  // Silently clamped to the last vertex before.
  EXPECT_EQ((read_error("past.ply", kAsciiHeader + kVertices + "3 0 1 5\n")),
            "past.ply:13: face 0 of 1 refers to vertex '5'; expected 0 to 2");
  // Looped forever: a header cut off inside a property line, and one with no end_header.
  EXPECT_EQ((read_error("cut.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty f")),
            "cut.ply:4: expected 'property <type> <name>' or 'property list ...'");
  EXPECT_EQ((read_error("open.ply", "ply\nformat ascii 1.0\nelement vertex 3\n")),
            "open.ply:3: the header has no 'end_header' line");
  // "all meshes are orphaned" before.
  EXPECT_EQ(
      (read_error("nofaces.ply",
                  "ply\nformat ascii 1.0\nelement vertex 3\n"
                  "property float x\nproperty float y\n"
                  "property float z\nend_header\n" +
                      kVertices)),
      "nofaces.ply:7: the mesh has no faces (expected 'element face <count>' with count >= 1)");
}

TEST(MeshCheck, BinaryPlyIsCheckedAgainstTheBytesPresent) {
  // Segfaults: a truncated body, an index past the vertex count.
  EXPECT_EQ((read_error("trunc.ply", binary_ply(2, 20))),
            "trunc.ply: byte 169: element vertex promises 3 entries of at least 12 bytes; 20 bytes "
            "are left in the file");
  EXPECT_EQ((read_error("short_face.ply", binary_ply(2, 40))),
            "short_face.ply: byte 206: the file ends inside face 0 of 1 (the header promises more "
            "data than the file holds)");
  EXPECT_EQ((read_error("past.ply", binary_ply(7))),
            "past.ply: byte 214: face 0 of 1 refers to vertex 7; expected 0 to 2");
  std::string nan_vertex = binary_ply(2);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  std::memcpy(&nan_vertex[nan_vertex.size() - 13 - 4], &nan, 4);
  EXPECT_EQ((read_error("nan.ply", nan_vertex)),
            "nan.ply: byte 201: vertex 2 of 3 holds a value that is not finite");
  // A count no file could hold is refused from the header, before any walk (it hung before).
  std::string junk = binary_ply(2);
  junk.insert(junk.find("element face"), "element junk 9000000000000000000\n");
  EXPECT_EQ((read_error("junk.ply", junk)),
            "junk.ply:7: element junk count 9000000000000000000 is over the limit of 20000000");
}

TEST(MeshCheck, ObjIndicesAndNumbersAreChecked) {
  const std::string v = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
  EXPECT_EQ((read_error("past.obj", v + "f 1 2 4\n")),
            "past.obj:4: face corner '4': vertex index '4' is out of range; expected 1 to 3 or -1 "
            "to -3");
  EXPECT_EQ((read_error("back.obj", "f -1 1 2\n" + v)),
            "back.obj:1: face corner '-1': vertex index '-1' is out of range; expected 1 to 3");
  EXPECT_EQ((read_error("uv.obj", v + "f 1/1 2/1 3/1\n")),
            "uv.obj:4: face corner '1/1': texture index '1' is out of range; the file defines "
            "none");
  EXPECT_EQ((read_error("nan.obj", "v 0 0 nan\nv 1 0 0\nv 0 1 0\nf 1 2 3\n")),
            "nan.obj:1: 'nan' is not a finite number");
  EXPECT_EQ((read_error("edge.obj", v + "f 1 2\n")), "edge.obj:4: a face needs at least 3 corners");
  EXPECT_EQ((read_error("points.obj", v)),
            "points.obj:1: the mesh has no faces (no line starts with 'f')");
}

TEST(MeshCheck, StlIsBinaryOfTheRightSizeOrAsciiFacetsOfThree) {
  std::string binary(84, '\0');
  const std::uint32_t promised = 1000;
  std::memcpy(&binary[80], &promised, 4);
  EXPECT_EQ((read_error("short.stl", binary + std::string(50, '\0'))),
            "short.stl:1: neither a binary STL (its header promises 1000 triangles: 84 + 50 x 1000 "
            "bytes; the file has 134) nor an ASCII STL (starting with 'solid')");
  EXPECT_EQ((read_error("two.stl",
                        "solid s\nfacet normal 0 0 1\nouter loop\n"
                        "vertex 0 0 0\nvertex 1 0 0\nendloop\nendfacet\n"
                        "endsolid\n")),
            "two.stl:7: a facet needs exactly 3 vertices; it has 2");
  EXPECT_EQ((read_error("inf.stl",
                        "solid s\nfacet normal 0 0 1\nouter loop\n"
                        "vertex 0 0 inf\n")),
            "inf.stl:4: 'inf' is not a finite number");
  // Found by the mesh fuzzer: Assimp leaked the meshes of a facet line it could not parse.
  EXPECT_EQ((read_error("nirmal.stl", "solid s\nfacet nirmal 0 0 -1\nouter loop\n")),
            "nirmal.stl:2: expected 'facet normal <nx> <ny> <nz>'");
  EXPECT_EQ((read_error("lop.stl", "solid s\nfacet normal 0 0 1\nouter lop\n")),
            "lop.stl:3: expected 'outer loop'");
  EXPECT_EQ((read_error("loose.stl", "solid s\nouter loop\n")),
            "loose.stl:2: 'outer' outside a facet");
}

TEST(MeshCheck, LimitsAreCheckedBeforeParsing) {
  MeshFileLimits limits;
  limits.max_bytes = 100;
  EXPECT_EQ(error_of([&] { check_mesh_file("big.ply", std::string(101, ' '), "ply", limits); }),
            "big.ply: 101 bytes is over the limit of 100 for a mesh file");
  limits = {};
  limits.max_faces = 0;
  EXPECT_EQ(error_of([&] {
              check_mesh_file("a.ply", kAsciiHeader + kVertices + "3 0 1 2\n", "ply", limits);
            }),
            "a.ply:7: face count 1 is over the limit of 0");
}

}  // namespace
}  // namespace sfnn::world
