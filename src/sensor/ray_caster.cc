#include "sensor/ray_caster.h"

#include <embree3/rtcore.h>
#include <omp.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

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
  auto* vertices = static_cast<float*>(rtcSetNewGeometryBuffer(
      geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float),
      mesh.vertices.size()));
  auto* indices = static_cast<unsigned*>(rtcSetNewGeometryBuffer(
      geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned),
      mesh.triangles.size()));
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
  impl_->triangle_material.reserve(mesh.triangle_material.size());
  for (const auto m : mesh.triangle_material) {
    impl_->triangle_material.push_back(static_cast<std::uint8_t>(m));
  }
}

RayCaster::~RayCaster() = default;
RayCaster::RayCaster(RayCaster&&) noexcept = default;
RayCaster& RayCaster::operator=(RayCaster&&) noexcept = default;

std::size_t RayCaster::triangle_count() const { return impl_->triangle_part.size(); }

Scan RayCaster::render(const Intrinsics& k, const Pose& X_WC, int threads) const {
  Scan scan;
  render(k, X_WC, scan, threads);
  return scan;
}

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
  const float min_range = static_cast<float>(k.min_range);
  const float max_range = static_cast<float>(k.max_range);
  const float no_hit = std::numeric_limits<float>::quiet_NaN();
  const int thread_count = threads > 0 ? threads : omp_get_max_threads();
  // Camera-frame ray (x[u], y[v], 1) of every pixel, from per-column and per-row tables.
  std::vector<float> ray_x(static_cast<std::size_t>(tiles_x) * kTile), ray_y(static_cast<std::size_t>(tiles_y) * kTile);
  for (std::size_t u = 0; u < ray_x.size(); ++u) ray_x[u] = static_cast<float>((u - k.cx) / k.fx);
  for (std::size_t v = 0; v < ray_y.size(); ++v) ray_y[v] = static_cast<float>((v - k.cy) / k.fy);
  float* const depth_out = scan.image.depth.data();
  std::uint16_t* const label_out = scan.labels.data();
  float* const cos_out = scan.incidence_cos.data();
  std::uint8_t* const material_out = scan.material.data();
  const std::uint16_t* const triangle_part = impl_->triangle_part.data();
  const std::uint8_t* const triangle_material = impl_->triangle_material.data();

#pragma omp parallel for schedule(dynamic, 16) num_threads(thread_count)
  for (int tile = 0; tile < tiles; ++tile) {
    const int u0 = (tile % tiles_x) * kTile;
    const int v0 = (tile / tiles_x) * kTile;
    RTCRayHit16 packet;
    alignas(64) int valid[16];
    for (int i = 0; i < 16; ++i) {
      const int u = u0 + i % kTile, v = v0 + i / kTile;
      valid[i] = (u < k.width && v < k.height) ? -1 : 0;
      // Unnormalised direction with camera-frame z = 1, so Embree's t is the depth itself.
      const Eigen::Vector3f d = R * Eigen::Vector3f(ray_x[u], ray_y[v], 1.0f);
      packet.ray.org_x[i] = origin.x();
      packet.ray.org_y[i] = origin.y();
      packet.ray.org_z[i] = origin.z();
      packet.ray.dir_x[i] = d.x();
      packet.ray.dir_y[i] = d.y();
      packet.ray.dir_z[i] = d.z();
      packet.ray.tnear[i] = 0.0f;
      packet.ray.tfar[i] = std::numeric_limits<float>::infinity();
      packet.ray.time[i] = 0.0f;
      packet.ray.mask[i] = 0xFFFFFFFFu;
      packet.ray.id[i] = static_cast<unsigned>(i);
      packet.ray.flags[i] = 0;
      packet.hit.geomID[i] = RTC_INVALID_GEOMETRY_ID;
    }
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
    rtcIntersect16(valid, impl_->scene, &context, &packet);
    for (int i = 0; i < 16; ++i) {
      if (!valid[i]) continue;
      const std::size_t pixel =
          static_cast<std::size_t>(v0 + i / kTile) * k.width + (u0 + i % kTile);
      if (packet.hit.geomID[i] == RTC_INVALID_GEOMETRY_ID) {
        depth_out[pixel] = 0.0f;
        label_out[pixel] = world::kNoPart;
        cos_out[pixel] = no_hit;
        material_out[pixel] = 0;
        continue;
      }
      const float depth = packet.ray.tfar[i];
      const unsigned prim = packet.hit.primID[i];
      depth_out[pixel] = (depth >= min_range && depth <= max_range) ? depth : 0.0f;
      label_out[pixel] = triangle_part[prim];
      material_out[pixel] = triangle_material[prim];
      const Eigen::Vector3f ng(packet.hit.Ng_x[i], packet.hit.Ng_y[i], packet.hit.Ng_z[i]);
      const Eigen::Vector3f dir(packet.ray.dir_x[i], packet.ray.dir_y[i], packet.ray.dir_z[i]);
      cos_out[pixel] =
          std::min(1.0f, std::abs(ng.dot(dir)) / std::sqrt(ng.squaredNorm() * dir.squaredNorm()));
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

}  // namespace sfnn::sensor
