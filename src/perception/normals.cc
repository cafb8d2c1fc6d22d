#include "perception/normals.h"

#include <omp.h>
#include <pcl/features/integral_image_normal.h>
#include <pcl/pcl_config.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/search/search.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/threads.h"

namespace sfnn::perception {
namespace {

// IntegralImageNormalEstimation never searches neighbours, but without a search method PCL's
// Feature::initCompute gives it an OrganizedNeighbor, which fits a projection matrix to the cloud
// (and warns that a padded cloud is "not from a projective device"). This one does nothing.
class NoSearch final : public pcl::search::Search<pcl::PointXYZ> {
 public:
  NoSearch() : pcl::search::Search<pcl::PointXYZ>("NoSearch") {}
  int nearestKSearch(const pcl::PointXYZ&, int, pcl::Indices& indices,
                     std::vector<float>& distances) const override {
    indices.clear();
    distances.clear();
    return 0;
  }
  int radiusSearch(const pcl::PointXYZ&, double, pcl::Indices& indices,
                   std::vector<float>& distances, unsigned int) const override {
    indices.clear();
    distances.clear();
    return 0;
  }
};

}  // namespace

struct NormalEstimator::Impl {
  struct Band {
    int first_row = 0;  // rows [first_row, last_row) of the image are kept from this band
    int last_row = 0;
    int top = 0;  // rows [top, bottom) are fed to the estimator
    int bottom = 0;
    pcl::PointCloud<pcl::PointXYZ>::Ptr cloud{new pcl::PointCloud<pcl::PointXYZ>};
    pcl::PointCloud<pcl::Normal> normals;
    pcl::IntegralImageNormalEstimation<pcl::PointXYZ, pcl::Normal> estimator;
  };
  PerceptionParams::Normals params;
  float smoothing = 0.0f;  // window side in (decimated) pixels
  OrganizedCloud sampled;  // every decimation-th pixel, when decimating
  std::vector<Vec3f> sampled_normals;
  std::vector<Vec3f> chosen_normals;  // each sample's normal for its pixels, one sample row
  int width = 0;
  int height = 0;
  std::vector<std::unique_ptr<Band>> bands;

  // Columns added on each side, and rows above the first and below the last band, filled with
  // the nearest image pixel: PCL leaves a border as wide as the window without normals
  // (BORDER_POLICY_IGNORE), and this moves that border off the image. A replicated pixel adds a
  // zero gradient, so a normal near the image border comes from the part of its window that is
  // inside the image.
  int pad = 0;

  void layout(int w, int h) {
    if (w == width && h == height) return;
    width = w;
    height = h;
    bands.clear();
    pad = static_cast<int>(std::ceil(smoothing)) + 2;
    // Rows either side of a cut, more than the window reaches (half the window, the gradient's
    // one pixel, the distance map's reach of the window size).
    const int overlap = pad + 2;
    const int count = std::max(1, std::min(params.bands, h / (2 * overlap + 1)));
    for (int b = 0; b < count; ++b) {
      auto band = std::make_unique<Band>();
      band->first_row = h * b / count;
      band->last_row = h * (b + 1) / count;
      band->top = band->first_row - overlap;
      band->bottom = band->last_row + overlap;
      band->cloud->width = static_cast<std::uint32_t>(w + 2 * pad);
      band->cloud->height = static_cast<std::uint32_t>(band->bottom - band->top);
      band->cloud->resize(static_cast<std::size_t>(w + 2 * pad) * (band->bottom - band->top));
      band->cloud->is_dense = false;
      auto& e = band->estimator;
      e.setNormalEstimationMethod(e.AVERAGE_3D_GRADIENT);
      e.setMaxDepthChangeFactor(static_cast<float>(params.max_depth_change_factor));
      e.setNormalSmoothingSize(smoothing);
      e.setDepthDependentSmoothing(false);
      e.setBorderPolicy(e.BORDER_POLICY_IGNORE);
      e.setSearchMethod(pcl::search::Search<pcl::PointXYZ>::Ptr(new NoSearch));
      bands.push_back(std::move(band));
    }
  }

  void estimate(const OrganizedCloud& cloud, int threads, std::vector<Vec3f>* normals);

