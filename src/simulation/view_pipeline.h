#pragma once

// One view of a scene through the simulated sensor, perception and the detectors, scored
// against the ground truth: what `detect` runs once and `detect-sweep` runs per view. The
// simulator's side (render, noise, scoring) and the robot's side (perception, detection, which
// see only the measured depth image) are kept apart here.

#include <cstdint>
#include <memory>

#include "detection/detection_params.h"
#include "detection/detector.h"
#include "detection/scoring.h"
#include "perception/perception.h"
#include "sensor/noise.h"
#include "sensor/ray_caster.h"
#include "world/scene.h"

namespace sfnn::experiment {

// The truth's verdict on one view's detections.
struct ViewScore {
  detection::Visibility visibility;  // from the ideal render
  bool has_tunnel = false;           // the scene's truth has a tunnel
  detection::TunnelScore tunnel;
  bool manhole_scored = false;  // the detection has a centre and the scene has a manhole
  detection::ManholeScore manhole;

  bool tunnel_correct(const detection::FrameDetection& d) const {
    return d.tunnel.found() && has_tunnel && tunnel.correct;
  }
  bool manhole_correct(const detection::FrameDetection& d) const {
    return d.manhole.found() && manhole_scored && manhole.correct;
  }
};

// The pipeline's own minimum for a wall: the tunnel detector's area, perception's plane size.
detection::WallMinimum wall_minimum(const perception::PerceptionParams& perception,
                                    const detection::DetectionParams& detection);

// Scores `found` against the scene's truth; visibility is judged on `ideal`, the noise-free
// render of the same view.
ViewScore score_view(const sensor::Scan& ideal, const world::Scene& scene,
                     const detection::FrameDetection& found, const detection::WallMinimum& minimum);

struct ViewResult {
  sensor::Scan ideal;     // the render: noise-free depth and the ground-truth channels
  sensor::Scan measured;  // the same with the sensor's noise: its depth is all perception sees
  perception::PlaneFrame frame;
  detection::FrameDetection found;
  ViewScore score;
};

class ViewPipeline {
 public:
  // Keeps the scene, the noise model and the parameters by reference: they must outlive it.
  ViewPipeline(const world::Scene& scene, const sensor::Intrinsics& intrinsics,
               const sensor::NoiseModel& noise, const perception::PerceptionParams& perception,
               const detection::DetectionParams& detection, int threads);
  ~ViewPipeline();

  // The view from X_WC, the noise drawn from `noise_seed` (see experiment/seeds.h). The result
  // is the same bytes for any thread count; it is overwritten by the next call.
  const ViewResult& run(const Pose& X_WC, std::uint64_t noise_seed);
  // The view from X_WC without noise, as far as the detections and their score: what the
  // simulator's set-up checks ask of a pose (does its ideal scan detect the feature, correctly by
  // the truth?). The same detections and score as run() with an ideal sensor, without the copy of
  // the render into `measured` (left as the last run() made it) and without score.visibility
  // (left empty), which those checks never read.
  const ViewResult& detect_ideal(const Pose& X_WC);

  const sensor::RayCaster& caster() const { return caster_; }

 private:
  const world::Scene& scene_;
  sensor::Intrinsics intrinsics_;
  const sensor::NoiseModel& noise_;
  const detection::DetectionParams& detection_;
  detection::WallMinimum minimum_;
  int threads_;
  sensor::RayCaster caster_;
  perception::Perception perception_;
  ViewResult result_;
};

}  // namespace sfnn::experiment
