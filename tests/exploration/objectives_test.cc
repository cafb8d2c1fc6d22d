// The objectives against values worked out by hand, one test per equation.

#include <gtest/gtest.h>

#include <cmath>

#include "core/error.h"
#include "exploration/objective.h"
#include "planes_fixture.h"

namespace sfnn::exploration {
namespace {

using fixture::plane;

robot::CameraRay camera(const Vec3& centre, const Vec3& direction) {
  return robot::CameraRay{centre, direction.normalized()};
}

// A camera 0.75 m up on the centre line of a tunnel, looking down it (+x).
const robot::CameraRay kDown = camera(Vec3(0, 0, 0.75), Vec3::UnitX());

TEST(TunnelObjective, Eq3To5OnePlane) {
  // The floor, 2 m ahead, seen edge-on: phi = 0, d1 = sqrt(2^2 + 0.75^2), s_t = a / d1.
  const perception::Plane floor = plane(Vec3(2, 0, 0), Vec3::UnitZ(), 2.0);
  EXPECT_NEAR(TunnelObjective::plane_score(kDown, floor), 2.0 / std::sqrt(4.5625), 1e-12);
  // Tilted down by 30 degrees: phi = |n_c . n| = sin 30 = 0.5, so s_t halves.
  const robot::CameraRay tilted = camera(Vec3(0, 0, 0.75), Vec3(std::cos(kPi / 6), 0, -0.5));
  EXPECT_NEAR(TunnelObjective::plane_score(tilted, floor), 0.5 * 2.0 / std::sqrt(4.5625), 1e-12);
  // Looking straight at a plane (phi = 1) scores nothing; either side of the normal is alike.
  const perception::Plane wall = plane(Vec3(2, 0, 0.75), -Vec3::UnitX(), 3.0);
  EXPECT_NEAR(TunnelObjective::plane_score(kDown, wall), 0.0, 1e-12);
  const perception::Plane flipped = plane(Vec3(2, 0, 0), -Vec3::UnitZ(), 2.0);
  EXPECT_NEAR(TunnelObjective::plane_score(kDown, flipped),
              TunnelObjective::plane_score(kDown, floor), 1e-12);
}

TEST(TunnelObjective, Eq6SumsThePlanes) {
  const std::vector<perception::Plane> planes = {
      plane(Vec3(2, 0, 0), Vec3::UnitZ(), 2.0),        // s = 2 / sqrt(4.5625)
      plane(Vec3(2, -0.9, 0.75), Vec3::UnitY(), 1.5),  // s = 1.5 / sqrt(4.81)
      plane(Vec3(3, 0, 0.75), -Vec3::UnitX(), 1.0)};   // faced: s = 0
  const TunnelObjective g;
  EXPECT_NEAR(g.score(kDown, {planes, std::nullopt}),
              2.0 / std::sqrt(4.5625) + 1.5 / std::sqrt(4.81), 1e-12);
  EXPECT_EQ(g.score(kDown, {{}, std::nullopt}), 0.0);
}

TEST(ManholeObjective, Eq7AngleSubScore) {
  EXPECT_DOUBLE_EQ(ManholeObjective::angle_score(0.0), 1.0);
  EXPECT_NEAR(ManholeObjective::angle_score(kPi / 8), 0.5, 1e-12);
  EXPECT_NEAR(ManholeObjective::angle_score(kPi / 6), 1.0 / 3.0, 1e-12);
  EXPECT_DOUBLE_EQ(ManholeObjective::angle_score(kPi / 4), 0.0);
  // Beyond 45 degrees the sentence's "undesirable", not the printed formula's rise back to 1.
  EXPECT_DOUBLE_EQ(ManholeObjective::angle_score(kPi / 3), 0.0);
  EXPECT_DOUBLE_EQ(ManholeObjective::angle_score(kPi / 2), 0.0);
}

TEST(ManholeObjective, Eq8And9DistanceSubScore) {
  const ManholeObjective g(ObjectiveParams::Manhole{});  // d* = 1.4 m
  // d2 is the camera's distance from the plane (not from its point): 1.4 m, the ideal.
  const perception::Plane plate = plane(Vec3(1.4, 0.5, 0.2), -Vec3::UnitX(), 1.0);
  EXPECT_NEAR(g.distance_score(kDown, plate), 1.0, 1e-12);
  // 0.3 m off the ideal either way: 0.7; more than 1 m off: 0.
  EXPECT_NEAR(g.distance_score(kDown, plane(Vec3(1.7, 0, 0), -Vec3::UnitX(), 1.0)), 0.7, 1e-12);
  EXPECT_NEAR(g.distance_score(kDown, plane(Vec3(1.1, 0, 0), -Vec3::UnitX(), 1.0)), 0.7, 1e-12);
  EXPECT_EQ(g.distance_score(kDown, plane(Vec3(2.5, 0, 0), -Vec3::UnitX(), 1.0)), 0.0);
}

TEST(ManholeObjective, Eq10CentreSubScore) {
  // p_mc 0.3 m off the centre ray, 2 m ahead: 1 - 0.3.
  EXPECT_NEAR(ManholeObjective::centre_score(kDown, Vec3(2, 0.3, 0.75)), 0.7, 1e-12);
  EXPECT_NEAR(ManholeObjective::centre_score(kDown, Vec3(2, 0.0, 0.75)), 1.0, 1e-12);
  // More than 1 m off the ray, or behind the camera: 0. No p_mc: 0.
  EXPECT_EQ(ManholeObjective::centre_score(kDown, Vec3(2, 1.2, 0.75)), 0.0);
  EXPECT_EQ(ManholeObjective::centre_score(kDown, Vec3(-2, 0, 0.75)), 0.0);
  EXPECT_EQ(ManholeObjective::centre_score(kDown, std::nullopt), 0.0);
}

// Eq. 7-10 as printed, beside the readings of their sentences (docs/paper-map.md).
TEST(ManholeObjective, Eq7To10AsPrinted) {
  EXPECT_DOUBLE_EQ(ManholeObjective::angle_score_printed(0.0), 1.0);
  EXPECT_DOUBLE_EQ(ManholeObjective::angle_score_printed(kPi / 4), 0.0);
  EXPECT_DOUBLE_EQ(ManholeObjective::angle_score_printed(kPi / 2), 1.0);  // rises again
  ObjectiveParams::Manhole params;                                        // d* = 1.4 m
  params.eq8_10 = Reading::kPrinted;
  const ManholeObjective g(params);
  // The camera 1 m from the plate: printed d2 = 1 - (1 - 1.4) = 1.4 = d*, so s_dist = 1; at
  // 1.4 m (the reading's ideal) d2 = 1, s_dist = 0.6: the printed formula peaks at 1 m.
  EXPECT_NEAR(g.distance_score_printed(kDown, plane(Vec3(1.0, 0, 0), -Vec3::UnitX(), 1.0)), 1.0,
              1e-12);
  EXPECT_NEAR(g.distance_score_printed(kDown, plane(Vec3(1.4, 0, 0), -Vec3::UnitX(), 1.0)), 0.6,
              1e-12);
  // Eq. 10 printed: 1 - the camera's distance from p_mc, unbounded below.
  EXPECT_DOUBLE_EQ(ManholeObjective::centre_score_printed(kDown, Vec3(0.5, 0, 0.75)), 0.5);
  EXPECT_DOUBLE_EQ(ManholeObjective::centre_score_printed(kDown, Vec3(3, 0, 0.75)), -2.0);
  EXPECT_EQ(ManholeObjective::centre_score_printed(kDown, std::nullopt), 0.0);
  // The plane score follows the reading chosen (p_mc on the centre ray, 1 m ahead).
  const perception::Plane plate = plane(Vec3(1.0, 0, 0), -Vec3::UnitX(), 2.0);
  const ManholeObjective sentence(ObjectiveParams::Manhole{});
  EXPECT_NEAR(g.plane_score(kDown, plate, Vec3(1.0, 0, 0.75)), 2.0 * (1.0 + 1.0 + 0.0), 1e-12);
  EXPECT_NEAR(sentence.plane_score(kDown, plate, Vec3(1.0, 0, 0.75)), 2.0 * (1.0 + 0.6 + 1.0),
              1e-12);
}

TEST(ManholeObjective, Eq11And12WithTheFilters) {
  const ManholeObjective g(ObjectiveParams::Manhole{});  // theta_ignore 70 deg, d_max 2.8 m
  const Vec3 p_mc(1.4, 0.3, 0.75);
  // Faced at the ideal distance, p_mc 0.3 m off the ray: 0.8 (1 + 1 + 0.7).
  const perception::Plane plate = plane(Vec3(1.4, 0, 0.75), -Vec3::UnitX(), 0.8);
  EXPECT_NEAR(g.plane_score(kDown, plate, p_mc), 0.8 * 2.7, 1e-12);
  // The floor is seen at 90 degrees: past theta_ignore, filtered.
  const perception::Plane floor = plane(Vec3(1.4, 0, 0), Vec3::UnitZ(), 3.0);
  EXPECT_FALSE(g.kept(kDown, floor));
  EXPECT_EQ(g.plane_score(kDown, floor, p_mc), 0.0);
  // Seen at 60 degrees it stays: angle 0 (60 > 45), distance 1 - |0.75 - 1.4| = 0.35, centre 0.7.
  const perception::Plane slanted =
      plane(Vec3(1.4, 0, 0.75 - 0.75), Vec3(-0.5, 0, std::sqrt(0.75)), 1.0);
  EXPECT_TRUE(g.kept(kDown, slanted));
  const double d2 = std::abs(slanted.normal.dot(kDown.centre - slanted.point));
  EXPECT_NEAR(g.plane_score(kDown, slanted, p_mc), 1.0 * (0.0 + (1.0 - std::abs(d2 - 1.4)) + 0.7),
              1e-12);
  // Farther than d_max (eq. 4's distance): filtered.
  const perception::Plane far_plate = plane(Vec3(2.9, 0, 0.75), -Vec3::UnitX(), 0.8);
  EXPECT_FALSE(g.kept(kDown, far_plate));
  // Eq. 12: the sum over the planes.
  EXPECT_NEAR(g.score(kDown, {{plate, floor, slanted, far_plate}, p_mc}),
              g.plane_score(kDown, plate, p_mc) + g.plane_score(kDown, slanted, p_mc), 1e-12);
}

TEST(WeightedObjective, SumsNamedObjectivesWithTheirWeights) {
  ObjectiveParams params;
  params.weighted.terms = {{"tunnel", 2.0}, {"manhole", 0.5}};
  const std::vector<perception::Plane> planes = {plane(Vec3(2, 0, 0), Vec3::UnitZ(), 2.0),
                                                 plane(Vec3(1.4, 0, 0.75), -Vec3::UnitX(), 0.8)};
  const ObjectiveInput input{planes, Vec3(1.4, 0.3, 0.75)};
  const auto weighted = make_objective("weighted", params);
  EXPECT_NEAR(weighted->score(kDown, input),
              2.0 * TunnelObjective().score(kDown, input) +
                  0.5 * ManholeObjective(params.manhole).score(kDown, input),
              1e-12);
  params.weighted.terms = {{"weighted", 1.0}};
  EXPECT_THROW(make_objective("weighted", params), Error);
}

// Every registered objective: named as registered, 0 without planes, never negative.
TEST(ObjectiveRegistry, EveryObjectiveKeepsTheContract) {
  const std::vector<perception::Plane> planes = {plane(Vec3(2, 0, 0), Vec3::UnitZ(), 2.0),
                                                 plane(Vec3(1.4, 0, 0.75), -Vec3::UnitX(), 0.8)};
  ASSERT_GE(objectives().size(), 3u);
  for (const ObjectiveInfo& info : objectives()) {
    const auto g = info.make(ObjectiveParams{});
    EXPECT_EQ(g->name(), info.name);
    EXPECT_EQ(g->score(kDown, {{}, std::nullopt}), 0.0) << info.name;
    for (double yaw = -kPi; yaw < kPi; yaw += 0.3) {
      const robot::CameraRay c = camera(Vec3(0, 0, 0.75), Vec3(std::cos(yaw), std::sin(yaw), 0.1));
      EXPECT_GE(g->score(c, {planes, Vec3(1.4, 0, 0.75)}), 0.0) << info.name;
    }
  }
  EXPECT_THROW(make_objective("nothing", {}), Error);
}

}  // namespace
}  // namespace sfnn::exploration
