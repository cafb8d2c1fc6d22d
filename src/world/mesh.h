#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "core/types.h"

namespace sfnn::world {

// Surface property of a triangle, used by the sensor's noise models (rust scatters structured
// light, so a rusty patch drops more depth readings).
enum class Material : std::uint8_t { kSteel = 0, kRust = 1 };

// Label 0 is reserved for "nothing hit"; parts are numbered from 1.
constexpr std::uint16_t kNoPart = 0;

// An indexed triangle mesh in world coordinates (metres), with a part id and a material for every
// triangle. Part ids index GroundTruth::parts.
struct TriangleMesh {
  std::vector<Vec3f> vertices;
  std::vector<std::array<std::uint32_t, 3>> triangles;
  std::vector<std::uint16_t> triangle_part;
  std::vector<Material> triangle_material;

  std::size_t triangle_count() const { return triangles.size(); }
  double triangle_area(std::size_t index) const;
  Vec3 triangle_normal(std::size_t index) const;  // unit; zero for a degenerate triangle
  // Axis-aligned bounds of all vertices.
  Eigen::AlignedBox3d bounds() const;
};

// Appends triangles and quads to a mesh.
class MeshBuilder {
 public:
  explicit MeshBuilder(TriangleMesh& mesh) : mesh_(mesh) {}
  std::uint32_t add_vertex(const Vec3& p);
  void add_triangle(const Vec3& a, const Vec3& b, const Vec3& c, std::uint16_t part,
                    Material material = Material::kSteel);
  // Quad a-b-c-d in order around its boundary.
  void add_quad(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d, std::uint16_t part,
                Material material = Material::kSteel);

 private:
  TriangleMesh& mesh_;
};

// Throws DataError "<source>: ..." when the mesh cannot be rendered: no triangles, a vertex that
// is not finite, an index out of range, or every triangle of zero area.
void validate_mesh(const TriangleMesh& mesh, const std::string& source);

}  // namespace sfnn::world
