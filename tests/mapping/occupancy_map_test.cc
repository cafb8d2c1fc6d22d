#include "mapping/occupancy_map.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <set>

#include "core/random.h"
#include "sensor/noise.h"
#include "sensor/ray_caster.h"
#include "support/error_matchers.h"
#include "support/name_tables.h"
#include "support/test_support.h"
#include "world/scene.h"

namespace sfnn::mapping {
namespace {

// A one-pixel camera at `eye` looking along +x with a reading at `depth` (0: none).
sensor::DepthImage one_ray(const Vec3& eye, float depth, double max_range = 3.5) {
  sensor::DepthImage image;
  image.intrinsics = sensor::Intrinsics::from_horizontal_fov(1, 1, 0.1, 0.0, max_range);
  image.X_WC = look_at(eye, eye + Vec3::UnitX());
  image.depth = {depth};
  return image;
}

// A 2 m x 0.1 m x 0.1 m row of 0.1 m cells along x, no margin.
OccupancyMap row_map() {
  MapParams params;
  params.resolution = 0.1;
  params.margin = 0.0;
  params.ray_stride = 1;
  return OccupancyMap(Eigen::AlignedBox3d(Vec3(0, 0, 0), Vec3(2.0, 0.1, 0.1)), params);
}

TEST(OccupancyMap, CellStateNamesBothWays) {
  test::expect_two_way_names(cell_states(), CellState::kOccupied,
                             [](CellState s) { return to_string(s); });
}

TEST(OccupancyMap, AReadingFreesTheCellsBeforeItAndOccupiesItsOwn) {
  OccupancyMap map = row_map();
  ASSERT_EQ(map.dims(), CellIndex(20, 1, 1));
  map.integrate(one_ray(Vec3(0.05, 0.05, 0.05), 0.6f), 1);  // hit at x = 0.65: cell 6
  for (int x = 0; x < 6; ++x) EXPECT_EQ(map.state(CellIndex(x, 0, 0)), CellState::kFree) << x;
  EXPECT_EQ(map.state(CellIndex(6, 0, 0)), CellState::kOccupied);
  for (int x = 7; x < 20; ++x) EXPECT_EQ(map.state(CellIndex(x, 0, 0)), CellState::kUnknown) << x;
  EXPECT_EQ(map.counts(), (std::array<std::size_t, 3>{13, 6, 1}));
  // OctoMap's log-odds: one miss log(0.4 / 0.6), one hit log(0.7 / 0.3).
  EXPECT_NEAR(map.log_odds(CellIndex(2, 0, 0)), std::log(0.4 / 0.6), 1e-6);
  EXPECT_NEAR(map.log_odds(CellIndex(6, 0, 0)), std::log(0.7 / 0.3), 1e-6);
  // Outside the grid everything is unknown.
  EXPECT_EQ(map.state_at(Vec3(-1, 0, 0)), CellState::kUnknown);
  EXPECT_EQ(map.state_at(Vec3(std::nan(""), 0, 0)), CellState::kUnknown);
}

// The cells a segment passes through, by sampling it finely (an independent reference for the
// walk; the segments below pass no cell corner).
std::set<std::array<int, 3>> cells_along(const Vec3& a, const Vec3& b, double cell) {
  std::set<std::array<int, 3>> cells;
  constexpr int kSamples = 200000;
  for (int i = 0; i <= kSamples; ++i) {
    const Vec3 p = a + (b - a) * (static_cast<double>(i) / kSamples);
    cells.insert({static_cast<int>(std::floor(p.x() / cell)),
                  static_cast<int>(std::floor(p.y() / cell)),
                  static_cast<int>(std::floor(p.z() / cell))});
  }
  return cells;
}

TEST(OccupancyMap, AReadingIsCastToTheCentreOfTheCellItEndsIn) {
  MapParams params;
  params.resolution = 0.1;
  params.margin = 0.0;
  params.ray_stride = 1;
  OccupancyMap map(Eigen::AlignedBox3d(Vec3(0, 0, 0), Vec3(1, 1, 1)), params);
  const Vec3 eye(0.05, 0.05, 0.55), aim(0.59, 0.31, 0.57);
  sensor::DepthImage image = one_ray(eye, 0.0f);
  image.X_WC = look_at(eye, aim);
  image.depth = {static_cast<float>((aim - eye).norm())};
  const Vec3 hit = image.X_WC * (image.intrinsics.ray(0, 0) * static_cast<double>(image.depth[0]));
  const CellIndex end = (hit / 0.1).array().floor().cast<int>();
  ASSERT_EQ(end, CellIndex(5, 3, 5));
  const Vec3 centre = (end.cast<double>() + Vec3::Constant(0.5)) * 0.1;
  // The pixel's own ray and the ray to the centre cross different cells: the test can tell them.
  std::set<std::array<int, 3>> expected = cells_along(eye, centre, 0.1);
  ASSERT_NE(cells_along(eye, hit, 0.1), expected);
  map.integrate(image, 1);
  expected.erase({end.x(), end.y(), end.z()});
  std::set<std::array<int, 3>> free;
  for (int z = 0; z < 10; ++z) {
    for (int y = 0; y < 10; ++y) {
      for (int x = 0; x < 10; ++x) {
        const CellState s = map.state(CellIndex(x, y, z));
        if (s == CellState::kFree) free.insert({x, y, z});
        if (s == CellState::kOccupied) {
          EXPECT_EQ(CellIndex(x, y, z), end);
        }
      }
    }
  }
  EXPECT_EQ(free, expected);
  EXPECT_EQ(map.state(end), CellState::kOccupied);
}

TEST(OccupancyMap, ReadingsEndingInOneCellAreOneRay) {
  // A 40 x 30 camera whose 1200 readings are all at 0.35 m, in 0.1 m cells: they end in a
  // handful of cells, and the map is the one of a ray to each of those cells' centres.
  MapParams params;
  params.resolution = 0.1;
  params.margin = 0.0;
  params.ray_stride = 1;
  const Eigen::AlignedBox3d box(Vec3(0, 0, 0), Vec3(1, 1, 1));
  OccupancyMap map(box, params), reference(box, params);
  sensor::DepthImage image;
  image.intrinsics = sensor::Intrinsics::from_horizontal_fov(40, 30, deg_to_rad(20), 0.0, 3.5);
  const Vec3 eye(0.12, 0.47, 0.53);
  image.X_WC = look_at(eye, eye + Vec3::UnitX());
  image.depth.assign(image.intrinsics.pixel_count(), 0.35f);
  map.integrate(image, 1);
  std::set<std::array<int, 3>> ends;
  for (int v = 0; v < 30; ++v) {
    for (int u = 0; u < 40; ++u) {
      const Vec3 hit = image.X_WC * (image.intrinsics.ray(u, v) * 0.35);
      const CellIndex c = (hit / 0.1).array().floor().cast<int>();
      ends.insert({c.x(), c.y(), c.z()});
    }
  }
  ASSERT_LT(ends.size(), 10u);
  for (const auto& e : ends) {
    const Vec3 centre = (Vec3(e[0], e[1], e[2]) + Vec3::Constant(0.5)) * 0.1;
    sensor::DepthImage ray = one_ray(eye, 0.0f);
    ray.X_WC = look_at(eye, centre);
    // One reading along the pixel's axis to the centre: its end is the centre's cell.
    const double along = (centre - eye).norm() / ray.intrinsics.ray(0, 0).norm();
    ray.depth = {static_cast<float>(along)};
    reference.integrate(ray, 1);
  }
  for (int z = 0; z < 10; ++z) {
    for (int y = 0; y < 10; ++y) {
      for (int x = 0; x < 10; ++x) {
        const CellIndex c(x, y, z);
        EXPECT_EQ(map.state(c), reference.state(c)) << c.transpose();
      }
    }
  }
  EXPECT_EQ(map.counts()[static_cast<int>(CellState::kOccupied)], ends.size());
}

TEST(OccupancyMap, NoReadingCarvesNothing) {
  OccupancyMap map = row_map();
  map.integrate(one_ray(Vec3(0.05, 0.05, 0.05), 0.0f), 1);
  EXPECT_EQ(map.counts()[0], map.cell_count());
}

TEST(OccupancyMap, LogOddsAreClampedSoRepeatedHitsCanBeUndone) {
  OccupancyMap map = row_map();
  for (int k = 0; k < 20; ++k) map.integrate(one_ray(Vec3(0.05, 0.05, 0.05), 0.6f), 1);
  EXPECT_NEAR(map.log_odds(CellIndex(6, 0, 0)), std::log(0.97 / 0.03), 1e-5);
  EXPECT_NEAR(map.log_odds(CellIndex(2, 0, 0)), std::log(0.12 / 0.88), 1e-5);
  // Clamped at 3.48, a wall cell takes 9 misses to turn free: the door opened.
  int misses = 0;
  while (map.state(CellIndex(6, 0, 0)) == CellState::kOccupied) {
    map.integrate(one_ray(Vec3(0.05, 0.05, 0.05), 1.2f), 1);
    ++misses;
  }
  EXPECT_EQ(misses, static_cast<int>(std::ceil(std::log(0.97 / 0.03) / -std::log(0.4 / 0.6))));
}

TEST(OccupancyMap, UnknownCrossingsStopAtTheFirstOccupiedCell) {
  OccupancyMap map = row_map();
  // Cells 0-4 known free (their centres below x = 0.5).
  map.mark_free(Eigen::AlignedBox3d(Vec3(0, 0, 0), Vec3(0.49, 0.1, 0.1)),
                [](const Vec3&) { return true; });
  EXPECT_EQ(map.counts()[1], 5u);
  const Vec3 eye(0.05, 0.05, 0.05);
  // To x = 1.55: cells 0 to 15, of which 5 to 15 are unknown.
  EXPECT_EQ(map.unknown_crossings(eye, Vec3::UnitX(), 1.5), 11);
  // Past the grid's end the count stops at its last cell.
  EXPECT_EQ(map.unknown_crossings(eye, Vec3::UnitX(), 5.0), 15);
  // An occupied cell at 12 ends every ray there.
  map.integrate(one_ray(Vec3(0.45, 0.05, 0.05), 0.8f), 1);  // frees 4-11, hits 12
  EXPECT_EQ(map.state(CellIndex(12, 0, 0)), CellState::kOccupied);
  EXPECT_EQ(map.unknown_crossings(eye, Vec3::UnitX(), 5.0), 0);
  EXPECT_EQ(map.unknown_crossings(eye, -Vec3::UnitX(), 5.0), 0);  // cell 0 free, then outside
}

// The gain's bound counts the cells a ray crosses whatever their state: the unknown crossings of
// an unknown map, and never fewer than them on any map.
TEST(OccupancyMap, CellsCrossedAreTheUnknownCrossingsOfAnUnknownMapAndBoundThemOnAnyMap) {
  OccupancyMap row = row_map();
  const Vec3 eye(0.05, 0.05, 0.05);
  EXPECT_EQ(row.cells_crossed(eye, Vec3::UnitX(), 1.5), 16);  // to x = 1.55: cells 0 to 15
  EXPECT_EQ(row.cells_crossed(eye, Vec3::UnitX(), 5.0), 20);  // to the grid's end
  EXPECT_EQ(row.cells_crossed(eye, -Vec3::UnitX(), 5.0), 1);  // out through cell 0's face
  EXPECT_EQ(row.cells_crossed(Vec3(-0.5, 0.05, 0.05), Vec3::UnitX(), 5.0), 0);  // from outside
  row.mark_free(Eigen::AlignedBox3d(Vec3(0, 0, 0), Vec3(0.49, 0.1, 0.1)),
                [](const Vec3&) { return true; });
  EXPECT_EQ(row.cells_crossed(eye, Vec3::UnitX(), 1.5), 16);  // free cells are crossed too

  MapParams params;
  params.resolution = 0.1;
  params.margin = 0.0;
  const Eigen::AlignedBox3d bounds(Vec3(0, 0, 0), Vec3(1.6, 1.2, 0.8));
  OccupancyMap unknown(bounds, params);
  OccupancyMap mixed(bounds, params);
  Rng rng(3);
  for (int x = 0; x < mixed.dims().x(); ++x) {
    for (int y = 0; y < mixed.dims().y(); ++y) {
      for (int z = 0; z < mixed.dims().z(); ++z) {
        const Vec3 c = mixed.centre_of(CellIndex(x, y, z));
        const double u = rng.uniform(0, 1);
        const auto all = [](const Vec3&) { return true; };
        if (u < 0.5) mixed.mark_free(Eigen::AlignedBox3d(c, c), all);
        if (u > 0.97) mixed.mark_occupied(Eigen::AlignedBox3d(c, c), all);
      }
    }
  }
  int stopped_early = 0;
  for (int i = 0; i < 3000; ++i) {
    const Vec3 from(rng.uniform(0, 1.6), rng.uniform(0, 1.2), rng.uniform(0, 0.8));
    const Vec3 direction =
        Vec3(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)).normalized();
    const double range = rng.uniform(0.05, 2.5);
    const int crossed = mixed.cells_crossed(from, direction, range);
    ASSERT_EQ(crossed, unknown.unknown_crossings(from, direction, range)) << i;
    ASSERT_EQ(crossed, unknown.cells_crossed(from, direction, range)) << i;
    const int mixed_unknown = mixed.unknown_crossings(from, direction, range);
    ASSERT_LE(mixed_unknown, crossed) << i;
    // Both counts from one walk.
    const OccupancyMap::RayCells both = mixed.ray_cells(from, direction, range);
    ASSERT_EQ(both.unknown, mixed_unknown) << i;
    ASSERT_EQ(both.crossed, crossed) << i;
    stopped_early += mixed_unknown < crossed / 2;
  }
  EXPECT_GT(stopped_early, 1000);  // the bound is not the count itself
}

// Along a row of free, unknown and mixed stretches the gain counts exactly the unknown cells up to
// the first occupied one.
TEST(OccupancyMap, UnknownCrossingsCountTheUnknownCellsOfEveryStretch) {
  MapParams params;
  params.resolution = 0.1;
  params.margin = 0.0;
  OccupancyMap map(Eigen::AlignedBox3d(Vec3(0, 0, 0), Vec3(4.0, 0.8, 0.8)), params);
  ASSERT_EQ(map.dims(), CellIndex(40, 8, 8));
  const auto all = [](const Vec3&) { return true; };
  const auto cell_box = [&](int x, int y, int z) {
    const Vec3 c = map.centre_of(CellIndex(x, y, z));
    return Eigen::AlignedBox3d(c, c);
  };
  map.mark_free(Eigen::AlignedBox3d(Vec3(0.01, 0.01, 0.01), Vec3(0.79, 0.79, 0.79)), all);
  map.mark_free(cell_box(18, 5, 5), all);  // off the ray
  map.mark_free(cell_box(20, 0, 0), all);  // on it
  map.mark_occupied(cell_box(35, 0, 0), all);
  const Vec3 eye = map.centre_of(CellIndex(0, 0, 0));
  // Cells 0-7 free (0), 8-15 unknown (8), 16-23 unknown but 20 (7), 24-31 unknown (8), then up
  // to the occupied cell 35 (32, 33, 34).
  EXPECT_EQ(map.unknown_crossings(eye, Vec3::UnitX(), 5.0), 0 + 8 + 7 + 8 + 3);
  EXPECT_EQ(map.unknown_crossings(eye, Vec3::UnitX(), 1.0), 0 + 3);  // to x = 1.05: cells 8-10
}

// A spent map cleared is the map built anew: every cell unknown, every block's count restored (a
// block left counted free would be skipped by the safety check's walk).
TEST(OccupancyMap, AClearedMapIsTheMapBuiltAnew) {
  MapParams params;
  params.resolution = 0.1;
  params.margin = 0.0;
  const Eigen::AlignedBox3d bounds(Vec3(0, 0, 0), Vec3(2, 2, 2));
  OccupancyMap map(bounds, params);
  map.mark_free(bounds, [](const Vec3&) { return true; });
  map.mark_occupied(Eigen::AlignedBox3d(Vec3(1, 1, 1), Vec3(1.05, 1.05, 1.05)),
                    [](const Vec3&) { return true; });
  ASSERT_EQ(map.counts()[0], 0u);
  EXPECT_TRUE(map.same_grid(bounds, params));
  map.clear();
  EXPECT_EQ(map.counts()[0], map.cell_count());
  EXPECT_EQ(map.log_odds(CellIndex(10, 10, 10)), 0.0f);
  std::size_t visited = 0;
  map.for_each_non_free(bounds, [&](const Vec3& p, CellState state) {
    visited += map.contains(p) && state == CellState::kUnknown;
    return true;
  });
  EXPECT_EQ(visited, map.cell_count());
  // A scan afterwards gives what it gives a new map.
  OccupancyMap fresh(bounds, params);
  const auto ray = [](OccupancyMap& m) {
    sensor::DepthImage image;
    image.intrinsics = sensor::Intrinsics::from_horizontal_fov(8, 6, deg_to_rad(60), 0.1, 3.0);
    image.X_WC = look_at(Vec3(0.3, 1, 1), Vec3(2, 1, 1));
    image.depth.assign(image.intrinsics.pixel_count(), 1.2f);
    m.integrate(image, 1);
  };
  ray(map);
  ray(fresh);
  EXPECT_EQ(map.counts(), fresh.counts());
  // Another cell size, extent or sensor model is another grid.
  MapParams other = params;
  other.resolution = 0.05;
  EXPECT_FALSE(map.same_grid(bounds, other));
  other = params;
  other.p_hit = 0.8;
  EXPECT_FALSE(map.same_grid(bounds, other));
  EXPECT_FALSE(map.same_grid(Eigen::AlignedBox3d(Vec3(0, 0, 0), Vec3(3, 2, 2)), params));
}

TEST(OccupancyMap, NonFreeCellsOfABoxAreVisitedAndFreeBlocksSkipped) {
  MapParams params;
  params.resolution = 0.1;
  params.margin = 0.0;
  OccupancyMap map(Eigen::AlignedBox3d(Vec3(0, 0, 0), Vec3(2, 2, 2)), params);
  // Everything free but a 2 x 1 x 1 patch.
  map.mark_free(Eigen::AlignedBox3d(Vec3(0, 0, 0), Vec3(2, 2, 2)), [](const Vec3& p) {
    return !(p.x() > 1.0 && p.x() < 1.2 && p.y() < 0.1 && p.z() < 0.1);
  });
  std::vector<Vec3> seen;
  map.for_each_non_free(Eigen::AlignedBox3d(Vec3(0.01, 0.01, 0.01), Vec3(1.99, 0.5, 0.5)),
                        [&](const Vec3& centre, CellState state) {
                          EXPECT_EQ(state, CellState::kUnknown);
                          seen.push_back(centre);
                          return true;
                        });
  ASSERT_EQ(seen.size(), 2u);
  EXPECT_TRUE(seen[0].isApprox(Vec3(1.05, 0.05, 0.05)));
  EXPECT_TRUE(seen[1].isApprox(Vec3(1.15, 0.05, 0.05)));
  // A box reaching outside the grid visits the outside cells as unknown.
  int outside = 0;
  map.for_each_non_free(Eigen::AlignedBox3d(Vec3(-0.15, 0.55, 0.55), Vec3(0.05, 0.65, 0.65)),
                        [&](const Vec3& centre, CellState state) {
                          outside += centre.x() < 0 && state == CellState::kUnknown;
                          return true;
                        });
  EXPECT_EQ(outside, 2 * 2 * 2);
}

TEST(OccupancyMap, NonFreeCellsOfABoxAreEachCellOfItThatIsNotFree) {
  // A map of free, occupied and unknown patches over blocks whole and partial, and boxes inside,
  // across and outside the grid: the visits are, in some order, exactly the cells of the box
  // whose state() is not free (outside the grid: unknown), each once.
  MapParams params;
  params.resolution = 0.1;
  params.margin = 0.0;
  const Eigen::AlignedBox3d bounds(Vec3(0, 0, 0), Vec3(2.3, 1.7, 1.9));  // 23 x 17 x 19 cells
  OccupancyMap map(bounds, params);
  map.mark_free(Eigen::AlignedBox3d(Vec3(0, 0, 0), Vec3(1.6, 1.7, 1.9)),
                [](const Vec3& p) { return std::fmod(p.x() + 2 * p.y() + 3 * p.z(), 0.9) > 0.15; });
  map.mark_occupied(Eigen::AlignedBox3d(Vec3(0.4, 0.2, 0.3), Vec3(0.9, 0.6, 0.5)),
                    [](const Vec3& p) { return p.y() < 0.45; });
  Rng rng(11);
  for (int trial = 0; trial < 200; ++trial) {
    Vec3 a, b;
    for (int k = 0; k < 3; ++k) {
      a[k] = rng.uniform(-0.4, 2.5);
      b[k] = a[k] + rng.uniform(0.0, 0.9);
    }
    const Eigen::AlignedBox3d box(a, b);
    std::multiset<std::array<long, 4>> seen, expected;
    const auto key = [](const Vec3& centre, CellState state) {
      return std::array<long, 4>{std::lround(centre.x() * 20), std::lround(centre.y() * 20),
                                 std::lround(centre.z() * 20), static_cast<long>(state)};
    };
    map.for_each_non_free(box, [&](const Vec3& centre, CellState state) {
      seen.insert(key(centre, state));
      return true;
    });
    const CellIndex lo = map.cell_of(box.min()), hi = map.cell_of(box.max());
    for (int z = lo.z(); z <= hi.z(); ++z) {
      for (int y = lo.y(); y <= hi.y(); ++y) {
        for (int x = lo.x(); x <= hi.x(); ++x) {
          const CellIndex c(x, y, z);
          const CellState state = map.state(c);
          if (state != CellState::kFree) expected.insert(key(map.centre_of(c), state));
        }
      }
    }
    ASSERT_EQ(seen, expected) << "box " << a.transpose() << " to " << b.transpose();
  }
}

struct TunnelScan {
  world::Scene scene;
  sensor::Scan scan;
};

TunnelScan tunnel_scan(const std::string& noise = "none", std::uint64_t seed = 1) {
  TunnelScan t;
  t.scene = world::load_scene(test::source_path("scenes/lab_c.yaml"));  // 1.2 x 1.0 x 4 m
  const sensor::RayCaster caster(t.scene.mesh);
  t.scan = caster.render(sensor::Intrinsics::structure_sensor(),
                         look_at(Vec3(0.5, 0.1, 0.45), Vec3(3.0, -0.1, 0.55)), 1);
  sensor::make_noise_model(noise)->apply(t.scan, seed);
  return t;
}

// The camera looks down lab_c: the space in front of the walls is free, the walls are occupied,
// what lies behind them (and behind the camera) is unknown. lab_c's walls lie on cell
// boundaries, so a wall's hits fill the cell on either side of its plane. The wall points are
// within 2 m, where the rays of every second pixel meet even the side walls less than a cell
// apart (farther, at under 15 degrees of incidence, they land more than a cell apart).
TEST(OccupancyMap, ABoxTunnelScanIsFreeInsideOccupiedAtTheWallsUnknownBehind) {
  const TunnelScan t = tunnel_scan();
  OccupancyMap map(t.scene.mesh.bounds());
  map.integrate(t.scan.image, 2);
  const Vec3 eye = t.scan.image.X_WC.translation();
  const double half = 0.5 * map.resolution();
  int wall_points = 0, occupied = 0;
  for (double x = 1.8; x <= 2.45; x += 0.1) {
    // On each wall's plane, with the wall's inward normal.
    const std::pair<Vec3, Vec3> walls[] = {{Vec3(x, 0.6, 0.5), -Vec3::UnitY()},
                                           {Vec3(x, -0.6, 0.5), Vec3::UnitY()},
                                           {Vec3(x, 0.0, 0.0), Vec3::UnitZ()},
                                           {Vec3(x, 0.0, 1.0), -Vec3::UnitZ()}};
    for (const auto& [p, inward] : walls) {
      ++wall_points;
      const bool hit = map.state_at(p + half * inward) == CellState::kOccupied ||
                       map.state_at(p - half * inward) == CellState::kOccupied;
      occupied += hit;
      // Half way from the camera to the wall the rays crossed free space.
      EXPECT_EQ(map.state_at(0.5 * (eye + p)), CellState::kFree) << p.transpose();
      // Beyond the wall nothing is known.
      EXPECT_EQ(map.state_at(p - 0.1 * inward), CellState::kUnknown) << p.transpose();
    }
  }
  EXPECT_EQ(occupied, wall_points);
  EXPECT_EQ(map.state_at(Vec3(0.2, 0.1, 0.45)), CellState::kUnknown);  // behind the camera
  // The middle of the view sees the open end beyond the far range: no reading, no free space.
  EXPECT_EQ(map.state_at(Vec3(2.0, 0.0, 0.5)), CellState::kUnknown);
}

TEST(OccupancyMap, TheMapIsTheSameForAnyThreadCount) {
  const TunnelScan t = tunnel_scan("structured_light", 4);
  OccupancyMap one(t.scene.mesh.bounds());
  OccupancyMap two(t.scene.mesh.bounds());
  one.integrate(t.scan.image, 1);
  two.integrate(t.scan.image, 2);
  ASSERT_EQ(one.cell_count(), two.cell_count());
  std::size_t differ = 0;
  for (int z = 0; z < one.dims().z(); ++z) {
    for (int y = 0; y < one.dims().y(); ++y) {
      for (int x = 0; x < one.dims().x(); ++x) {
        const CellIndex c(x, y, z);
        differ += one.state(c) != two.state(c) || one.log_odds(c) != two.log_odds(c);
      }
    }
  }
  EXPECT_EQ(differ, 0u);
  EXPECT_EQ(one.ply(true), two.ply(true));
}

// The map is block-sparse (8^3 cells a block): a scan's result does not depend on where the
// grid's blocks fall or how far the grid reaches. A grid grown by 3 cells below (so that every
// block boundary moves) and by 50 m along the tunnel holds, cell for cell, what the scene's own
// grid holds, and the rays of the gain count the same unknown cells in every direction, with
// memory for the blocks the scan touched only.
// A map assigned another (a trial starting from a shared start scan) is that map cell for cell,
// whatever it held, and a clone is too; maps of different grids refuse.
TEST(OccupancyMap, AnAssignedMapIsTheOtherCellForCell) {
  const TunnelScan t = tunnel_scan("structured_light", 4);
  const Eigen::AlignedBox3d bounds = t.scene.mesh.bounds();
  OccupancyMap source(bounds), target(bounds);
  source.integrate(t.scan.image, 2);
  target.mark_free(Eigen::AlignedBox3d(bounds.min(), bounds.min() + Vec3::Constant(0.3)),
                   [](const Vec3&) { return true; });
  ASSERT_GT(target.counts()[1], 0u);
  target.assign(source);
  const std::unique_ptr<OccupancyMap> clone = source.clone();
  EXPECT_EQ(target.counts(), source.counts());
  EXPECT_EQ(clone->counts(), source.counts());
  EXPECT_EQ(target.block_count(), source.block_count());
  EXPECT_EQ(target.ply(true), source.ply(true));
  EXPECT_EQ(clone->ply(true), source.ply(true));
  std::size_t differ = 0;
  for (int z = 0; z < source.dims().z(); ++z) {
    for (int y = 0; y < source.dims().y(); ++y) {
      for (int x = 0; x < source.dims().x(); ++x) {
        const CellIndex c(x, y, z);
        differ += target.state(c) != source.state(c) || target.log_odds(c) != source.log_odds(c) ||
                  clone->log_odds(c) != source.log_odds(c);
      }
    }
  }
  EXPECT_EQ(differ, 0u);
  // Both go on alike: the next scan lands the same in each.
  source.integrate(t.scan.image, 1);
  target.integrate(t.scan.image, 2);
  EXPECT_EQ(target.ply(true), source.ply(true));
  OccupancyMap other(Eigen::AlignedBox3d(bounds.min(), bounds.max() + Vec3(1.0, 0.0, 0.0)));
  EXPECT_THROW(other.assign(source), std::invalid_argument);
}

TEST(OccupancyMap, TheSameScanGivesTheSameCellsWhereverTheBlocksFallAndHoweverFarTheGridReaches) {
  const TunnelScan t = tunnel_scan("structured_light", 4);
  const Eigen::AlignedBox3d bounds = t.scene.mesh.bounds();
  OccupancyMap near(bounds);
  const double cell = near.resolution();
  OccupancyMap far(Eigen::AlignedBox3d(bounds.min() - Vec3::Constant(3 * cell),
                                       bounds.max() + Vec3(50.0, 0.0, 0.0)));
  EXPECT_EQ(near.block_count(), 0u);
  near.integrate(t.scan.image, 2);
  far.integrate(t.scan.image, 1);
  EXPECT_EQ(near.counts()[1], far.counts()[1]);
  EXPECT_EQ(near.counts()[2], far.counts()[2]);
  ASSERT_GT(near.counts()[2], 1000u);
  std::size_t differ = 0;
  for (int z = 0; z < near.dims().z(); ++z) {
    for (int y = 0; y < near.dims().y(); ++y) {
      for (int x = 0; x < near.dims().x(); ++x) {
        const CellIndex c(x, y, z);
        const CellIndex f = far.cell_of(near.centre_of(c));
        differ += near.state(c) != far.state(f) || near.log_odds(c) != far.log_odds(f);
      }
    }
  }
  EXPECT_EQ(differ, 0u);
  const Vec3 eye = t.scan.image.X_WC.translation();
  Rng rng(9);
  int rays = 0, rays_through_unknown = 0;
  for (int i = 0; i < 2000; ++i) {
    const Vec3 direction =
        Vec3(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)).normalized();
    const double range = rng.uniform(0.2, 3.5);
    // Only rays that end inside the smaller grid: the larger one continues the others.
    if (!near.contains(eye + range * direction)) continue;
    ++rays;
    const int n = near.unknown_crossings(eye, direction, range);
    EXPECT_EQ(n, far.unknown_crossings(eye, direction, range)) << direction.transpose();
    rays_through_unknown += n > 0;
  }
  EXPECT_GT(rays, 500);
  EXPECT_GT(rays_through_unknown, rays / 10);  // behind the camera and beyond the walls
  // The far grid spans 13 times the cells, in less than a byte a cell (a dense grid takes 7): the
  // same scan touches about as many blocks (more where the shifted boundaries cut its surfaces).
  EXPECT_GT(far.cell_count(), 13 * near.cell_count());
  EXPECT_LT(far.bytes(), far.cell_count());
  EXPECT_LT(far.bytes(), 2 * near.bytes());
  EXPECT_LT(far.block_count(), near.block_count() + near.block_count() / 2);
  // Cleared, no block is in use and every cell is unknown; the blocks wait for reuse.
  const std::size_t bytes = far.bytes();
  far.clear();
  EXPECT_EQ(far.block_count(), 0u);
  EXPECT_EQ(far.counts()[0], far.cell_count());
  EXPECT_EQ(far.bytes(), bytes);
  far.integrate(t.scan.image, 2);
  EXPECT_EQ(far.counts()[2], near.counts()[2]);
  EXPECT_EQ(far.bytes(), bytes);
}

