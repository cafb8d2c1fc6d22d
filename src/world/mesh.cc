#include "world/mesh.h"

#include <cmath>

#include "core/error.h"
#include "core/format.h"

namespace sfnn::world {

double TriangleMesh::triangle_area(std::size_t index) const {
  const auto& t = triangles[index];
  const Vec3 a = vertices[t[0]].cast<double>();
  const Vec3 b = vertices[t[1]].cast<double>();
  const Vec3 c = vertices[t[2]].cast<double>();
  return 0.5 * (b - a).cross(c - a).norm();
}

Vec3 TriangleMesh::triangle_normal(std::size_t index) const {
  const auto& t = triangles[index];
  const Vec3 a = vertices[t[0]].cast<double>();
  const Vec3 b = vertices[t[1]].cast<double>();
  const Vec3 c = vertices[t[2]].cast<double>();
  const Vec3 n = (b - a).cross(c - a);
  const double length = n.norm();
  return length > 0.0 ? Vec3(n / length) : Vec3::Zero();
}

Eigen::AlignedBox3d TriangleMesh::bounds() const {
  Eigen::AlignedBox3d box;
  for (const auto& v : vertices) box.extend(v.cast<double>());
  return box;
}

std::uint32_t MeshBuilder::add_vertex(const Vec3& p) {
  mesh_.vertices.push_back(p.cast<float>());
  return static_cast<std::uint32_t>(mesh_.vertices.size() - 1);
}

void MeshBuilder::add_triangle(const Vec3& a, const Vec3& b, const Vec3& c, std::uint16_t part,
                               Material material) {
  const std::uint32_t ia = add_vertex(a);
  const std::uint32_t ib = add_vertex(b);
  const std::uint32_t ic = add_vertex(c);
  mesh_.triangles.push_back({ia, ib, ic});
  mesh_.triangle_part.push_back(part);
  mesh_.triangle_material.push_back(material);
}

void MeshBuilder::add_quad(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d,
                           std::uint16_t part, Material material) {
  const std::uint32_t ia = add_vertex(a);
  const std::uint32_t ib = add_vertex(b);
  const std::uint32_t ic = add_vertex(c);
  const std::uint32_t id = add_vertex(d);
  mesh_.triangles.push_back({ia, ib, ic});
  mesh_.triangles.push_back({ia, ic, id});
  for (int i = 0; i < 2; ++i) {
    mesh_.triangle_part.push_back(part);
    mesh_.triangle_material.push_back(material);
  }
}

void validate_mesh(const TriangleMesh& mesh, const std::string& source) {
  if (mesh.triangles.empty()) throw DataError(source + ": mesh is empty: it has no triangles");
  if (mesh.triangle_part.size() != mesh.triangles.size() ||
      mesh.triangle_material.size() != mesh.triangles.size()) {
    throw DataError(source + ": mesh has " + std::to_string(mesh.triangles.size()) +
                    " triangles but labels for " + std::to_string(mesh.triangle_part.size()));
  }
  // Float vertices a millimetre apart at 10 km, and Embree aborts on rays from beyond about
  // 1e18 m, which the eyes' limit (near the mesh) then keeps far off.
  constexpr float kMaxCoordinate = 1e4f;
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    const Vec3f& v = mesh.vertices[i];
    if (!v.allFinite()) {
      throw DataError(source + ": vertex " + std::to_string(i) + " is not a finite point");
    }
    if (v.cwiseAbs().maxCoeff() > kMaxCoordinate) {
      throw DataError(source + ": vertex " + std::to_string(i) + " at (" + format_number(v.x()) +
                      ", " + format_number(v.y()) + ", " + format_number(v.z()) +
                      ") m lies more than 10 km from the origin along an axis (a mesh in other "
                      "units? mesh.scale gives metres per unit)");
    }
  }
  std::size_t degenerate = 0;
  for (std::size_t i = 0; i < mesh.triangles.size(); ++i) {
    for (const std::uint32_t v : mesh.triangles[i]) {
      if (v >= mesh.vertices.size()) {
        throw DataError(source + ": triangle " + std::to_string(i) + " refers to vertex " +
                        std::to_string(v) + " of " + std::to_string(mesh.vertices.size()));
      }
    }
    if (!(mesh.triangle_area(i) > 1e-12)) ++degenerate;
  }
  if (degenerate == mesh.triangles.size()) {
    throw DataError(source + ": mesh is degenerate: all " + std::to_string(degenerate) +
                    " triangles have zero area");
  }
}

}  // namespace sfnn::world
