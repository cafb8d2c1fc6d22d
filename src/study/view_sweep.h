#pragma once

// Detection over many random views inside a scene's tunnel: precision, recall, error and timing
// tables against the ground truth (`sfnn-bench detect-sweep`), and the replay of any one view
// (`sfnn-bench detect --sweep DIR --view K`).

#include <cstdint>
#include <string>
#include <vector>

#include "simulation/pipeline_files.h"
#include "simulation/view_pipeline.h"
#include "world/scene.h"

namespace sfnn::experiment {

// At 20-50 ms a view, a million views is half a day of one core (README "Limits").
constexpr int kMaxSweepViews = 1'000'000;

struct SweepSettings {
  std::string scene_file;
  int views = 0;
  // Eyes are drawn uniformly inside the tunnel, `margin` from its walls, ends and manhole plates;
  // each looks up or down the tunnel (equally likely), turned by a yaw within +-max_yaw_deg (180:
  // any direction) and a pitch within +-max_pitch_deg.
  double max_yaw_deg = 180.0;
  double max_pitch_deg = 30.0;
  double margin = 0.2;  // m
  std::uint64_t seed = 1;
  PipelineFiles pipeline;
  int threads = 0;  // for rendering and perception; results do not depend on it

  // "" when usable, else what is wrong, naming the option (NaN is refused).
  std::string check() const;
};

// View `index` of the sweep (simulator side: it uses the ground truth's tunnel and manholes).
world::View sample_view(const world::Scene& scene, const SweepSettings& settings,
                        std::int64_t index);
// The seed of view `index`'s sensor noise.
std::uint64_t view_noise_seed(const world::Scene& scene, const SweepSettings& settings,
                              std::int64_t index);

// Precision and recall of one feature over the sweep.
struct FeatureTally {
  std::size_t views = 0;
  std::size_t visible = 0;  // the ideal render shows the feature
  std::size_t found = 0;
  std::size_t true_positives = 0;
  std::size_t false_positives = 0;
  std::size_t visible_found_correct = 0;

  double precision() const;  // true positives / found; NaN when nothing was found
  double recall() const;     // correct detections in views that show it / such views; NaN: none
};

// One view's outcome, without its images.
struct SweepView {
  world::View view;
  std::size_t planes = 0;
  perception::PerceptionTimes times;
  detection::FrameDetection found;
  ViewScore score;
};

struct SweepResult {
  std::string scene;
  std::string noise;
  std::vector<SweepView> views;
  FeatureTally tunnel;
  FeatureTally manhole;
  std::size_t manhole_candidates = 0;  // views with a manhole candidate that failed its test
};

// Throws UsageError for bad settings or a scene without a tunnel.
SweepResult run_sweep(const world::Scene& scene, const SweepSettings& settings);

// The sweep's files: views.csv (one row per view), precision_recall.csv, errors.csv,
// timing.csv (wall-clock, the only file that differs from run to run) and sweep.yaml (the
// settings, which replay reads, and the tallies).
std::string views_csv(const SweepResult& result);
std::string precision_recall_csv(const SweepResult& result);
std::string errors_csv(const SweepResult& result);
std::string timing_csv(const SweepResult& result);
std::string sweep_yaml(const SweepSettings& settings, const SweepResult& result);
void write_sweep(const SweepSettings& settings, const SweepResult& result, const std::string& dir);

// The settings a sweep folder was made with (its sweep.yaml); throws MissingInputError or
// DataError naming the file.
SweepSettings read_sweep_settings(const std::string& dir);

}  // namespace sfnn::experiment
