#pragma once

#include <string>

#include "world/mesh.h"

namespace sfnn::world {

// Reads a PLY, OBJ or STL file (by extension) into one triangle mesh, scaled by `scale` to
// metres. Every triangle gets part kNoPart and steel; label them afterwards. Throws
// MissingInputError if the file does not exist, DataError if it is not a readable mesh.
TriangleMesh read_mesh_file(const std::string& path, double scale = 1.0);
// The same from the bytes of a mesh file already read; `format` is "ply", "obj" or "stl" and
// `source` names the bytes in messages. Throws DataError.
TriangleMesh read_mesh_bytes(const std::string& bytes, const std::string& format,
                             const std::string& source, double scale = 1.0);

// Writes the mesh as PLY, OBJ or STL, chosen by the extension of `path`; throws IoError.
void write_mesh_file(const TriangleMesh& mesh, const std::string& path);

// The version of Assimp, as the library reports it, for the provenance of results (run.yaml).
std::string assimp_version();

}  // namespace sfnn::world
