#include "perception/organized_cloud.h"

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

namespace sfnn::perception {

OrganizedCloud depth_to_cloud(const sensor::DepthImage& image) {
  OrganizedCloud cloud;
  cloud.width = image.width();
  cloud.height = image.height();
  const float nan = std::numeric_limits<float>::quiet_NaN();
  cloud.points.assign(image.depth.size(), Vec3f(nan, nan, nan));
  const auto& k = image.intrinsics;
  for (int v = 0; v < cloud.height; ++v) {
    for (int u = 0; u < cloud.width; ++u) {
      const float d = image.at(u, v);
      if (d > 0.0f) {
        cloud.points[static_cast<std::size_t>(v) * cloud.width + u] =
            (d * k.ray(u, v)).cast<float>();
      }
    }
  }
  return cloud;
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