// Structured-light noise (axial noise, grazing and rust dropout, quantisation) neither erases a
// wall the map knows nor punches holes in one it sees for the first time.
TEST(OccupancyMap, ANoisyScanNeitherErasesNorPunchesAWall) {
  const TunnelScan ideal = tunnel_scan();
  OccupancyMap map(ideal.scene.mesh.bounds());
  for (int k = 0; k < 3; ++k) map.integrate(ideal.scan.image, 2);
  std::vector<CellIndex> wall;
  for (int z = 0; z < map.dims().z(); ++z) {
    for (int y = 0; y < map.dims().y(); ++y) {
      for (int x = 0; x < map.dims().x(); ++x) {
        if (map.state(CellIndex(x, y, z)) == CellState::kOccupied) wall.emplace_back(x, y, z);
      }
    }
  }
  ASSERT_GT(wall.size(), 1000u);
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    map.integrate(tunnel_scan("structured_light", seed).scan.image, 2);
  }
  std::size_t erased = 0;
  for (const CellIndex& c : wall) erased += map.state(c) != CellState::kOccupied;
  EXPECT_EQ(erased, 0u);

  // From scratch, one noisy scan: noise moves a wall's hits by a cell or so, but leaves no hole,
  // a free wall cell with no occupied cell within two cells of it.
  OccupancyMap fresh(ideal.scene.mesh.bounds());
  fresh.integrate(tunnel_scan("structured_light", 7).scan.image, 2);
  std::size_t holes = 0, seen = 0;
  for (const CellIndex& c : wall) {
    seen += fresh.state(c) == CellState::kOccupied;
    if (fresh.state(c) != CellState::kFree) continue;
    bool near_occupied = false;
    for (int dz = -2; dz <= 2 && !near_occupied; ++dz) {
      for (int dy = -2; dy <= 2 && !near_occupied; ++dy) {
        for (int dx = -2; dx <= 2 && !near_occupied; ++dx) {
          near_occupied = fresh.state(c + CellIndex(dx, dy, dz)) == CellState::kOccupied;
        }
      }
    }
    holes += !near_occupied;
  }
  EXPECT_LT(holes, wall.size() / 200) << holes << " of " << wall.size();
  EXPECT_GT(seen, wall.size() / 2);
}

