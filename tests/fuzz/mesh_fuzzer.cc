// Fuzz target: mesh import (PLY, OBJ, STL through the checks and Assimp) with its ground-truth
// sidecar. The input's first byte picks the format ('p' PLY, 'o' OBJ, 's' STL; any other byte
// by its value modulo 3); then the mesh file's bytes, a line `#--- ground truth ---` and the
// sidecar YAML (without that line: the mesh alone). A mesh that loads must be renderable, and
// labelling it by the sidecar's planes must give every triangle a part of the ground truth.

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>

#include "core/config.h"
#include "core/log.h"
#include "fuzz/fuzz_support.h"
#include "world/ground_truth.h"
#include "world/mesh.h"
#include "world/mesh_io.h"

namespace sfnn::fuzz {
namespace {

const char* const kMeshName = "fuzz-mesh";
const char* const kTruthName = "fuzz.gt.yaml";

std::string format_of(std::uint8_t selector) {
  switch (selector) {
    case 'p': return "ply";
    case 'o': return "obj";
    case 's': return "stl";
    default: return selector % 3 == 0 ? "ply" : selector % 3 == 1 ? "obj" : "stl";
  }
}

void check_mesh(const world::TriangleMesh& mesh) {
  require(!mesh.triangles.empty(), "at least one triangle");
  for (const Vec3f& v : mesh.vertices) require(v.allFinite(), "every vertex finite");
  for (const auto& t : mesh.triangles) {
    for (const std::uint32_t index : t) require(index < mesh.vertices.size(), "indices in range");
  }
  require(mesh.triangle_part.size() == mesh.triangles.size() &&
              mesh.triangle_material.size() == mesh.triangles.size(),
          "one part and one material per triangle");
}

void check_import(const std::string& input) {
  if (input.empty()) return;
  const std::string format = format_of(static_cast<std::uint8_t>(input[0]));
  const Split parts = split_at_marker(std::string_view(input).substr(1), "#--- ground truth ---");
  world::TriangleMesh mesh =
      world::read_mesh_bytes(parts.first, format, std::string(kMeshName) + "." + format);
  check_mesh(mesh);
  if (!parts.found) return;
  world::GroundTruth truth =
      world::read_ground_truth(ConfigNode::parse_string(parts.second, kTruthName));
  world::label_mesh_by_planes(mesh, truth, 0.005);
  world::validate_mesh(mesh, kMeshName);
  for (const std::uint16_t part : mesh.triangle_part) {
    require(part != world::kNoPart && part <= truth.parts.size(),
            "every labelled triangle has a ground-truth part");
  }
}

}  // namespace
}  // namespace sfnn::fuzz

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return sfnn::fuzz::fuzz_one(data, size, sfnn::fuzz::check_import,
                              {sfnn::fuzz::kMeshName, sfnn::fuzz::kTruthName});
}
