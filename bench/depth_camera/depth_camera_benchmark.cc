// A 640x480 depth image of tunnel_a and girder_b through the project's camera, beside a raw
// Embree rtcIntersect16 loop and Bullet's btCollisionWorld::rayTest over the same mesh and the
// same rays, in one run. items_per_second is rays per second.
//
//   build/bin/bench/depth_camera --benchmark_min_time=1

#include <benchmark/benchmark.h>
#include <btBulletCollisionCommon.h>

#include <map>
#include <memory>
#include <string>

#include "common/raw_embree.h"
#include "sensor/ray_caster.h"
#include "world/scene.h"

namespace {

using sfnn::Pose;
using sfnn::Vec3;
using sfnn::sensor::Intrinsics;

struct Fixture {
  sfnn::world::Scene scene;
  Pose X_WC;
};

const Fixture& fixture(const std::string& name) {
  static std::map<std::string, std::unique_ptr<Fixture>> cache;
  auto& entry = cache[name];
  if (!entry) {
    entry = std::make_unique<Fixture>();
    entry->scene =
        sfnn::world::load_scene(std::string(SFNN_SOURCE_DIR) + "/scenes/" + name + ".yaml");
    entry->X_WC = sfnn::look_at(entry->scene.default_view.eye, entry->scene.default_view.target);
  }
  return *entry;
}

const char* scene_name(int index) { return index == 0 ? "tunnel_a" : "girder_b"; }

void set_rays(benchmark::State& state, const Intrinsics& k) {
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) *
                          static_cast<std::int64_t>(k.pixel_count()));
}

// The project's camera: RayCaster::render into a reused Scan (depth, labels, incidence, material).
void BM_ProjectCamera(benchmark::State& state) {
  const Fixture& f = fixture(scene_name(static_cast<int>(state.range(0))));
  const int threads = static_cast<int>(state.range(1));
  const sfnn::sensor::RayCaster caster(f.scene.mesh);
  const Intrinsics k = Intrinsics::structure_sensor();
  sfnn::sensor::Scan scan;  // reused, as in a camera loop
  for (auto _ : state) {
    caster.render(k, f.X_WC, scan, threads);
    benchmark::DoNotOptimize(scan.image.depth.data());
  }
  set_rays(state, k);
  state.SetLabel(std::string(scene_name(static_cast<int>(state.range(0)))) + ", " +
                 std::to_string(f.scene.mesh.triangle_count()) + " triangles");
}

// Raw Embree: the same rays in 4x4 tiles of rtcIntersect16, keeping only tfar (bench/common).
void BM_RawEmbreeIntersect16(benchmark::State& state) {
  const Fixture& f = fixture(scene_name(static_cast<int>(state.range(0))));
  const int threads = static_cast<int>(state.range(1));
  const sfnn::bench::RawEmbreeDepth raw(f.scene.mesh);
  const Intrinsics k = Intrinsics::structure_sensor();
  std::vector<float> depth;
  for (auto _ : state) {
    raw.render(k, f.X_WC, depth, threads);
    benchmark::DoNotOptimize(depth.data());
  }
  set_rays(state, k);
}

// Bullet: the same mesh as a btBvhTriangleMeshShape in a btCollisionWorld, one rayTest per pixel
// (Bullet has no batched ray test).
void BM_BulletRayTest(benchmark::State& state) {
  const Fixture& f = fixture(scene_name(static_cast<int>(state.range(0))));
  const auto& mesh = f.scene.mesh;
  btTriangleMesh triangles;
  for (const auto& tri : mesh.triangles) {
    const auto& a = mesh.vertices[tri[0]];
    const auto& b = mesh.vertices[tri[1]];
    const auto& c = mesh.vertices[tri[2]];
    triangles.addTriangle(btVector3(a.x(), a.y(), a.z()), btVector3(b.x(), b.y(), b.z()),
                          btVector3(c.x(), c.y(), c.z()), false);
  }
  btBvhTriangleMeshShape shape(&triangles, true);
  btCollisionObject object;
  object.setCollisionShape(&shape);
  btDefaultCollisionConfiguration configuration;
  btCollisionDispatcher dispatcher(&configuration);
  btDbvtBroadphase broadphase;
  btCollisionWorld world(&dispatcher, &broadphase, &configuration);
  world.addCollisionObject(&object);
  world.updateAabbs();

  const Intrinsics k = Intrinsics::structure_sensor();
  const Vec3 o = f.X_WC.translation();
  const btVector3 from(o.x(), o.y(), o.z());
  std::vector<float> depth(k.pixel_count());
  constexpr double kReach = 100.0;  // m; rays are depth-scaled, so t * kReach is the depth
  for (auto _ : state) {
    for (int v = 0; v < k.height; ++v) {
      for (int u = 0; u < k.width; ++u) {
        const Vec3 end = o + kReach * (f.X_WC.rotation() * k.ray(u, v));
        const btVector3 to(end.x(), end.y(), end.z());
        btCollisionWorld::ClosestRayResultCallback hit(from, to);
        world.rayTest(from, to, hit);
        depth[static_cast<std::size_t>(v) * k.width + u] =
            hit.hasHit() ? static_cast<float>(hit.m_closestHitFraction * kReach) : 0.0f;
      }
    }
    benchmark::DoNotOptimize(depth.data());
  }
  set_rays(state, k);
  world.removeCollisionObject(&object);
}

}  // namespace

BENCHMARK(BM_ProjectCamera)
    ->ArgsProduct({{0, 1}, {1, 2}})
    ->ArgNames({"scene", "threads"})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(BM_RawEmbreeIntersect16)
    ->ArgsProduct({{0, 1}, {1, 2}})
    ->ArgNames({"scene", "threads"})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(BM_BulletRayTest)
    ->ArgsProduct({{0, 1}})
    ->ArgNames({"scene"})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

BENCHMARK_MAIN();
