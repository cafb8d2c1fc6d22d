#include "sensor/ray_caster.h"

#include <embree3/rtcore.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <string>

#include "core/threads.h"

namespace sfnn::sensor {
namespace {

constexpr int kTile = 4;  // 4x4 pixels = one 16-ray packet

[[noreturn]] void embree_failed(RTCDevice device, const char* what) {
  const RTCError code = device ? rtcGetDeviceError(device) : RTC_ERROR_UNKNOWN;
  throw std::runtime_error(std::string("Embree: ") + what + " failed (error " +
                           std::to_string(static_cast<int>(code)) + ")");
}

void on_embree_error(void* /*user*/, RTCError code, const char* message) {
  // Errors are also checked where they matter; this makes the reason visible.
  std::fprintf(stderr, "Embree error %d: %s\n", static_cast<int>(code), message ? message : "");
}

}  // namespace

struct RayCaster::Impl {
  RTCDevice device = nullptr;
  RTCScene scene = nullptr;
  std::vector<std::uint16_t> triangle_part;
  std::vector<std::uint8_t> triangle_material;

  ~Impl() {
    if (scene) rtcReleaseScene(scene);
    if (device) rtcReleaseDevice(device);
  }
};

RayCaster::RayCaster(const world::TriangleMesh& mesh) : impl_(std::make_unique<Impl>()) {
  if (mesh.triangles.empty()) throw std::invalid_argument("RayCaster: mesh has no triangles");
  impl_->device = rtcNewDevice(nullptr);
  if (!impl_->device) embree_failed(nullptr, "rtcNewDevice");
  rtcSetDeviceErrorFunction(impl_->device, on_embree_error, nullptr);

  impl_->scene = rtcNewScene(impl_->device);
  // Robust traversal keeps rays from slipping through edges shared by neighbouring triangles.
  rtcSetSceneFlags(impl_->scene, RTC_SCENE_FLAG_ROBUST);
  rtcSetSceneBuildQuality(impl_->scene, RTC_BUILD_QUALITY_HIGH);

  RTCGeometry geometry = rtcNewGeometry(impl_->device, RTC_GEOMETRY_TYPE_TRIANGLE);
  auto* vertices = static_cast<float*>(rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_VERTEX, 0,
                                                               RTC_FORMAT_FLOAT3, 3 * sizeof(float),
                                                               mesh.vertices.size()));
  auto* indices = static_cast<unsigned*>(
      rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                              3 * sizeof(unsigned), mesh.triangles.size()));
  if (!vertices || !indices) embree_failed(impl_->device, "rtcSetNewGeometryBuffer");
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    for (int c = 0; c < 3; ++c) vertices[3 * i + c] = mesh.vertices[i][c];
  }
  for (std::size_t i = 0; i < mesh.triangles.size(); ++i) {
    for (int c = 0; c < 3; ++c) indices[3 * i + c] = mesh.triangles[i][c];
  }
  rtcCommitGeometry(geometry);
  rtcAttachGeometry(impl_->scene, geometry);
  rtcReleaseGeometry(geometry);
  rtcCommitScene(impl_->scene);
  if (rtcGetDeviceError(impl_->device) != RTC_ERROR_NONE) {
    embree_failed(impl_->device, "rtcCommitScene");
  }

  impl_->triangle_part = mesh.triangle_part;
  impl_->triangle_material.reserve(mesh.triangle_material.size() + 1);
  for (const auto m : mesh.triangle_material) {
    impl_->triangle_material.push_back(static_cast<std::uint8_t>(m));
  }
  // One entry past the last triangle for rays that hit nothing.
  impl_->triangle_part.push_back(world::kNoPart);
  impl_->triangle_material.push_back(0);
}

RayCaster::~RayCaster() = default;
RayCaster::RayCaster(RayCaster&&) noexcept = default;
RayCaster& RayCaster::operator=(RayCaster&&) noexcept = default;

std::size_t RayCaster::triangle_count() const { return impl_->triangle_part.size() - 1; }

Scan RayCaster::render(const Intrinsics& k, const Pose& X_WC, int threads) const {
  Scan scan;
  render(k, X_WC, scan, threads);
  return scan;
}