TEST(OccupancyMap, PlyHoldsTheOccupiedCellsAndTheFrontier) {
  OccupancyMap map = row_map();
  map.integrate(one_ray(Vec3(0.05, 0.05, 0.05), 0.6f), 1);
  const std::string occupied = map.ply(false);
  const std::string header_end = "end_header\n";
  const std::size_t body = occupied.find(header_end) + header_end.size();
  EXPECT_EQ(occupied.rfind("ply\nformat binary_little_endian 1.0\n", 0), 0u);
  EXPECT_NE(occupied.find("element vertex 1\n"), std::string::npos);
  ASSERT_EQ(occupied.size() - body, 15u);  // x, y, z floats and r, g, b bytes
  float x = 0;
  std::memcpy(&x, occupied.data() + body, 4);
  EXPECT_FLOAT_EQ(x, 0.65f);
  // No unknown cell touches a free one but cell 6 (occupied) blocks it: the frontier is empty
  // on this row, since the only free cells' neighbours are free, occupied or outside.
  EXPECT_NE(map.ply(true).find("element vertex 1\n"), std::string::npos);
  map.mark_free(Eigen::AlignedBox3d(Vec3(1.0, 0, 0), Vec3(1.09, 0.1, 0.1)),
                [](const Vec3&) { return true; });  // cell 10 free: 9 and 11 are frontier
  EXPECT_NE(map.ply(true).find("element vertex 3\n"), std::string::npos);
}

