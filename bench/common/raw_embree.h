#pragma once

// The raw Embree 3 loop the project's camera is measured against: the scene's mesh in one
// triangle geometry (robust, high-quality BVH, as the camera builds it), rays in 4x4 tiles of
// rtcIntersect16 from the same per-column and per-row tables, tfar at the camera's max range,
// keeping only the depth. Used by bench/depth_camera and bench/frame.

#include <embree3/rtcore.h>

#include <stdexcept>
#include <vector>

#include "core/types.h"
#include "sensor/camera.h"
#include "world/mesh.h"

namespace sfnn::bench {

class RawEmbreeDepth {
 public:
  explicit RawEmbreeDepth(const world::TriangleMesh& mesh) {
    device_ = rtcNewDevice(nullptr);
    if (!device_) throw std::runtime_error("rtcNewDevice failed");
    scene_ = rtcNewScene(device_);
    rtcSetSceneFlags(scene_, RTC_SCENE_FLAG_ROBUST);
    rtcSetSceneBuildQuality(scene_, RTC_BUILD_QUALITY_HIGH);
    RTCGeometry geometry = rtcNewGeometry(device_, RTC_GEOMETRY_TYPE_TRIANGLE);
    auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(
        geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 12, mesh.vertices.size()));
    auto* t = static_cast<unsigned*>(rtcSetNewGeometryBuffer(
        geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 12, mesh.triangles.size()));
    for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
      for (int c = 0; c < 3; ++c) v[3 * i + c] = static_cast<float>(mesh.vertices[i][c]);
    }
    for (std::size_t i = 0; i < mesh.triangles.size(); ++i) {
      for (int c = 0; c < 3; ++c) t[3 * i + c] = static_cast<unsigned>(mesh.triangles[i][c]);
    }
    rtcCommitGeometry(geometry);
    rtcAttachGeometry(scene_, geometry);
    rtcReleaseGeometry(geometry);
    rtcCommitScene(scene_);
  }
  ~RawEmbreeDepth() {
    rtcReleaseScene(scene_);
    rtcReleaseDevice(device_);
  }
  RawEmbreeDepth(const RawEmbreeDepth&) = delete;
  RawEmbreeDepth& operator=(const RawEmbreeDepth&) = delete;

  // The depth image from X_WC (0 where nothing is hit) into `depth`, resized to the image.
  void render(const sensor::Intrinsics& k, const Pose& X_WC, std::vector<float>& depth,
              int threads) const {
    const Eigen::Matrix3f R = X_WC.rotation().cast<float>();
    const Eigen::Vector3f o = X_WC.translation().cast<float>();
    depth.resize(k.pixel_count());
    const int tiles_x = k.width / 4, tiles = tiles_x * (k.height / 4);
    ray_x_.resize(static_cast<std::size_t>(k.width));
    ray_y_.resize(static_cast<std::size_t>(k.height));
    for (int u = 0; u < k.width; ++u) ray_x_[u] = static_cast<float>((u - k.cx) / k.fx);
    for (int v = 0; v < k.height; ++v) ray_y_[v] = static_cast<float>((v - k.cy) / k.fy);
    const float far = static_cast<float>(k.max_range);
    const float* ray_x = ray_x_.data();
    const float* ray_y = ray_y_.data();
    float* out = depth.data();
#pragma omp parallel for schedule(dynamic, tiles_x) num_threads(threads)
    for (int tile = 0; tile < tiles; ++tile) {
      const int u0 = (tile % tiles_x) * 4, v0 = (tile / tiles_x) * 4;
      RTCRayHit16 packet;
      alignas(64) int valid[16];
      // The same vectorised ray generation as the project's camera.
#pragma omp simd
      for (int i = 0; i < 16; ++i) {
        valid[i] = -1;
        const float x = ray_x[u0 + i % 4], y = ray_y[v0 + i / 4];
        packet.ray.org_x[i] = o.x();
        packet.ray.org_y[i] = o.y();
        packet.ray.org_z[i] = o.z();
        packet.ray.dir_x[i] = R(0, 0) * x + R(0, 1) * y + R(0, 2);
        packet.ray.dir_y[i] = R(1, 0) * x + R(1, 1) * y + R(1, 2);
        packet.ray.dir_z[i] = R(2, 0) * x + R(2, 1) * y + R(2, 2);
        packet.ray.tnear[i] = 0.0f;
        packet.ray.tfar[i] = far;
        packet.ray.time[i] = 0.0f;
        packet.ray.mask[i] = 0xFFFFFFFFu;
        packet.ray.id[i] = 0;
        packet.ray.flags[i] = 0;
        packet.hit.geomID[i] = RTC_INVALID_GEOMETRY_ID;
      }
      RTCIntersectContext context;
      rtcInitIntersectContext(&context);
      context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
      rtcIntersect16(valid, scene_, &context, &packet);
      for (int i = 0; i < 16; ++i) {
        out[static_cast<std::size_t>(v0 + i / 4) * k.width + u0 + i % 4] =
            packet.hit.geomID[i] == RTC_INVALID_GEOMETRY_ID ? 0.0f : packet.ray.tfar[i];
      }
    }
  }

 private:
  RTCDevice device_ = nullptr;
  RTCScene scene_ = nullptr;
  mutable std::vector<float> ray_x_, ray_y_;
};

}  // namespace sfnn::bench
