#pragma once

#include <cstdint>
#include <string>
#include <string_view>

namespace sfnn::world {

// What a mesh file may hold; checked before the file is parsed (README "Limits").
struct MeshFileLimits {
  std::uint64_t max_bytes = std::uint64_t{1} << 30;  // 1 GiB
  std::uint64_t max_vertices = 20'000'000;
  std::uint64_t max_faces = 20'000'000;
  std::uint64_t max_face_corners = 256;  // a PLY or OBJ polygon, before triangulation
};

// Checks a PLY, OBJ or STL file's structure before Assimp parses it: the header's counts against
// the bytes present, every number finite and every index in range. Assimp 5.2 crashes, aborts,
// loops or silently clamps on files that fail these checks (docs/dependencies-notes.md).
// `format` is "ply", "obj" or "stl". Throws DataError "<path>:<line>: ..." (or "<path>: byte
// N: ..." for binary data) saying what was expected.
void check_mesh_file(const std::string& path, std::string_view bytes, const std::string& format,
                     const MeshFileLimits& limits = {});

}  // namespace sfnn::world