// The PLY of a real scan holds exactly its occupied cells and its frontier (unknown beside free),
// in the grid's z, y, x order: the map looks only at its blocks and their neighbours, and the
// whole grid walked cell by cell gives the same bytes.
TEST(OccupancyMap, APlyOfAScanIsTheWholeGridsWalkedCellByCell) {
  const TunnelScan t = tunnel_scan("structured_light", 4);
  OccupancyMap map(t.scene.mesh.bounds());
  map.integrate(t.scan.image, 2);
  std::string expected;
  std::size_t vertices = 0;
  for (int z = 0; z < map.dims().z(); ++z) {
    for (int y = 0; y < map.dims().y(); ++y) {
      for (int x = 0; x < map.dims().x(); ++x) {
        const CellIndex c(x, y, z);
        const CellState s = map.state(c);
        bool frontier = false;
        for (int k = 0; k < 3 && s == CellState::kUnknown; ++k) {
          for (const int d : {-1, 1}) {
            CellIndex n = c;
            n[k] += d;
            frontier = frontier || map.state(n) == CellState::kFree;
          }
        }
        if (s != CellState::kOccupied && !frontier) continue;
        const Vec3 p = map.centre_of(c);
        const float xyz[3] = {static_cast<float>(p.x()), static_cast<float>(p.y()),
                              static_cast<float>(p.z())};
        expected.append(reinterpret_cast<const char*>(xyz), sizeof xyz);
        const char grey[3] = {static_cast<char>(160), static_cast<char>(160),
                              static_cast<char>(160)};
        const char orange[3] = {static_cast<char>(255), static_cast<char>(140), 0};
        expected.append(s == CellState::kOccupied ? grey : orange, 3);
        ++vertices;
      }
    }
  }
  ASSERT_GT(vertices, 1000u);
  const std::string ply = map.ply(true);
  const std::string header_end = "end_header\n";
  const std::size_t body = ply.find(header_end) + header_end.size();
  EXPECT_NE(ply.find("element vertex " + std::to_string(vertices) + "\n"), std::string::npos);
  EXPECT_TRUE(ply.compare(body, std::string::npos, expected) == 0);
}

