#pragma once

// The checks of each mesh format behind world::check_mesh_file. Internal to world/.

#include <string>
#include <string_view>

#include "world/mesh_check.h"

namespace sfnn::world::internal {

void check_ply(const std::string& path, std::string_view bytes, const MeshFileLimits& limits);
void check_obj(const std::string& path, std::string_view bytes, const MeshFileLimits& limits);
void check_stl(const std::string& path, std::string_view bytes, const MeshFileLimits& limits);

}  // namespace sfnn::world::internal
