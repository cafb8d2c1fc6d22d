#pragma once

// A PLY file's header as the mesh checks read it (world/mesh_check.h): its format, its elements
// and their properties, where the body starts. Internal to world/.

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "world/mesh_check.h"

namespace sfnn::world::internal {

struct PlyType {
  const char* name;
  int bytes;
  bool real;
  double min, max;
};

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

// The header's lines up to end_header, each checked on its own, then its mesh elements: vertices
// with x, y, z and at least one face with integer indices, within the limits. Throws DataError
// naming the line.
PlyHeader read_ply_header(const std::string& path, std::string_view bytes,
                          const MeshFileLimits& limits);

}  // namespace sfnn::world::internal
