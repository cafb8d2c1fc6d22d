#include "simulation/view_pipeline.h"

namespace sfnn::experiment {

detection::WallMinimum wall_minimum(const perception::PerceptionParams& perception,
                                    const detection::DetectionParams& detection) {
  detection::WallMinimum minimum;
  minimum.area = detection.tunnel.min_wall_area;
  minimum.pixels = static_cast<std::size_t>(perception.planes.min_inliers);
  return minimum;
}

namespace {

// The detections' score against the truth, without the visibility.
ViewScore score_detections(const world::Scene& scene, const detection::FrameDetection& found) {
  ViewScore s;
  if (scene.truth.tunnel) {
    s.has_tunnel = true;
    s.tunnel = detection::score_tunnel(found.tunnel, *scene.truth.tunnel);
  }
  if (found.manhole.has_centre() && !scene.truth.manholes.empty()) {
    s.manhole_scored = true;
    s.manhole = detection::score_manhole(found.manhole, scene.truth.manholes);
  }
  return s;
}

}  // namespace

ViewScore score_view(const sensor::Scan& ideal, const world::Scene& scene,
                     const detection::FrameDetection& found,
                     const detection::WallMinimum& minimum) {
  ViewScore s = score_detections(scene, found);
  s.visibility = detection::visible_features(ideal, scene.truth, minimum);
  return s;
}

ViewPipeline::ViewPipeline(const world::Scene& scene, const sensor::Intrinsics& intrinsics,
                           const sensor::NoiseModel& noise,
                           const perception::PerceptionParams& perception,
                           const detection::DetectionParams& detection, int threads)
    : scene_(scene),
      intrinsics_(intrinsics),
      noise_(noise),
      detection_(detection),
      minimum_(wall_minimum(perception, detection)),
      threads_(threads),
      caster_(scene.mesh),
      perception_(perception, threads) {}

ViewPipeline::~ViewPipeline() = default;

const ViewResult& ViewPipeline::run(const Pose& X_WC, std::uint64_t noise_seed) {
  ViewResult& r = result_;
  caster_.render(intrinsics_, X_WC, r.ideal, threads_);
  r.measured = r.ideal;
  noise_.apply(r.measured, noise_seed);
  r.frame = perception_.process(r.measured.image);
  r.found = detection::detect(r.frame, detection_);
  r.score = score_view(r.ideal, scene_, r.found, minimum_);
  return r;
}

const ViewResult& ViewPipeline::detect_ideal(const Pose& X_WC) {
  ViewResult& r = result_;
  caster_.render(intrinsics_, X_WC, r.ideal, threads_);
  r.frame = perception_.process(r.ideal.image);
  r.found = detection::detect(r.frame, detection_);
  r.score = score_detections(scene_, r.found);
  return r;
}

}  // namespace sfnn::experiment
