#include "world/mesh_check.h"

#include <string>

#include "core/error.h"
#include "world/internal_mesh_checks.h"

namespace sfnn::world {

void check_mesh_file(const std::string& path, std::string_view bytes, const std::string& format,
                     const MeshFileLimits& limits) {
  if (bytes.size() > limits.max_bytes) {
    throw DataError(path + ": " + std::to_string(bytes.size()) + " bytes is over the limit of " +
                    std::to_string(limits.max_bytes) + " for a mesh file");
  }
  if (format == "ply")
    internal::check_ply(path, bytes, limits);
  else if (format == "obj")
    internal::check_obj(path, bytes, limits);
  else if (format == "stl")
    internal::check_stl(path, bytes, limits);
  else
    throw DataError(path + ": expected a mesh file ending in .ply, .obj or .stl");
}

}  // namespace sfnn::world
