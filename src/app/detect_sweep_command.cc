// `sfnn-bench detect-sweep`: N random views from inside a scene's tunnel through perception and
// both detectors; precision, recall, error and timing tables against the ground truth.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <sstream>

#include "app/commands.h"
#include "app/detect_output.h"
#include "app/options.h"
#include "core/error.h"
#include "core/files.h"
#include "core/log.h"
#include "core/random.h"
#include "core/yaml_writer.h"
#include "perception/perception.h"
#include "sensor/ray_caster.h"

namespace sfnn::app {
namespace {

struct SweepArgs {
  std::string scene_file;
  std::string out_dir;
  int views = 0;
  double max_pitch_deg = 30.0;
  double max_yaw_deg = 180.0;
  double margin = 0.2;
  SensorOptions sensor;
  PipelineOptions pipeline;
};

// One view's outcome.
struct ViewRecord {
  world::View view;
  std::size_t planes = 0;
  double perception_ms = 0.0;
  double detection_ms = 0.0;
  perception::PerceptionTimes times;
  detection::FrameDetection found;
  FrameScores scores;
};

// Eye uniform in the tunnel shrunk by `margin` (and `margin` from its ends and from any manhole
// plate), looking up or down the tunnel (equally likely) turned by a yaw uniform within
// +-max_yaw (180: any direction) and a pitch uniform within +-max_pitch. Simulator side: it may
// use the ground truth.
world::View random_view(const world::Scene& scene, const SweepArgs& args, Rng& rng) {
  const world::GtTunnel& t = *scene.truth.tunnel;
  const Vec3 height_axis = t.axis.cross(t.width_axis).normalized();
  const Vec3 start = t.centre - 0.5 * t.length * t.axis;
  world::View view;
  for (;;) {
    const double s = rng.uniform(args.margin, t.length - args.margin);
    const double y = rng.uniform(-0.5 * t.width + args.margin, 0.5 * t.width - args.margin);
    const double z = rng.uniform(-0.5 * t.height + args.margin, 0.5 * t.height - args.margin);
    view.eye = start + s * t.axis + y * t.width_axis + z * height_axis;
    bool clear = true;
    for (const auto& m : scene.truth.manholes) {
      if (std::abs(m.normal.dot(view.eye - m.centre)) < args.margin) clear = false;
    }
    if (clear) break;
  }
  const double yaw = (rng.bernoulli(0.5) ? 0.0 : kPi) +
                     deg_to_rad(rng.uniform(-args.max_yaw_deg, args.max_yaw_deg));
  const double pitch = deg_to_rad(rng.uniform(-args.max_pitch_deg, args.max_pitch_deg));
  const Vec3 direction = std::cos(pitch) * (std::cos(yaw) * t.axis + std::sin(yaw) * t.width_axis) +
                         std::sin(pitch) * height_axis;
  view.target = view.eye + direction;
  return view;
}

struct Stats {
  std::size_t count = 0;
  double mean = 0, median = 0, p95 = 0, max = 0;
};

Stats stats_of(std::vector<double> values) {
  Stats s;
  s.count = values.size();
  if (values.empty()) return s;
  std::sort(values.begin(), values.end());
  double sum = 0;
  for (const double v : values) sum += v;
  s.mean = sum / values.size();
  const auto at = [&values](double q) {
    const double pos = q * (values.size() - 1);
    const auto lo = static_cast<std::size_t>(std::floor(pos));
    const auto hi = std::min(lo + 1, values.size() - 1);
    return values[lo] + (pos - lo) * (values[hi] - values[lo]);
  };
  s.median = at(0.5);
  s.p95 = at(0.95);
  s.max = values.back();
  return s;
}

std::string fmt(double v) {
  char text[64];
  std::snprintf(text, sizeof text, "%.6g", v);
  return text;
}

// Precision and recall of one feature.
struct Tally {
  std::size_t views = 0, visible = 0, found = 0, true_positives = 0, false_positives = 0;
  std::size_t visible_found_correct = 0;
  double precision() const {
    return found ? static_cast<double>(true_positives) / found : std::nan("");
  }
  double recall() const {
    return visible ? static_cast<double>(visible_found_correct) / visible : std::nan("");
  }
};

void run_sweep(const SweepArgs& args) {
  const world::Scene scene = world::load_scene(args.scene_file);
  if (!scene.truth.tunnel) {
    throw UsageError("scene '" + scene.name +
                     "' has no tunnel in its ground truth: detect-sweep "
                     "draws its views inside the tunnel");
  }
  const auto& t = *scene.truth.tunnel;
  if (t.width <= 2 * args.margin || t.height <= 2 * args.margin || t.length <= 2 * args.margin) {
    throw UsageError("--margin " + fmt(args.margin) + " leaves no room inside the tunnel");
  }
  const sensor::Intrinsics intrinsics = args.sensor.intrinsics();
  const auto noise = args.sensor.noise_model();
  const detection::DetectionParams detection_params = args.pipeline.detection();
  perception::Perception perception(args.pipeline.perception(), args.sensor.threads);
  const sensor::RayCaster caster(scene.mesh);

  std::vector<ViewRecord> records(static_cast<std::size_t>(args.views));
  const std::uint64_t base = derive_seed(args.sensor.seed, {"detect-sweep", scene.name});
  for (int i = 0; i < args.views; ++i) {
    ViewRecord& r = records[i];
    Rng rng(derive_seed(base, static_cast<std::uint64_t>(2 * i)));
    r.view = random_view(scene, args, rng);
    sensor::Scan scan =
        caster.render(intrinsics, look_at(r.view.eye, r.view.target), args.sensor.threads);
    noise->apply(scan, derive_seed(base, static_cast<std::uint64_t>(2 * i + 1)));
    const perception::PlaneFrame frame = perception.process(scan.image);
    r.found = detection::detect(frame, detection_params);
    r.scores = score_frame(scan, scene, r.found);
    r.planes = frame.planes.size();
    r.times = frame.times;
    r.perception_ms = frame.times.total;
    r.detection_ms = r.found.times.tunnel + r.found.times.manhole;
  }

  Tally tunnel, manhole;
  std::size_t candidates = 0;
  std::ostringstream views_csv;
  views_csv << "view,eye_x,eye_y,eye_z,target_x,target_y,target_z,planes,tunnel_visible,"
               "tunnel_found,tunnel_correct,tunnel_width,tunnel_height,tunnel_size_error,"
               "tunnel_axis_error_deg,tunnel_centre_error,manhole_visible,manhole_status,"
               "manhole_correct,manhole_size_error,manhole_centre_error,manhole_axis_error_deg\n";
  std::vector<double> t_size, t_axis, t_centre, m_size, m_axis, m_centre, m_candidate_centre;
  std::vector<double> ms_cloud, ms_normals, ms_planes, ms_area, ms_perception, ms_tunnel,
      ms_manhole, ms_total;
  for (std::size_t i = 0; i < records.size(); ++i) {
    const ViewRecord& r = records[i];
    const auto& s = r.scores;
    const auto& tf = r.found.tunnel;
    const auto& mf = r.found.manhole;
    ++tunnel.views;
    ++manhole.views;
    tunnel.visible += s.visibility.tunnel;
    manhole.visible += s.visibility.manhole >= 0;
    if (tf.found) {
      ++tunnel.found;
      s.tunnel.correct ? ++tunnel.true_positives : ++tunnel.false_positives;
      if (s.tunnel.correct && s.visibility.tunnel) ++tunnel.visible_found_correct;
      t_size.push_back(s.tunnel.size_error);
      t_axis.push_back(rad_to_deg(s.tunnel.axis_angle_error));
      t_centre.push_back(s.tunnel.centre_error);
    }
    if (mf.found()) {
      ++manhole.found;
      const bool correct = s.manhole_scored && s.manhole.correct;
      correct ? ++manhole.true_positives : ++manhole.false_positives;
      if (correct && s.visibility.manhole >= 0) ++manhole.visible_found_correct;
      if (s.manhole_scored) {
        m_size.push_back(s.manhole.size_error);
        m_axis.push_back(rad_to_deg(s.manhole.axis_angle_error));
        m_centre.push_back(s.manhole.centre_error);
      }
    } else if (mf.has_centre()) {
      ++candidates;
      if (s.manhole_scored) m_candidate_centre.push_back(s.manhole.centre_error);
    }
    ms_cloud.push_back(r.times.cloud);
    ms_normals.push_back(r.times.normals);
    ms_planes.push_back(r.times.planes);
    ms_area.push_back(r.times.area);
    ms_perception.push_back(r.perception_ms);
    ms_tunnel.push_back(r.found.times.tunnel);
    ms_manhole.push_back(r.found.times.manhole);
    ms_total.push_back(r.perception_ms + r.detection_ms);
    const auto& e = r.view.eye;
    const auto& g = r.view.target;
    views_csv << i << ',' << fmt(e.x()) << ',' << fmt(e.y()) << ',' << fmt(e.z()) << ','
              << fmt(g.x()) << ',' << fmt(g.y()) << ',' << fmt(g.z()) << ',' << r.planes << ','
              << s.visibility.tunnel << ',' << tf.found << ',' << (tf.found && s.tunnel.correct)
              << ',' << (tf.found ? fmt(tf.width) : "") << ',' << (tf.found ? fmt(tf.height) : "")
              << ',' << (tf.found ? fmt(s.tunnel.size_error) : "") << ','
              << (tf.found ? fmt(rad_to_deg(s.tunnel.axis_angle_error)) : "") << ','
              << (tf.found ? fmt(s.tunnel.centre_error) : "") << ',' << (s.visibility.manhole >= 0)
              << ',' << detection::to_string(mf.status) << ','
              << (mf.found() && s.manhole_scored && s.manhole.correct) << ','
              << (s.manhole_scored ? fmt(s.manhole.size_error) : "") << ','
              << (s.manhole_scored ? fmt(s.manhole.centre_error) : "") << ','
              << (s.manhole_scored ? fmt(rad_to_deg(s.manhole.axis_angle_error)) : "") << '\n';
  }

  std::ostringstream pr;
  pr << "feature,views,visible,found,true_positives,false_positives,precision,recall\n";
  for (const auto& [name, tally] : {std::pair{"tunnel", tunnel}, std::pair{"manhole", manhole}}) {
    pr << name << ',' << tally.views << ',' << tally.visible << ',' << tally.found << ','
       << tally.true_positives << ',' << tally.false_positives << ',' << fmt(tally.precision())
       << ',' << fmt(tally.recall()) << '\n';
  }
  std::ostringstream errors;
  errors << "feature,metric,unit,count,mean,median,p95,max\n";
  const auto error_row = [&errors](const char* feature, const char* metric, const char* unit,
                                   const std::vector<double>& values) {
    const Stats s = stats_of(values);
    errors << feature << ',' << metric << ',' << unit << ',' << s.count << ',' << fmt(s.mean) << ','
           << fmt(s.median) << ',' << fmt(s.p95) << ',' << fmt(s.max) << '\n';
  };
  error_row("tunnel", "size_error", "fraction", t_size);
  error_row("tunnel", "axis_angle_error", "deg", t_axis);
  error_row("tunnel", "centre_error", "m", t_centre);
  error_row("manhole", "size_error", "fraction", m_size);
  error_row("manhole", "axis_angle_error", "deg", m_axis);
  error_row("manhole", "centre_error", "m", m_centre);
  error_row("manhole_candidate", "centre_error", "m", m_candidate_centre);
  std::ostringstream timing;
  timing << "stage,mean_ms,median_ms,p95_ms,max_ms\n";
  const auto timing_row = [&timing](const char* stage, const std::vector<double>& values) {
    const Stats s = stats_of(values);
    timing << stage << ',' << fmt(s.mean) << ',' << fmt(s.median) << ',' << fmt(s.p95) << ','
           << fmt(s.max) << '\n';
  };
  timing_row("cloud", ms_cloud);
  timing_row("normals", ms_normals);
  timing_row("planes", ms_planes);
  timing_row("area", ms_area);
  timing_row("perception", ms_perception);
  timing_row("tunnel_detector", ms_tunnel);
  timing_row("manhole_detector", ms_manhole);
  timing_row("total", ms_total);

  YamlWriter summary;
  summary.begin_map().key("detect_sweep").begin_map();
  summary.key("scene").value(scene.name).key("scene_file").value(args.scene_file);
  summary.key("views")
      .value(args.views)
      .key("seed")
      .value(static_cast<std::int64_t>(args.sensor.seed));
  summary.key("noise").value(noise->name());
  summary.key("max_yaw_deg").value(args.max_yaw_deg);
  summary.key("max_pitch_deg").value(args.max_pitch_deg).key("margin").value(args.margin);
  for (const auto& [name, tally] : {std::pair{"tunnel", tunnel}, std::pair{"manhole", manhole}}) {
    summary.key(name).begin_map();
    summary.key("visible").value(static_cast<std::int64_t>(tally.visible));
    summary.key("found").value(static_cast<std::int64_t>(tally.found));
    summary.key("true_positives").value(static_cast<std::int64_t>(tally.true_positives));
    summary.key("false_positives").value(static_cast<std::int64_t>(tally.false_positives));
    summary.key("precision").value(tally.precision()).key("recall").value(tally.recall());
    summary.end_map();
  }
  summary.key("manhole_candidates").value(static_cast<std::int64_t>(candidates));
  summary.end_map().end_map();

  ensure_directory(args.out_dir);
  const auto path = [&args](const char* name) {
    return (std::filesystem::path(args.out_dir) / name).string();
  };
  write_text_file(path("views.csv"), views_csv.str());
  write_text_file(path("precision_recall.csv"), pr.str());
  write_text_file(path("errors.csv"), errors.str());
  write_text_file(path("timing.csv"), timing.str());
  write_text_file(path("sweep.yaml"), summary.str());

  char line[256];
  for (const auto& [name, tally] : {std::pair{"tunnel", tunnel}, std::pair{"manhole", manhole}}) {
    std::snprintf(line, sizeof line,
                  "%s: %s %zu views, %zu visible, %zu found (%zu true, %zu false): precision %.3f, "
                  "recall %.3f",
                  scene.name.c_str(), name, tally.views, tally.visible, tally.found,
                  tally.true_positives, tally.false_positives, tally.precision(), tally.recall());
    log_info(line);
  }
  std::snprintf(line, sizeof line, "%s: perception + detection median %.1f ms a frame -> %s",
                scene.name.c_str(), stats_of(ms_total).median, args.out_dir.c_str());
  log_info(line);
}

}  // namespace

void add_detect_sweep_command(CLI::App& app) {
  auto args = std::make_shared<SweepArgs>();
  CLI::App* command =
      app.add_subcommand("detect-sweep",
                         "Detect from N random views inside a scene's tunnel; write precision, "
                         "recall, error and timing tables");
  command->add_option("--scene", args->scene_file, "Scene YAML (scenes/*.yaml)")->required();
  command->add_option("--views", args->views, "Number of random views")
      ->required()
      ->check(CLI::PositiveNumber);
  command->add_option("--out", args->out_dir, "Output folder")->required();
  command
      ->add_option("--max-yaw-deg", args->max_yaw_deg,
                   "Views turn from up or down the tunnel by at most this much (default 180: "
                   "any direction)")
      ->check(CLI::Range(0.0, 180.0));
  command
      ->add_option("--max-pitch-deg", args->max_pitch_deg,
                   "Views pitch up or down by at most this much (default 30)")
      ->check(CLI::Range(0.0, 89.0));
  command
      ->add_option(
          "--margin", args->margin,
          "Eyes keep this far from the walls, the ends and manhole plates, m (default 0.2)")
      ->check(CLI::PositiveNumber);
  args->sensor.add_to(*command);
  args->pipeline.add_to(*command);
  command->callback([args] { run_sweep(*args); });
}

}  // namespace sfnn::app
