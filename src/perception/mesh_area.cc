// MeshAreaEstimator: the one translation unit that includes PCL's surface module.

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/surface/organized_fast_mesh.h>

#include <cmath>
#include <limits>

#include "perception/plane.h"
#include "perception/plane_area.h"

namespace sfnn::perception {

struct MeshAreaEstimator::Impl {
  pcl::PointCloud<pcl::PointXYZ>::Ptr cloud{new pcl::PointCloud<pcl::PointXYZ>};
  pcl::OrganizedFastMesh<pcl::PointXYZ> mesher;
  std::vector<pcl::Vertices> triangles;

  Impl() {
    mesher.setTrianglePixelSize(1);
    mesher.setTriangulationType(pcl::OrganizedFastMesh<pcl::PointXYZ>::TRIANGLE_RIGHT_CUT);
    mesher.storeShadowedFaces(true);
    mesher.setAngleTolerance(-1.0f);
  }
};

MeshAreaEstimator::MeshAreaEstimator() : impl_(std::make_unique<Impl>()) {}
MeshAreaEstimator::~MeshAreaEstimator() = default;

std::vector<double> MeshAreaEstimator::areas(const std::vector<std::int32_t>& labels,
                                             const sensor::Intrinsics& k,
                                             const std::vector<RegionFit>& planes) {
  auto& cloud = *impl_->cloud;
  if (cloud.width != static_cast<std::uint32_t>(k.width) ||
      cloud.height != static_cast<std::uint32_t>(k.height)) {
    cloud.resize(static_cast<std::uint32_t>(k.width), static_cast<std::uint32_t>(k.height));
  }
  cloud.is_dense = false;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (int v = 0; v < k.height; ++v) {
    for (int u = 0; u < k.width; ++u) {
      const std::size_t i = static_cast<std::size_t>(v) * k.width + u;
      auto& p = cloud[i];
      p.x = p.y = p.z = nan;
      if (labels[i] == kNoPlane) continue;
      const RegionFit& plane = planes[labels[i]];
      const Vec3 ray = k.ray(u, v);
      const double cosine = plane.normal.dot(ray);
      if (std::abs(cosine) < 1e-9) continue;
      const Vec3 q = (plane.offset / cosine) * ray;
      p.x = static_cast<float>(q.x());
      p.y = static_cast<float>(q.y());
      p.z = static_cast<float>(q.z());
    }
  }
  impl_->mesher.setInputCloud(impl_->cloud);
  impl_->mesher.reconstruct(impl_->triangles);

  std::vector<double> areas(planes.size(), 0.0);
  for (const pcl::Vertices& t : impl_->triangles) {
    if (t.vertices.size() != 3) continue;
    const std::int32_t id = labels[t.vertices[0]];
    if (id == kNoPlane || labels[t.vertices[1]] != id || labels[t.vertices[2]] != id) continue;
    const Vec3f a = cloud[t.vertices[0]].getVector3fMap();
    const Vec3f b = cloud[t.vertices[1]].getVector3fMap();
    const Vec3f c = cloud[t.vertices[2]].getVector3fMap();
    areas[id] += 0.5 * (b - a).cast<double>().cross((c - a).cast<double>()).norm();
  }
  return areas;
}

}  // namespace sfnn::perception
