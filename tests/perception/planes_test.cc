// Planes and areas of analytic rectangles and of the scenes' default views.

#include <gtest/gtest.h>

#include <map>

#include "core/error.h"
#include "core/label_image.h"
#include "core/random.h"
#include "perception/perception.h"
#include "sensor/noise.h"
#include "sensor/ray_caster.h"
#include "support/error_matchers.h"
#include "support/test_support.h"
#include "synthetic.h"
#include "world/scene.h"

namespace sfnn::perception {
namespace {

using test::angle_deg;

PerceptionParams both_areas() {
  PerceptionParams p;
  p.area.method = AreaMethod::kBoth;
  return p;
}

struct RectangleCase {
  const char* name;
  Vec3 eye;
  Vec3 centre;
  Vec3 normal;
  double width;
  double height;
};

class Rectangle : public ::testing::TestWithParam<RectangleCase> {};

// A rectangle wholly in view is one plane: its normal within 1 degree, its offset within 2 mm, and
// both areas within 2 % of width x height (and of each other).
TEST_P(Rectangle, OnePlaneWithTheAnalyticNormalAndArea) {
  const RectangleCase& c = GetParam();
  world::TriangleMesh mesh;
  const Vec3 n = c.normal.normalized();
  const Vec3 u = (std::abs(n.z()) < 0.9 ? Vec3::UnitZ() : Vec3::UnitX()).cross(n);
  test::add_rectangle(mesh, c.centre, n, u, c.width, c.height);
  const sensor::DepthImage image = test::render(mesh, c.eye, c.centre);
  Perception perception(both_areas(), 1);
  const PlaneFrame frame = perception.process(image);
  ASSERT_EQ(frame.planes.size(), 1u);
  const Plane& p = frame.planes[0];
  EXPECT_LT(angle_deg(p.normal, n), 1.0);
  EXPECT_NEAR(p.offset, n.dot(c.centre), 0.002);
  EXPECT_EQ(p.inliers, image.valid_count());
  const double area = c.width * c.height;
  EXPECT_NEAR(p.area_footprint / area, 1.0, 0.02) << p.area_footprint << " vs " << area;
  EXPECT_NEAR(p.area_mesh / area, 1.0, 0.02) << p.area_mesh << " vs " << area;
  EXPECT_NEAR(p.area_mesh / p.area_footprint, 1.0, 0.02);
  EXPECT_EQ(p.area, p.area_footprint);  // the footprint is what `area` reports
  EXPECT_LT(p.rms, 1e-3);
}

INSTANTIATE_TEST_SUITE_P(
    Views, Rectangle,
    ::testing::Values(
        RectangleCase{"FrontoParallel", Vec3(0, 0, 1), Vec3(1.5, 0, 1), Vec3(-1, 0, 0), 1.0, 0.6},
        RectangleCase{"Turned40", Vec3(0, 0, 1), Vec3(2.0, 0.1, 1.1),
                      Vec3(-std::cos(deg_to_rad(40)), std::sin(deg_to_rad(40)), 0), 1.2, 0.8},
        RectangleCase{"TiltedAndOffCentre", Vec3(0, 0.2, 1), Vec3(2.5, -0.3, 0.8), Vec3(-1, 0, 1.2),
                      1.0, 0.9},
        RectangleCase{"Near", Vec3(0, 0, 1), Vec3(0.8, 0, 1), Vec3(-1, 0, 0), 0.5, 0.4}),
    [](const auto& info) { return std::string(info.param.name); });

TEST(Planes, TwoRectanglesAtTwoDepthsAreTwoPlanes) {
  world::TriangleMesh mesh;
  test::add_rectangle(mesh, Vec3(2.5, 0, 1), Vec3(-1, 0, 0), Vec3(0, 1, 0), 2.5, 2.0, 1);
  test::add_rectangle(mesh, Vec3(1.5, 0.1, 1), Vec3(-1, 0, 0), Vec3(0, 1, 0), 0.4, 0.3, 2);
  const sensor::DepthImage image = test::render(mesh, Vec3(0, 0, 1), Vec3(1, 0, 1));
  Perception perception(both_areas(), 1);
  const PlaneFrame frame = perception.process(image);
  ASSERT_EQ(frame.planes.size(), 2u);
  // Largest first; the small one in front is whole, the big one has its shadow cut out.
  EXPECT_NEAR(frame.planes[0].offset, -2.5, 0.002);
  EXPECT_NEAR(frame.planes[1].offset, -1.5, 0.002);
  EXPECT_NEAR(frame.planes[1].area_footprint, 0.4 * 0.3, 0.02 * 0.12);
  // Every pixel with depth is an inlier of exactly one plane; the labels are the masks.
  std::size_t labelled = 0;
  for (const auto l : frame.labels) labelled += l != kNoPlane;
  EXPECT_EQ(labelled, image.valid_count());
  EXPECT_EQ(frame.planes[0].inliers + frame.planes[1].inliers, labelled);
  const auto mask = frame.mask(1);
  EXPECT_EQ(static_cast<std::size_t>(std::count(mask.begin(), mask.end(), 1)),
            frame.planes[1].inliers);
  // Boundary pixels are inliers next to a non-inlier.
  for (const auto i : frame.planes[1].boundary) EXPECT_EQ(frame.labels[i], 1);
  for (const Vec3& p : frame.boundary_points(frame.planes[1])) EXPECT_NEAR(p.x(), 1.5, 1e-6);
}

TEST(Planes, MismatchedDepthBufferIsADataError) {
  sensor::DepthImage image;
  image.depth.assign(10, 1.0f);
  Perception perception;
  EXPECT_EQ(test::error_of([&] { perception.process(image); }),
            "depth image has 10 values for a 640x480 camera");
}

// The surfaces of each scene that its default view shows: the four walls (by the direction of
// their normal, plates merged) and the manhole plate, each seen by at least 2 % of the pixels.
struct Surfaces {
  std::map<int, std::size_t> pixels;  // surface -> pixels with depth
  std::map<int, int> of_part;         // part id -> surface (0-3 walls, 4 manhole plate)
};

Surfaces surfaces_seen(const world::Scene& scene, const sensor::Scan& scan) {
  Surfaces s;
  const auto& t = *scene.truth.tunnel;
  const Vec3 h = t.axis.cross(t.width_axis);
  const Vec3 directions[4] = {t.width_axis, -t.width_axis, h, -h};
  for (const auto& part : scene.truth.parts) {
    const world::GtPlane* plane = scene.truth.plane(part.plane_id);
    if (!plane) continue;
    if (part.kind == world::PartKind::kManholePlate) s.of_part[part.id] = 4;
    if (part.kind != world::PartKind::kWallPlate) continue;
    for (int w = 0; w < 4; ++w) {
      if (plane->normal.dot(directions[w]) > 0.99) s.of_part[part.id] = w;
    }
  }
  for (std::size_t i = 0; i < scan.labels.size(); ++i) {
    const auto it = s.of_part.find(scan.labels[i]);
    if (it != s.of_part.end() && scan.image.depth[i] > 0) ++s.pixels[it->second];
  }
  return s;
}

// The scene's default view through the Structure Sensor, with `noise` drawn from `seed`.
sensor::Scan default_view(const world::Scene& scene, const std::string& noise, std::uint64_t seed) {
  const sensor::RayCaster caster(scene.mesh);
  sensor::Scan scan = caster.render(sensor::Intrinsics::structure_sensor(),
                                    look_at(scene.default_view.eye, scene.default_view.target), 1);
  sensor::make_noise_model(noise)->apply(scan, seed);
  return scan;
}

void expect_planes_match_the_scene(const std::string& scene_name, const std::string& noise) {
  const world::Scene scene = world::load_scene(test::source_path("scenes/" + scene_name + ".yaml"));
  const sensor::Scan scan = default_view(scene, noise, 7);
  Perception perception({}, 1);
  const PlaneFrame frame = perception.process(scan.image);
  const Surfaces surfaces = surfaces_seen(scene, scan);
  std::map<int, int> planes_per_surface;
  for (const auto& p : frame.planes) {
    if (p.area < 0.3) continue;
    // The part most of its pixels see, and that part's true plane.
    std::map<int, std::size_t> votes;
    for (std::size_t i = 0; i < frame.labels.size(); ++i) {
      if (frame.labels[i] == p.id) ++votes[scan.labels[i]];
    }
    const auto best =
        std::max_element(votes.begin(), votes.end(),
                         [](const auto& a, const auto& b) { return a.second < b.second; });
    const world::Part* part = scene.truth.part(best->first);
    ASSERT_TRUE(part) << scene_name << " plane " << p.id;
    const world::GtPlane* truth = scene.truth.plane(part->plane_id);
    ASSERT_TRUE(truth) << part->name;
    // Wall plates are tilted by up to 1 degree and offset by 4 mm, and a plane may span several.
    EXPECT_LT(angle_deg(p.normal, truth->normal), 1.5) << scene_name << " " << part->name;
    EXPECT_LT(std::abs(truth->signed_distance(p.point)), 0.02) << scene_name << " " << part->name;
    ASSERT_TRUE(surfaces.of_part.count(part->id)) << part->name;
    ++planes_per_surface[surfaces.of_part.at(part->id)];
  }
  // Each surface in good view is exactly one plane.
  for (const auto& [surface, pixels] : surfaces.pixels) {
    if (pixels < scan.labels.size() / 50) continue;
    EXPECT_EQ(planes_per_surface[surface], 1) << scene_name << " surface " << surface;
  }
}

TEST(Planes, EachSceneDefaultViewGivesOnePlanePerSurface) {
  for (const char* scene : {"tunnel_a", "girder_b", "lab_c", "replica_d"}) {
    expect_planes_match_the_scene(scene, "none");
  }
}

TEST(Planes, StructuredLightNoiseStillGivesOnePlanePerSurface) {
  for (const char* scene : {"girder_b", "lab_c"})
    expect_planes_match_the_scene(scene, "structured_light");
}

// The paper's triangulated area and the per-pixel footprint agree within 2 % on every plane of at
// least 0.3 m^2 in the scenes' default views (the mesh, spanning pixel centres, is half a pixel
// short along each boundary, which matters more for small planes).
TEST(Planes, MeshAndFootprintAreasAgreeOnTheScenesLargePlanes) {
  for (const auto& [name, noise] :
       {std::pair{"tunnel_a", "none"}, std::pair{"girder_b", "none"}, std::pair{"lab_c", "none"},
        std::pair{"replica_d", "none"}, std::pair{"girder_b", "structured_light"}}) {
    const world::Scene scene =
        world::load_scene(test::source_path(std::string("scenes/") + name + ".yaml"));
    const sensor::Scan scan = default_view(scene, noise, 7);
    Perception perception(both_areas(), 1);
    const PlaneFrame frame = perception.process(scan.image);
    int large = 0;
    for (const auto& p : frame.planes) {
      if (p.area < 0.3) continue;
      ++large;
      EXPECT_NEAR(p.area_mesh / p.area_footprint, 1.0, 0.02)
          << name << " " << noise << " plane " << p.id;
      EXPECT_LT(p.area_mesh, p.area_footprint);  // never more: the mesh spans pixel centres
    }
    EXPECT_GE(large, 4) << name;
  }
}

// Each plane's boundary is every one of its pixels with a 4-neighbour of another label or outside
// the image (core/label_image.h), in raster order, and its box is its pixels' bounds: checked
// pixel by pixel against perception's run-by-run outlines, on views with many planes.
TEST(Planes, BoundariesAndBoxesArePixelByPixelTheLabelImages) {
  for (const auto& [name, noise] : {std::pair{"girder_b", "none"}, std::pair{"replica_d", "none"},
                                    std::pair{"girder_b", "structured_light"}}) {
    const world::Scene scene =
        world::load_scene(test::source_path(std::string("scenes/") + name + ".yaml"));
    const sensor::Scan scan = default_view(scene, noise, 5);
    Perception perception({}, 2);
    const PlaneFrame frame = perception.process(scan.image);
    const int w = frame.intrinsics.width, h = frame.intrinsics.height;
    std::vector<std::vector<std::uint32_t>> boundaries(frame.planes.size());
    std::vector<PixelBox> boxes(frame.planes.size(), PixelBox::none(w, h));
    for (int v = 0; v < h; ++v) {
      for (int u = 0; u < w; ++u) {
        const std::size_t i = static_cast<std::size_t>(v) * w + u;
        const std::int32_t id = frame.labels[i];
        if (id == kNoPlane) continue;
        boxes[id].add(u, v);
        if (on_region_boundary(frame.labels.data(), w, h, u, v)) {
          boundaries[id].push_back(static_cast<std::uint32_t>(i));
        }
      }
    }
    ASSERT_GE(frame.planes.size(), 4u) << name;
    for (const Plane& p : frame.planes) {
      EXPECT_EQ(p.boundary, boundaries[p.id]) << name << " " << noise << " plane " << p.id;
      EXPECT_EQ(p.box.u_min, boxes[p.id].u_min) << name << " plane " << p.id;
      EXPECT_EQ(p.box.v_min, boxes[p.id].v_min) << name << " plane " << p.id;
      EXPECT_EQ(p.box.u_max, boxes[p.id].u_max) << name << " plane " << p.id;
      EXPECT_EQ(p.box.v_max, boxes[p.id].v_max) << name << " plane " << p.id;
    }
  }
}

TEST(Planes, SameResultForAnyThreadCountAndAcrossFrames) {
  const world::Scene scene = world::load_scene(test::source_path("scenes/girder_b.yaml"));
  const sensor::RayCaster caster(scene.mesh);
  sensor::Scan scan = caster.render(sensor::Intrinsics::structure_sensor(),
                                    look_at(scene.default_view.eye, scene.default_view.target), 1);
  sensor::make_noise_model("structured_light")->apply(scan, 3);
  Perception one({}, 1), two({}, 2);
  const PlaneFrame a = one.process(scan.image);
  const PlaneFrame b = two.process(scan.image);
  const PlaneFrame c = two.process(scan.image);  // the estimators kept alive give the same
  EXPECT_EQ(a.labels, b.labels);
  EXPECT_EQ(b.labels, c.labels);
  ASSERT_EQ(a.planes.size(), b.planes.size());
  for (std::size_t i = 0; i < a.planes.size(); ++i) {
    EXPECT_EQ(a.planes[i].normal, b.planes[i].normal);
    EXPECT_EQ(a.planes[i].area, c.planes[i].area);
  }
}

}  // namespace
}  // namespace sfnn::perception
