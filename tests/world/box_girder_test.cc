#include "world/box_girder.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "support/test_support.h"
#include "world/scene.h"

namespace sfnn::world {
namespace {

int count_kind(const GroundTruth& truth, PartKind kind, bool planar) {
  int n = 0;
  for (const Part& part : truth.parts) {
    if (part.kind == kind && (part.plane_id >= 0) == planar) ++n;
  }
  return n;
}

// Every vertex of every triangle of a planar part lies on that part's ground-truth plane and
// inside its rectangle: the mesh and its ground truth describe the same surfaces.
void expect_mesh_matches_planes(const Scene& scene) {
  std::size_t checked = 0;
  for (std::size_t t = 0; t < scene.mesh.triangle_count(); ++t) {
    const Part* part = scene.truth.part(scene.mesh.triangle_part[t]);
    ASSERT_NE(part, nullptr) << "triangle " << t;
    const GtPlane* plane = scene.truth.plane(part->plane_id);
    if (!plane) continue;
    for (const auto v : scene.mesh.triangles[t]) {
      const Vec3 p = scene.mesh.vertices[v].cast<double>();
      ASSERT_TRUE(plane->contains(p, 1e-5))
          << scene.name << " " << part->name << " vertex " << p.transpose();
    }
    ++checked;
  }
  EXPECT_GT(checked, 0u);
}

TEST(BoxGirder, TunnelAIsFourWallsAndFourLBeams) {
  const Scene scene = load_scene(test::source_path("scenes/tunnel_a.yaml"));
  EXPECT_EQ(count_kind(scene.truth, PartKind::kWallPlate, true), 4);
  EXPECT_EQ(count_kind(scene.truth, PartKind::kLBeam, true),
            16);  // 4 corners x 2 legs x (face, edge)
  EXPECT_TRUE(scene.truth.manholes.empty());
  ASSERT_TRUE(scene.truth.tunnel.has_value());
  EXPECT_DOUBLE_EQ(scene.truth.tunnel->width, 1.8);
  EXPECT_DOUBLE_EQ(scene.truth.tunnel->height, 1.5);
  EXPECT_TRUE(scene.truth.tunnel->axis.isApprox(Vec3::UnitX()));
  expect_mesh_matches_planes(scene);
  // Untilted walls: the floor is z = 0 facing up, the roof z = 1.5 facing down.
  const GtPlane* floor = scene.truth.plane(1);
  ASSERT_NE(floor, nullptr);
  EXPECT_TRUE(floor->normal.isApprox(Vec3::UnitZ()));
  EXPECT_NEAR(floor->offset, 0.0, 1e-12);
  EXPECT_NEAR(floor->area, 10.0 * 1.8, 1e-9);
}

TEST(BoxGirder, GirderBHasTwelveNearlyParallelWallPlanes) {
  const Scene scene = load_scene(test::source_path("scenes/girder_b.yaml"));
  EXPECT_EQ(count_kind(scene.truth, PartKind::kWallPlate, true), 12);
  EXPECT_GT(count_kind(scene.truth, PartKind::kRivets, false), 0);
  EXPECT_EQ(count_kind(scene.truth, PartKind::kManholePlate, true), 2);  // front and back faces
  expect_mesh_matches_planes(scene);

  const Vec3 nominal[] = {Vec3::UnitZ(), -Vec3::UnitY(), -Vec3::UnitZ(), Vec3::UnitY()};
  double max_tilt = 0, max_offset = 0, min_tilt = 1;
  for (int w = 0; w < 4; ++w) {
    for (int k = 0; k < 3; ++k) {
      const GtPlane* plate = scene.truth.plane(1 + 3 * w + k);
      ASSERT_NE(plate, nullptr);
      const double tilt = std::acos(std::min(1.0, plate->normal.dot(nominal[w])));
      max_tilt = std::max(max_tilt, tilt);
      min_tilt = std::min(min_tilt, tilt);
      // Offset of the plate centre from the nominal wall, along the nominal normal.
      const double nominal_offset = w == 0 ? 0.0 : (w == 2 ? -1.5 : -0.9);
      max_offset = std::max(max_offset, std::abs(nominal[w].dot(plate->centre) - nominal_offset));
    }
  }
  // Tilts of up to 1 degree about each of two axes: at most sqrt(2) degrees in all.
  EXPECT_LE(max_tilt, deg_to_rad(1.0) * std::sqrt(2.0) + 1e-9);
  EXPECT_GT(max_tilt, deg_to_rad(0.3));
  EXPECT_LE(max_offset, 0.004 + 1e-9);
  EXPECT_GT(max_offset, 0.0005);

  ASSERT_EQ(scene.truth.manholes.size(), 1u);
  const GtManhole& m = scene.truth.manholes[0];
  EXPECT_TRUE(m.centre.isApprox(Vec3(4.5, 0, 0.75)));
  EXPECT_TRUE(m.major_axis.isApprox(Vec3::UnitZ()));
  EXPECT_DOUBLE_EQ(m.semi_major, 0.35);
  EXPECT_DOUBLE_EQ(m.semi_minor, 0.25);
  const GtPlane* front = scene.truth.plane(m.plate_plane_id);
  ASSERT_NE(front, nullptr);
  EXPECT_TRUE(front->normal.isApprox(-Vec3::UnitX()));
  EXPECT_NEAR(front->area, 1.8 * 1.5 - kPi * 0.35 * 0.25, 1e-9);
}

TEST(BoxGirder, RustIsMarkedOnSomeWallCells) {
  const Scene scene = load_scene(test::source_path("scenes/girder_b.yaml"));
  std::size_t rusty = 0;
  for (std::size_t t = 0; t < scene.mesh.triangle_count(); ++t) {
    if (scene.mesh.triangle_material[t] != Material::kRust) continue;
    ++rusty;
    EXPECT_EQ(scene.truth.part(scene.mesh.triangle_part[t])->kind, PartKind::kWallPlate);
  }
  EXPECT_GT(rusty, 100u);
  EXPECT_LT(rusty, scene.mesh.triangle_count() / 2);
}

TEST(BoxGirder, ManholeHoleIsOpen) {
  // No triangle of the manhole plate's faces has its centroid inside the elliptical hole.
  const Scene scene = load_scene(test::source_path("scenes/girder_b.yaml"));
  const GtManhole& m = scene.truth.manholes[0];
  const Vec3 minor_axis = m.normal.cross(m.major_axis);
  for (std::size_t t = 0; t < scene.mesh.triangle_count(); ++t) {
    if (scene.truth.part(scene.mesh.triangle_part[t])->kind != PartKind::kManholePlate) continue;
    Vec3 c = Vec3::Zero();
    for (const auto v : scene.mesh.triangles[t]) c += scene.mesh.vertices[v].cast<double>() / 3.0;
    const Vec3 d = c - m.centre;
    const double a = d.dot(m.major_axis) / m.semi_major, b = d.dot(minor_axis) / m.semi_minor;
    EXPECT_GT(a * a + b * b, 0.99) << "triangle " << t;
  }
}

TEST(BoxGirder, SameSeedSameMeshOtherSeedOtherTilts) {
  BoxGirderParams p;
  p.walls.plates_per_wall = 3;
  p.walls.max_tilt_deg = 1.0;
  p.walls.seed = 7;
  const auto a = generate_box_girder(p);
  const auto b = generate_box_girder(p);
  ASSERT_EQ(a.mesh.vertices.size(), b.mesh.vertices.size());
  for (std::size_t i = 0; i < a.mesh.vertices.size(); ++i) {
    ASSERT_EQ(a.mesh.vertices[i], b.mesh.vertices[i]);
  }
  p.walls.seed = 8;
  const auto c = generate_box_girder(p);
  EXPECT_FALSE(a.truth.planes[0].normal.isApprox(c.truth.planes[0].normal));
}

}  // namespace
}  // namespace sfnn::world
