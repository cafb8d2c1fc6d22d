#include "world/mesh_io.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "support/error_matchers.h"
#include "support/test_support.h"
#include "world/scene.h"

namespace sfnn::world {
namespace {

using test::error_of;

TEST(MeshIo, ExportedSceneLoadsBackWithTheSameGeometryAndLabels) {
  const Scene original = load_scene(test::source_path("scenes/tunnel_a.yaml"));
  const std::string dir = test::fresh_temp_dir();
  for (const std::string ext : {".ply", ".obj", ".stl"}) {
    const std::string path = export_scene(original, dir + "/" + ext.substr(1), ext);
    const Scene loaded = load_scene(path);
    ASSERT_EQ(loaded.mesh.triangle_count(), original.mesh.triangle_count()) << ext;
    EXPECT_EQ(loaded.truth.planes.size(), original.truth.planes.size()) << ext;
    EXPECT_EQ(loaded.bases.size(), original.bases.size()) << ext;
    // Every triangle is labelled with a plane again, and with a plane it lies on.
    std::size_t on_plane = 0;
    for (std::size_t t = 0; t < loaded.mesh.triangle_count(); ++t) {
      const GtPlane* plane = loaded.truth.plane(loaded.mesh.triangle_part[t]);
      if (!plane) continue;
      ++on_plane;
      for (const auto v : loaded.mesh.triangles[t]) {
        EXPECT_LT(std::abs(plane->signed_distance(loaded.mesh.vertices[v].cast<double>())), 1e-5);
      }
    }
    EXPECT_EQ(on_plane, loaded.mesh.triangle_count()) << ext;
  }
}

TEST(MeshIo, MissingFile) {
  EXPECT_EQ(error_of([] { read_mesh_file("/nonexistent/tunnel.ply"); }),
            "mesh file '/nonexistent/tunnel.ply' does not exist");
}

TEST(MeshIo, WrongExtension) {
  const std::string path = test::fresh_temp_dir() + "/tunnel.dae";
  test::write_file(path, "x");
  EXPECT_EQ(error_of([&] { read_mesh_file(path); }),
            path + ": expected a mesh file ending in .ply, .obj or .stl");
}

TEST(MeshIo, EmptyFileIsNotAMesh) {
  const std::string path = test::fresh_temp_dir() + "/empty.ply";
  test::write_file(path, "");
  EXPECT_EQ(error_of([&] { read_mesh_file(path); }),
            path + ":1: a PLY file starts with a line 'ply'");
}

TEST(MeshIo, MeshWithoutFacesIsEmpty) {
  const std::string path = test::fresh_temp_dir() + "/points.ply";
  test::write_file(path,
                   "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                   "property float z\nelement face 0\nproperty list uchar int vertex_indices\n"
                   "end_header\n0 0 0\n1 0 0\n0 1 0\n");
  EXPECT_EQ(error_of([&] { read_mesh_file(path); }),
            path + ":7: the mesh has no faces (expected 'element face <count>' with count >= 1)");
}

TEST(MeshIo, DegenerateMesh) {
  const std::string path = test::fresh_temp_dir() + "/flat.obj";
  // Two triangles whose vertices are collinear.
  test::write_file(path, "v 0 0 0\nv 1 0 0\nv 2 0 0\nv 3 0 0\nf 1 2 3\nf 2 3 4\n");
  EXPECT_EQ(error_of([&] { read_mesh_file(path); }),
            path + ": mesh is degenerate: all 2 triangles have zero area");
}

TEST(MeshIo, ScaleConvertsUnits) {
  const std::string path = test::fresh_temp_dir() + "/mm.obj";
  test::write_file(path, "v 0 0 0\nv 1000 0 0\nv 0 1000 0\nf 1 2 3\n");
  const TriangleMesh mesh = read_mesh_file(path, 0.001);
  EXPECT_NEAR(mesh.triangle_area(0), 0.5, 1e-6);
}

// A vertex far out passed every check, and let an eye (near the mesh's bounds) reach where
// Embree aborts. Refused past 10 km of the origin, after the scale, so a mesh in mm still loads.
TEST(MeshIo, AVertexMoreThan10KmOutIsRefusedAfterTheScale) {
  const std::string path = test::fresh_temp_dir() + "/far.obj";
  test::write_file(path, "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 -10001\nf 1 2 3\nf 1 2 4\n");
  EXPECT_EQ(error_of([&] { read_mesh_file(path); }),
            path +
                ": vertex 3 at (0, 0, -10001) m lies more than 10 km from the origin along an "
                "axis (a mesh in other units? mesh.scale gives metres per unit)");
  EXPECT_EQ(read_mesh_file(path, 0.001).triangle_count(), 2u);  // the same mesh in mm
  test::write_file(path, "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 -10000\nf 1 2 3\nf 1 2 4\n");
  EXPECT_EQ(read_mesh_file(path).triangle_count(), 2u);  // at the limit
}

TEST(MeshIo, SidecarErrorsNameTheKey) {
  const std::string dir = test::fresh_temp_dir();
  test::write_file(dir + "/tri.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  test::write_file(
      dir + "/tri.gt.yaml",
      "ground_truth:\n  parts:\n    - id: 1\n      name: floor\n      kind: wall_plate\n"
      "      plane: {normal: [0, 0, 1], offset: 0, centre: [0, 0, 0], u_axis: [0, 0, 1], "
      "half_size: [1, 1]}\n");
  test::write_file(dir + "/scene.yaml",
                   "scene:\n  name: tri\n  default_view: {eye: [0, 0, 1], target: [0, 0, 0]}\n"
                   "  mesh: {file: tri.obj, ground_truth: tri.gt.yaml}\n");
  EXPECT_EQ(error_of([&] { load_scene(dir + "/scene.yaml"); }),
            dir +
                "/tri.gt.yaml:6:72: key 'ground_truth.parts[0].plane.u_axis': expected a unit "
                "vector in the plane (perpendicular to 'normal')");
}

}  // namespace
}  // namespace sfnn::world