  void run(const OrganizedCloud& cloud, Band& band, std::vector<Vec3f>& out) const {
    const std::size_t w = static_cast<std::size_t>(width);
    const std::size_t padded = w + 2 * static_cast<std::size_t>(pad);
    for (int v = band.top; v < band.bottom; ++v) {
      const std::size_t source_row = static_cast<std::size_t>(std::clamp(v, 0, height - 1)) * w;
      auto* row = &(*band.cloud)[(v - band.top) * padded];
      for (std::size_t x = 0; x < padded; ++x) {
        const int u = std::clamp(static_cast<int>(x) - pad, 0, width - 1);
        const Vec3f& p = cloud.points[source_row + u];
        row[x].x = p.x();
        row[x].y = p.y();
        row[x].z = p.z();
      }
    }
    band.estimator.setInputCloud(band.cloud);
    band.estimator.compute(band.normals);
    for (int v = band.first_row; v < band.last_row; ++v) {
      const auto* row = &band.normals[(v - band.top) * padded + pad];
      for (std::size_t u = 0; u < w; ++u) {
        out[v * w + u] = Vec3f(row[u].normal_x, row[u].normal_y, row[u].normal_z);
      }
    }
  }
};

void NormalEstimator::Impl::estimate(const OrganizedCloud& cloud, int threads,
                                     std::vector<Vec3f>* normals) {
  layout(cloud.width, cloud.height);
  normals->resize(cloud.points.size());  // every row is written by one band
  const int count = static_cast<int>(bands.size());
  const int team = std::max(1, std::min(count, thread_team(threads)));
#pragma omp parallel for num_threads(team) schedule(static, 1)
  for (int b = 0; b < count; ++b) run(cloud, *bands[b], *normals);
}

NormalEstimator::NormalEstimator(const PerceptionParams::Normals& params)
    : impl_(std::make_unique<Impl>()) {
  require_valid_params(params, "PerceptionParams::Normals");
  impl_->params = params;
  impl_->smoothing = static_cast<float>(params.smoothing_size / params.decimation);
}

NormalEstimator::~NormalEstimator() = default;

void NormalEstimator::compute(const OrganizedCloud& cloud, int threads,
                              std::vector<Vec3f>* normals) {
  const int step = impl_->params.decimation;
  if (step == 1) {
    impl_->estimate(cloud, threads, normals);
    return;
  }
  OrganizedCloud& sampled = impl_->sampled;
  sampled.width = (cloud.width + step - 1) / step;
  sampled.height = (cloud.height + step - 1) / step;
  sampled.points.resize(static_cast<std::size_t>(sampled.width) * sampled.height);
  for (int v = 0; v < sampled.height; ++v) {
    for (int u = 0; u < sampled.width; ++u) {
      sampled.points[static_cast<std::size_t>(v) * sampled.width + u] =
          cloud.at(u * step, v * step);
    }
  }
  impl_->estimate(sampled, threads, &impl_->sampled_normals);
  // Each pixel takes its own sample's normal or, where that has none (next to a depth edge or
  // the end of the data), the first of the next samples right, below and diagonally that has.
  // The step x step pixels of one sample share that choice, so it is made once per sample, for
  // the step rows of its sample row together.
  const Vec3f none = Vec3f::Constant(std::numeric_limits<float>::quiet_NaN());
  const auto& sampled_normals = impl_->sampled_normals;
  const int sw = sampled.width;
  normals->resize(cloud.points.size());
  impl_->chosen_normals.resize(static_cast<std::size_t>(sw));
  Vec3f* const chosen = impl_->chosen_normals.data();
  const Vec3f* const points = cloud.points.data();
  Vec3f* const out = normals->data();
  for (int sv = 0; sv < sampled.height; ++sv) {
    const int sv1 = std::min(sv + 1, sampled.height - 1);
    const Vec3f* here = &sampled_normals[static_cast<std::size_t>(sv) * sw];
    const Vec3f* below = &sampled_normals[static_cast<std::size_t>(sv1) * sw];
    for (int su = 0; su < sw; ++su) {
      const int su1 = std::min(su + 1, sw - 1);
      const Vec3f* n = &none;
      for (const Vec3f* candidate : {&here[su], &here[su1], &below[su], &below[su1]}) {
        if (std::isfinite(candidate->x())) {
          n = candidate;
          break;
        }
      }
      chosen[static_cast<std::size_t>(su)] = *n;
    }
    const int v_end = std::min((sv + 1) * step, cloud.height);
    // Column by column of samples: a pixel's sample is then a counter, not a division by the
    // step (which the compiler cannot turn into a shift, and which took a sixth of this loop).
    for (int v = sv * step; v < v_end; ++v) {
      const std::size_t row = static_cast<std::size_t>(v) * cloud.width;
      for (int su = 0; su < sw; ++su) {
        const Vec3f& n = chosen[su];
        const int u_end = std::min((su + 1) * step, cloud.width);
        for (int u = su * step; u < u_end; ++u) {
          out[row + u] = OrganizedCloud::is_valid(points[row + u]) ? n : none;
        }
      }
    }
  }
}

std::string pcl_version() { return PCL_VERSION_PRETTY; }

}  // namespace sfnn::perception