// Kept whole (the one function here over 60 lines): per 4x4 tile it fills one packet on the
// stack, intersects it and copies the lanes out, and those three loops read best side by side,
// as the SIMD layout they share. bench/depth_camera holds it to raw rtcIntersect16's speed.
void RayCaster::render(const Intrinsics& k, const Pose& X_WC, Scan& scan, int threads) const {
  scan.image.intrinsics = k;
  scan.image.X_WC = X_WC;
  // Every pixel is written below, so the buffers are only resized, never cleared.
  const std::size_t n = k.pixel_count();
  scan.image.depth.resize(n);
  scan.labels.resize(n);
  scan.incidence_cos.resize(n);
  scan.material.resize(n);

  const int tiles_x = (k.width + kTile - 1) / kTile;
  const int tiles_y = (k.height + kTile - 1) / kTile;
  const int tiles = tiles_x * tiles_y;
  const Eigen::Matrix3f R = X_WC.rotation().cast<float>();
  const Eigen::Vector3f origin = X_WC.translation().cast<float>();
  const float ox = origin.x(), oy = origin.y(), oz = origin.z();
  const float min_range = static_cast<float>(k.min_range);
  const float max_range = static_cast<float>(k.max_range);
  const int thread_count = thread_team(threads);
  // Camera-frame ray (x[u], y[v], 1) of every pixel, from per-column and per-row tables.
  std::vector<float> ray_x(static_cast<std::size_t>(tiles_x) * kTile),
      ray_y(static_cast<std::size_t>(tiles_y) * kTile);
  for (std::size_t u = 0; u < ray_x.size(); ++u) ray_x[u] = static_cast<float>((u - k.cx) / k.fx);
  for (std::size_t v = 0; v < ray_y.size(); ++v) ray_y[v] = static_cast<float>((v - k.cy) / k.fy);
  float* const depth_out = scan.image.depth.data();
  std::uint16_t* const label_out = scan.labels.data();
  float* const cos_out = scan.incidence_cos.data();
  std::uint8_t* const material_out = scan.material.data();
  const std::uint16_t* const triangle_part = impl_->triangle_part.data();
  const std::uint8_t* const triangle_material = impl_->triangle_material.data();
  const auto miss_entry = static_cast<unsigned>(impl_->triangle_part.size() - 1);

// Chunks of whole tile rows, so threads never write to the same cache line.
#pragma omp parallel for schedule(dynamic, tiles_x) num_threads(thread_count)
  for (int tile = 0; tile < tiles; ++tile) {
    const int u0 = (tile % tiles_x) * kTile;
    const int v0 = (tile / tiles_x) * kTile;
    RTCRayHit16 packet;
    alignas(64) int valid[16];
#pragma omp simd
    for (int i = 0; i < 16; ++i) {
      const int u = u0 + i % kTile, v = v0 + i / kTile;
      valid[i] = -static_cast<int>((u < k.width) & (v < k.height));
      // Unnormalised direction with camera-frame z = 1, so Embree's t is the depth itself.
      const float x = ray_x[u], y = ray_y[v];
      packet.ray.org_x[i] = ox;
      packet.ray.org_y[i] = oy;
      packet.ray.org_z[i] = oz;
      packet.ray.dir_x[i] = R(0, 0) * x + R(0, 1) * y + R(0, 2);
      packet.ray.dir_y[i] = R(1, 0) * x + R(1, 1) * y + R(1, 2);
      packet.ray.dir_z[i] = R(2, 0) * x + R(2, 1) * y + R(2, 2);
      // Nothing beyond the camera's range is measured, so Embree need not look there.
      packet.ray.tnear[i] = 0.0f;
      packet.ray.tfar[i] = max_range;
      packet.ray.time[i] = 0.0f;
      packet.ray.mask[i] = 0xFFFFFFFFu;
      packet.ray.id[i] = static_cast<unsigned>(i);
      packet.ray.flags[i] = 0;
      packet.hit.geomID[i] = RTC_INVALID_GEOMETRY_ID;
      packet.hit.Ng_x[i] = packet.hit.Ng_y[i] = packet.hit.Ng_z[i] = 0.0f;
    }
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
    rtcIntersect16(valid, impl_->scene, &context, &packet);
    // Lane results first, in branch-free loops over the packet's SoA arrays (so they vectorise),
    // then four rows of four pixels each into the images.
    alignas(64) float depth16[16];
    alignas(64) float cos16[16];
    std::uint16_t label16[16];
    std::uint8_t material16[16];
#pragma omp simd
    for (int i = 0; i < 16; ++i) {
      // Selects by arithmetic, not branches, so the loop vectorises. A missed ray (nothing
      // within the range) has depth 0.
      const float in_range = static_cast<float>(packet.hit.geomID[i] != RTC_INVALID_GEOMETRY_ID) *
                             static_cast<float>(packet.ray.tfar[i] >= min_range);
      depth16[i] = packet.ray.tfar[i] * in_range;
      const float nx = packet.hit.Ng_x[i], ny = packet.hit.Ng_y[i], nz = packet.hit.Ng_z[i];
      const float dx = packet.ray.dir_x[i], dy = packet.ray.dir_y[i], dz = packet.ray.dir_z[i];
      const float dot = std::abs(nx * dx + ny * dy + nz * dz);
      // x / 0 = NaN for a miss survives min(x, 1), which returns its first argument on NaN.
      cos16[i] = std::min(
          dot / std::sqrt((nx * nx + ny * ny + nz * nz) * (dx * dx + dy * dy + dz * dz)), 1.0f);
    }
    // A missed lane reads the entry past the last triangle: no part, no material. (Its depth is
    // already 0, and its cosine 0 / 0 = NaN, from the zeroed normal.)
    for (int i = 0; i < 16; ++i) {
      const unsigned triangle =
          packet.hit.geomID[i] == RTC_INVALID_GEOMETRY_ID ? miss_entry : packet.hit.primID[i];
      label16[i] = triangle_part[triangle];
      material16[i] = triangle_material[triangle];
    }
    const int columns = std::min(kTile, k.width - u0);
    const int rows = std::min(kTile, k.height - v0);
    for (int r = 0; r < rows; ++r) {
      const std::size_t pixel = static_cast<std::size_t>(v0 + r) * k.width + u0;
      const int lane = r * kTile;
      if (columns == kTile) {
        // Fixed-size copies become single moves; a loop here would become memmove calls.
        std::memcpy(depth_out + pixel, depth16 + lane, kTile * sizeof(float));
        std::memcpy(cos_out + pixel, cos16 + lane, kTile * sizeof(float));
        std::memcpy(label_out + pixel, label16 + lane, kTile * sizeof(std::uint16_t));
        std::memcpy(material_out + pixel, material16 + lane, kTile * sizeof(std::uint8_t));
        continue;
      }
      for (int c = 0; c < columns; ++c) {
        depth_out[pixel + c] = depth16[lane + c];
        cos_out[pixel + c] = cos16[lane + c];
        label_out[pixel + c] = label16[lane + c];
        material_out[pixel + c] = material16[lane + c];
      }
    }
  }
}

