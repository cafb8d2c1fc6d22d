#pragma once

#include <string>

#include "world/mesh.h"

namespace sfnn::world {

// Reads a PLY, OBJ or STL file (by extension) into one triangle mesh, scaled by `scale` to
// metres. Every triangle gets part kNoPart and steel; label them afterwards. Throws
// MissingInputError if the file does not exist, DataError if it is not a readable mesh.
TriangleMesh read_mesh_file(const std::string& path, double scale = 1.0);

// Writes the mesh as PLY, OBJ or STL, chosen by the extension of `path`; throws IoError.
void write_mesh_file(const TriangleMesh& mesh, const std::string& path);

// The version of Assimp, as the library reports it, for the provenance of results (run.yaml).
std::string assimp_version();

}  // namespace sfnn::world
