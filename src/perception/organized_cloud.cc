#include "perception/organized_cloud.h"

#include <omp.h>
#include <pcl/console/print.h>
#include <pcl/exceptions.h>
#include <pcl/io/pcd_io.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <limits>
#include <string>

#include "core/error.h"
#include "core/files.h"
#include "core/threads.h"

namespace sfnn::perception {

OrganizedCloud depth_to_cloud(const sensor::DepthImage& image) {
  OrganizedCloud cloud;
  std::vector<double> column_rays;
  depth_to_cloud(image, 1, &cloud, &column_rays);
  return cloud;
}

void depth_to_cloud(const sensor::DepthImage& image, int threads, OrganizedCloud* cloud,
                    std::vector<double>* column_rays) {
  const auto& k = image.intrinsics;
  cloud->width = k.width;
  cloud->height = k.height;
  cloud->points.resize(image.depth.size());
  const float nan = std::numeric_limits<float>::quiet_NaN();
  // k.ray(u, v)'s x for every column, divided once per image instead of once per pixel: the
  // same doubles, so the same points.
  std::vector<double>& ray_x = *column_rays;
  ray_x.resize(static_cast<std::size_t>(k.width));
  for (int u = 0; u < k.width; ++u) ray_x[static_cast<std::size_t>(u)] = k.ray(u, 0).x();
  const int team = thread_team(threads);
#pragma omp parallel for num_threads(team) schedule(static)
  for (int v = 0; v < k.height; ++v) {
    const double ray_y = k.ray(0, v).y();
    const float* const depth = image.depth.data() + static_cast<std::size_t>(v) * k.width;
    Vec3f* const points = cloud->points.data() + static_cast<std::size_t>(v) * k.width;
    for (int u = 0; u < k.width; ++u) {
      const double d = depth[u];
      points[u] = d > 0.0 ? Vec3(d * ray_x[static_cast<std::size_t>(u)], d * ray_y, d).cast<float>()
                          : Vec3f(nan, nan, nan);
    }
  }
}

void write_pcd(const OrganizedCloud& cloud, const std::string& path) {
  pcl::PointCloud<pcl::PointXYZ> out(static_cast<std::uint32_t>(cloud.width),
                                     static_cast<std::uint32_t>(cloud.height));
  out.is_dense = false;
  for (std::size_t i = 0; i < cloud.points.size(); ++i) {
    out[i].x = cloud.points[i].x();
    out[i].y = cloud.points[i].y();
    out[i].z = cloud.points[i].z();
  }
  write_file_atomically(path, [&](const std::string& temporary) {
    // PCL prints its own misleading line on a full disk ("posix_fallocate"); the IoError says
    // what failed.
    const auto verbosity = pcl::console::getVerbosityLevel();
    pcl::console::setVerbosityLevel(pcl::console::L_ALWAYS);
    errno = 0;
    int result = -1;
    std::string reason;
    try {
      result = pcl::io::savePCDFileBinary(temporary, out);
    } catch (const pcl::PCLException& e) {  // a full disk throws from raw_fallocate
      reason = e.detailedMessage();
      reason.erase(0, reason.find_first_not_of(": "));
      reason += " (no room on the device, or over the file size limit)";
    }
    const int error = errno;
    pcl::console::setVerbosityLevel(verbosity);
    if (result != 0) {
      throw IoError(path + ": cannot write PCD file: " +
                    (error != 0       ? std::string(std::strerror(error))
                     : reason.empty() ? "PCL refused it"
                                      : reason));
    }
  });
}

OrganizedCloud read_pcd(const std::string& path) {
  require_readable_file(path, "PCD file");
  pcl::PointCloud<pcl::PointXYZ> in;
  if (pcl::io::loadPCDFile(path, in) != 0) throw DataError(path + ": not a readable PCD file");
  OrganizedCloud cloud;
  cloud.width = static_cast<int>(in.width);
  cloud.height = static_cast<int>(in.height);
  cloud.points.reserve(in.size());
  for (const auto& p : in.points) cloud.points.emplace_back(p.x, p.y, p.z);
  return cloud;
}

}  // namespace sfnn::perception