std::optional<RayHit> RayCaster::cast(const Vec3& origin, const Vec3& direction,
                                      double max_distance) const {
  const Vec3 unit = direction.normalized();
  RTCRayHit rh;
  rh.ray.org_x = static_cast<float>(origin.x());
  rh.ray.org_y = static_cast<float>(origin.y());
  rh.ray.org_z = static_cast<float>(origin.z());
  rh.ray.dir_x = static_cast<float>(unit.x());
  rh.ray.dir_y = static_cast<float>(unit.y());
  rh.ray.dir_z = static_cast<float>(unit.z());
  rh.ray.tnear = 0.0f;
  rh.ray.tfar = static_cast<float>(std::min(max_distance, 1e30));
  rh.ray.time = 0.0f;
  rh.ray.mask = 0xFFFFFFFFu;
  rh.ray.id = 0;
  rh.ray.flags = 0;
  rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  rtcIntersect1(impl_->scene, &context, &rh);
  if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return std::nullopt;
  RayHit hit;
  hit.distance = rh.ray.tfar;
  hit.triangle = rh.hit.primID;
  Vec3 n(rh.hit.Ng_x, rh.hit.Ng_y, rh.hit.Ng_z);
  n.normalize();
  hit.normal = n.dot(unit) > 0 ? Vec3(-n) : n;
  return hit;
}

std::string embree_version() { return RTC_VERSION_STRING; }

}  // namespace sfnn::sensor
