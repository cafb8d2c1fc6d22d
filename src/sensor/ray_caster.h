#pragma once

#include <memory>
#include <optional>
#include <string>

#include "core/types.h"
#include "sensor/camera.h"
#include "sensor/scan.h"
#include "world/mesh.h"

namespace sfnn::sensor {

// The first surface along one ray.
struct RayHit {
  double distance = 0.0;  // along the (unit) direction, m
  std::uint32_t triangle = 0;
  Vec3 normal = Vec3::Zero();  // unit geometric normal of the triangle, facing the ray
};

// Ray casting into a triangle mesh with Embree 3. Built once per scene; render() may be called
// from several threads at once. Images are rendered in 4x4 tiles of 16-ray packets
// (rtcIntersect16) spread over threads; each pixel's result does not depend on the thread count.
class RayCaster {
 public:
  explicit RayCaster(const world::TriangleMesh& mesh);
  ~RayCaster();
  RayCaster(RayCaster&&) noexcept;
  RayCaster& operator=(RayCaster&&) noexcept;

  // Depth, labels, incidence and material of every pixel for a camera at X_WC. Depth outside
  // [min_range, max_range] is 0 (no reading). Labels and incidence say what was hit up to
  // max_range (nearer than min_range too); a ray is not followed past the camera's range, so
  // beyond it they say nothing was hit.
  // threads <= 0 uses OpenMP's default (every core, or OMP_NUM_THREADS).
  Scan render(const Intrinsics& intrinsics, const Pose& X_WC, int threads = 0) const;
  // The same into `scan`, reusing its buffers: a camera loop allocates (and page-faults) once.
  void render(const Intrinsics& intrinsics, const Pose& X_WC, Scan& scan, int threads = 0) const;

  // First hit along `direction` (need not be unit) from `origin`, closer than `max_distance`.
  std::optional<RayHit> cast(const Vec3& origin, const Vec3& direction,
                             double max_distance = 1e30) const;

  std::size_t triangle_count() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// The version of Embree, from its headers, for the provenance of results (run.yaml).
std::string embree_version();

}  // namespace sfnn::sensor
