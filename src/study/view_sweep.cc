#include "study/view_sweep.h"

#include <cmath>
#include <filesystem>
#include <limits>
#include <sstream>

#include "core/config.h"
#include "core/error.h"
#include "core/files.h"
#include "core/format.h"
#include "core/random.h"
#include "core/yaml_writer.h"
#include "simulation/seeds.h"
#include "study/statistics.h"

namespace sfnn::experiment {
std::string SweepSettings::check() const {
  if (views <= 0 || views > kMaxSweepViews) {
    return "--views must be a whole number of views from 1 to " + std::to_string(kMaxSweepViews);
  }
  if (!(max_yaw_deg >= 0.0 && max_yaw_deg <= 180.0)) {
    return "--max-yaw-deg must be a number of degrees from 0 to 180";
  }
  if (!(max_pitch_deg >= 0.0 && max_pitch_deg <= 89.0)) {
    return "--max-pitch-deg must be a number of degrees from 0 to 89";
  }
  if (!(margin > 0.0) || !std::isfinite(margin))
    return "--margin must be a positive number of metres";
  return "";
}

world::View sample_view(const world::Scene& scene, const SweepSettings& settings,
                        std::int64_t index) {
  const world::GtTunnel& t = *scene.truth.tunnel;
  Rng rng(stream_seed(settings.seed, Stream::kViewSample, StreamKey(scene.name).view(index)));
  const Vec3 height_axis = t.axis.cross(t.width_axis).normalized();
  const Vec3 start = t.centre - 0.5 * t.length * t.axis;
  const double m = settings.margin;
  world::View view;
  for (;;) {
    const double s = rng.uniform(m, t.length - m);
    const double y = rng.uniform(-0.5 * t.width + m, 0.5 * t.width - m);
    const double z = rng.uniform(-0.5 * t.height + m, 0.5 * t.height - m);
    view.eye = start + s * t.axis + y * t.width_axis + z * height_axis;
    bool clear = true;
    for (const auto& manhole : scene.truth.manholes) {
      if (std::abs(manhole.normal.dot(view.eye - manhole.centre)) < m) clear = false;
    }
    if (clear) break;
  }
  const double yaw = (rng.bernoulli(0.5) ? 0.0 : kPi) +
                     deg_to_rad(rng.uniform(-settings.max_yaw_deg, settings.max_yaw_deg));
  const double pitch = deg_to_rad(rng.uniform(-settings.max_pitch_deg, settings.max_pitch_deg));
  const Vec3 direction = std::cos(pitch) * (std::cos(yaw) * t.axis + std::sin(yaw) * t.width_axis) +
                         std::sin(pitch) * height_axis;
  view.target = view.eye + direction;
  return view;
}

std::uint64_t view_noise_seed(const world::Scene& scene, const SweepSettings& settings,
                              std::int64_t index) {
  return stream_seed(settings.seed, Stream::kSensorNoise, StreamKey(scene.name).view(index));
}

double FeatureTally::precision() const {
  return found ? static_cast<double>(true_positives) / static_cast<double>(found)
               : std::numeric_limits<double>::quiet_NaN();
}

double FeatureTally::recall() const {
  return visible ? static_cast<double>(visible_found_correct) / static_cast<double>(visible)
                 : std::numeric_limits<double>::quiet_NaN();
}

namespace {

// Adds one view's detections, as the truth judges them, to the sweep's tallies.
void tally(const SweepView& v, SweepResult& result) {
  const ViewScore& s = v.score;
  ++result.tunnel.views;
  ++result.manhole.views;
  result.tunnel.visible += s.visibility.tunnel;
  result.manhole.visible += s.visibility.manhole >= 0;
  if (v.found.tunnel.found()) {
    ++result.tunnel.found;
    s.tunnel_correct(v.found) ? ++result.tunnel.true_positives : ++result.tunnel.false_positives;
    if (s.tunnel_correct(v.found) && s.visibility.tunnel) ++result.tunnel.visible_found_correct;
  }
  if (v.found.manhole.found()) {
    ++result.manhole.found;
    const bool correct = s.manhole_correct(v.found);
    correct ? ++result.manhole.true_positives : ++result.manhole.false_positives;
    // Recall counts a correct detection of a manhole that the view shows.
    const int matched = s.manhole.manhole;
    if (correct && matched >= 0 && s.visibility.manhole_in_view[static_cast<std::size_t>(matched)])
      ++result.manhole.visible_found_correct;
  } else if (v.found.manhole.has_centre()) {
    ++result.manhole_candidates;
  }
}

}  // namespace

SweepResult run_sweep(const world::Scene& scene, const SweepSettings& settings) {
  const std::string problem = settings.check();
  if (!problem.empty()) throw UsageError(problem);
  if (!scene.truth.tunnel) {
    throw UsageError("scene '" + scene.name +
                     "' has no tunnel in its ground truth: detect-sweep draws its views inside "
                     "the tunnel");
  }
  const auto& t = *scene.truth.tunnel;
  const double m = settings.margin;
  if (t.width <= 2 * m || t.height <= 2 * m || t.length <= 2 * m) {
    throw UsageError("--margin " + format_significant(m) + " leaves no room inside the tunnel");
  }
  const sensor::Intrinsics intrinsics = settings.pipeline.intrinsics();
  const auto noise = settings.pipeline.noise_model();
  const perception::PerceptionParams perception_params = settings.pipeline.perception();
  const detection::DetectionParams detection_params = settings.pipeline.detection();
  ViewPipeline pipeline(scene, intrinsics, *noise, perception_params, detection_params,
                        settings.threads);

  SweepResult result;
  result.scene = scene.name;
  result.noise = noise->name();
  for (int i = 0; i < settings.views; ++i) {
    SweepView v;
    v.view = sample_view(scene, settings, i);
    const ViewResult& r =
        pipeline.run(look_at(v.view.eye, v.view.target), view_noise_seed(scene, settings, i));
    v.planes = r.frame.planes.size();
    v.times = r.frame.times;
    v.found = r.found;
    v.score = r.score;
    result.views.push_back(std::move(v));
  }

  for (const SweepView& v : result.views) tally(v, result);
  return result;
}

SweepSettings read_sweep_settings(const std::string& dir) {
  const std::string file = path_in(dir, "sweep.yaml");
  require_readable_file(file, "sweep settings");
  const ConfigNode section = read_section(ConfigNode::parse_file(file), "detect_sweep");
  const MapReader map(section);
  SweepSettings s;
  s.scene_file = map.string("scene_file");
  s.views = map.int_value("views", NumberRule::whole_between(1, kMaxSweepViews, "views"));
  const ConfigNode seed = map.get("seed", "the run's seed");
  try {
    std::size_t used = 0;
    const std::string text = seed.to_string();
    s.seed = std::stoull(text, &used);
    if (used != text.size() || text.front() == '-') throw std::invalid_argument(text);
  } catch (const std::exception&) {
    seed.fail_expected("an unsigned 64-bit seed");
  }
  s.max_yaw_deg = map.number("max_yaw_deg", NumberRule::between(0, 180, "degrees"));
  s.max_pitch_deg = map.number("max_pitch_deg", NumberRule::between(0, 89, "degrees"));
  s.margin = map.number("margin", NumberRule::positive("metres"));
  s.pipeline.camera_file = map.string("camera_file");
  s.pipeline.noise = map.string("noise");
  s.pipeline.noise_config = map.string("noise_config");
  s.pipeline.perception_config = map.string("perception_config");
  s.pipeline.detection_config = map.string("detection_config");
  return s;  // the tallies and the scene's name are results, not settings
}

}  // namespace sfnn::experiment
