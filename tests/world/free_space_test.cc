#include "world/free_space.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core/random.h"
#include "support/test_support.h"
#include "world/box_girder.h"
#include "world/scene.h"

namespace sfnn::world {
namespace {

// Points on the surface of `body`, drawn uniformly in direction.
std::vector<Vec3> surface_samples(const EllipsoidBody& body, int count, std::uint64_t seed) {
  Rng rng(seed);
  std::vector<Vec3> points;
  for (int k = 0; k < count; ++k) {
    const Vec3 u = Vec3(rng.normal(), rng.normal(), rng.normal()).normalized();
    points.push_back(body.centre + body.rotation * body.semi_axes.cwiseProduct(u));
  }
  return points;
}

EllipsoidBody tilted_body(const Vec3& centre) {
  EllipsoidBody body;
  body.centre = centre;
  body.rotation = (Eigen::AngleAxisd(0.7, Vec3::UnitZ()) * Eigen::AngleAxisd(0.4, Vec3::UnitX()))
                      .toRotationMatrix();
  body.semi_axes = Vec3(0.07, 0.07, 0.19);
  return body;
}

TEST(FreeSpace, DepthPastAPlaneIsTheEllipsoidsLowestPoint) {
  GtPlane plane;
  plane.id = 3;
  plane.normal = Vec3(0.2, -0.3, 1.0).normalized();
  plane.offset = 0.1;
  for (const double height : {0.5, 0.15, -0.2}) {
    const EllipsoidBody body = tilted_body(Vec3(0.3, 0.2, height));
    double lowest = std::numeric_limits<double>::infinity();
    for (const Vec3& p : surface_samples(body, 40000, 1)) {
      lowest = std::min(lowest, plane.signed_distance(p));
    }
    const SurfaceDepth d = depth_past_plane(body, plane);
    EXPECT_EQ(d.plane_id, 3);
    EXPECT_NEAR(d.depth, lowest, 2e-4) << height;
    EXPECT_NEAR(plane.signed_distance(d.deepest), d.depth, 1e-12);
    // The deepest point is on the body's surface.
    const Vec3 local = body.rotation.transpose() * (d.deepest - body.centre);
    EXPECT_NEAR(local.cwiseQuotient(body.semi_axes).norm(), 1.0, 1e-9);
  }
}

TEST(FreeSpace, NoTunnelOrNoWallPlatesGivesNoModel) {
  GroundTruth truth;
  GtPlane floor;
  floor.normal = Vec3::UnitZ();
  truth.add_part("floor", PartKind::kWallPlate, floor);
  EXPECT_TRUE(TunnelWalls(truth).empty());  // no tunnel
  GroundTruth other;
  other.tunnel = GtTunnel{};
  other.add_part("floor", PartKind::kOther, floor);
  EXPECT_TRUE(TunnelWalls(other).empty());  // no wall plate
}

TEST(FreeSpace, PlainTunnelPointsInsideAndBeyondEveryWall) {
  const Scene scene = load_scene(test::source_path("scenes/tunnel_a.yaml"));  // 1.8 x 1.5 x 10
  const TunnelWalls walls(scene.truth);
  ASSERT_EQ(walls.size(), 4u);
  EXPECT_NEAR(walls.at(Vec3(5, 0.1, 0.3)).depth, 0.3, 1e-12);      // floor nearest
  EXPECT_NEAR(walls.at(Vec3(5, 0.1, -0.25)).depth, -0.25, 1e-12);  // under the floor
  EXPECT_NEAR(walls.at(Vec3(5, 0.1, 1.6)).depth, -0.1, 1e-12);     // above the roof
  EXPECT_NEAR(walls.at(Vec3(5, -1.2, 0.75)).depth, -0.3, 1e-12);   // behind the right wall
  EXPECT_NEAR(walls.at(Vec3(5, -1.2, -0.5)).depth, -0.5, 1e-12);   // beyond two: the deeper
  // Beyond the open ends no plate bounds the space.
  EXPECT_EQ(walls.at(Vec3(10.5, 0, -0.25)).depth, std::numeric_limits<double>::infinity());
  // The floor's plate is reported.
  const SurfaceDepth under = walls.at(Vec3(5, 0, -0.25));
  EXPECT_EQ(scene.truth.part(under.plane_id)->name, "floor.plate1");
}

// Two plates of one wall lap at x = 2 m: the second starts on top of (inward of) the first.
// Between them is steel, so a point there is beyond the inner one.
TEST(FreeSpace, AtALapJointTheInnermostPlateDecides) {
  BoxGirderParams params;
  params.length = 4.0;
  params.walls.plates_per_wall = 2;
  params.walls.max_offset = 0.02;
  params.walls.lap = 0.2;
  params.walls.seed = 5;
  const GeneratedScene scene = generate_box_girder(params);
  const TunnelWalls walls(scene.truth);
  const GtPlane* first = nullptr;
  const GtPlane* second = nullptr;
  for (const Part& part : scene.truth.parts) {
    if (part.name == "floor.plate1") first = scene.truth.plane(part.plane_id);
    if (part.name == "floor.plate2") second = scene.truth.plane(part.plane_id);
  }
  ASSERT_NE(first, nullptr);
  ASSERT_NE(second, nullptr);
  for (const double x : {1.95, 2.0, 2.05}) {
    const Vec3 p(x, 0.0, 0.1);
    const double expected = std::min(first->signed_distance(p), second->signed_distance(p));
    EXPECT_NEAR(walls.at(p).depth, expected, 1e-12) << x;
  }
  // Away from the lap only the plate of that stretch counts.
  EXPECT_NEAR(walls.at(Vec3(1.0, 0, 0.1)).depth, first->signed_distance(Vec3(1.0, 0, 0.1)), 1e-12);
  EXPECT_NEAR(walls.at(Vec3(3.0, 0, 0.1)).depth, second->signed_distance(Vec3(3.0, 0, 0.1)), 1e-12);
}

// An ellipsoid beyond the floor that hangs over the tunnel's open end: only the part of it over
// the floor plate's stretch counts. The lowest point of that part lies on the body's surface
// (where the cut x = 0 meets it, when the body's own lowest point is over the end), so surface
// samples with x >= 0 approach it from above.
TEST(FreeSpace, ABodyOverThePlatesEndIsMeasuredWithinTheStretch) {
  const Scene scene = load_scene(test::source_path("scenes/tunnel_a.yaml"));
  const TunnelWalls walls(scene.truth);
  for (const double x : {-0.05, 0.0, 0.12}) {
    const EllipsoidBody body = tilted_body(Vec3(x, 0.0, -0.05));
    double lowest = std::numeric_limits<double>::infinity();
    for (const Vec3& p : surface_samples(body, 400000, 2)) {
      if (p.x() >= 0.0) lowest = std::min(lowest, p.z());
    }
    const SurfaceDepth d = walls.deepest(body);
    EXPECT_LE(d.depth, lowest + 1e-12) << x;
    EXPECT_NEAR(d.depth, lowest, 2e-3) << x;
    EXPECT_GE(d.deepest.x(), -1e-9) << x;
    if (x < 0.0) {
      EXPECT_NEAR(d.deepest.x(), 0.0, 1e-9);  // on the cut at the plate's end
    }
  }
}

TEST(FreeSpace, MeshCellsAreTheCellsASurfacePassesThrough) {
  TriangleMesh mesh;
  MeshBuilder build(mesh);
  // A 1 m square at z = 0.23 over a 0.1 m grid from the origin: it passes through layer 2 (0.2
  // to 0.3) and lies within half a diagonal (0.087 m) of layer 2's centres only.
  build.add_quad(Vec3(0, 0, 0.23), Vec3(1, 0, 0.23), Vec3(1, 1, 0.23), Vec3(0, 1, 0.23), 1);
  const MeshCells cells(mesh, Vec3::Zero(), 0.1, Eigen::Vector3i(10, 10, 5));
  EXPECT_EQ(cells.count(), 100u);
  EXPECT_TRUE(cells.touched(Eigen::Vector3i(3, 7, 2)));
  EXPECT_FALSE(cells.touched(Eigen::Vector3i(3, 7, 1)));
  EXPECT_FALSE(cells.touched(Eigen::Vector3i(3, 7, 3)));
  EXPECT_FALSE(cells.touched(Eigen::Vector3i(-1, 7, 2)));  // outside the grid
  // On a cell boundary (z = 0.3) both layers count.
  TriangleMesh on_face;
  MeshBuilder face(on_face);
  face.add_quad(Vec3(0, 0, 0.3), Vec3(1, 0, 0.3), Vec3(1, 1, 0.3), Vec3(0, 1, 0.3), 1);
  const MeshCells both(on_face, Vec3::Zero(), 0.1, Eigen::Vector3i(10, 10, 5));
  EXPECT_TRUE(both.touched(Eigen::Vector3i(0, 0, 2)));
  EXPECT_TRUE(both.touched(Eigen::Vector3i(0, 0, 3)));
}

}  // namespace
}  // namespace sfnn::world
