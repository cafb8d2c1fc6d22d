#include "experiment/view_pipeline.h"

namespace sfnn::experiment {

ViewScore score_view(const sensor::Scan& ideal, const world::Scene& scene,
                     const detection::FrameDetection& found,
                     const detection::DetectionParams& detection_params) {
  ViewScore s;
  s.visibility =
      detection::visible_features(ideal, scene.truth, detection_params.tunnel.min_wall_area);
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

ViewPipeline::ViewPipeline(const world::Scene& scene, const sensor::Intrinsics& intrinsics,
                           const sensor::NoiseModel& noise,
                           const perception::PerceptionParams& perception,
                           const detection::DetectionParams& detection, int threads)
    : scene_(scene),
      intrinsics_(intrinsics),
      noise_(noise),
      detection_(detection),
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
  r.score = score_view(r.ideal, scene_, r.found, detection_);
  return r;
}

}  // namespace sfnn::experiment