TEST(OccupancyMap, ParamsAreReadStrictly) {
  const MapParams p =
      read_map_params(ConfigNode::parse_string("resolution: 0.05\nray_stride: 3\n", "map.yaml"));
  EXPECT_EQ(p.resolution, 0.05);
  EXPECT_EQ(p.ray_stride, 3);
  EXPECT_EQ(p.p_hit, 0.7);
  EXPECT_EQ(
      test::error_of([] { read_map_params(ConfigNode::parse_string("p_hit: 0.4\n", "map.yaml")); }),
      "map.yaml:1:8: key 'p_hit': expected a probability above 0.5 (a hit is evidence of "
      "occupancy), got 0.4");
  // A rule across fields fails at the key it names, or at the map when that key is absent.
  EXPECT_EQ(
      test::error_of([] { read_map_params(ConfigNode::parse_string("p_min: 0.6\n", "map.yaml")); }),
      "map.yaml:1:1: 'p_occupied' at its default: expected a threshold between p_min and "
      "p_max");
  EXPECT_NE(test::error_of([] {
              read_map_params(ConfigNode::parse_string("cells: 3\n", "map.yaml"));
            }).find("cells"),
            std::string::npos);
  // The same rules hold for params built in code.
  EXPECT_EQ(MapParams{}.check(), "");
  MapParams bad;
  bad.p_max = 0.4;
  EXPECT_EQ(bad.check(), "p_occupied: expected a threshold between p_min and p_max, got otherwise");
  bad = MapParams{};
  bad.ray_stride = 65;
  EXPECT_EQ(bad.check(), "ray_stride: expected a number from 1 to 64 in pixels, got 65");
  bad.resolution = 0.0;
  EXPECT_THROW(OccupancyMap(Eigen::AlignedBox3d(Vec3::Zero(), Vec3::Ones()), bad),
               std::invalid_argument);
}

}  // namespace
}  // namespace sfnn::mapping
