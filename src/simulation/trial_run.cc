#include "simulation/trial_run.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <optional>
#include <sstream>
#include <vector>

#include "core/files.h"
#include "core/format.h"
#include "core/yaml_writer.h"
#include "render/image_io.h"
#include "render/snapshot.h"
#include "robot/kinematics.h"
#include "simulation/pictures.h"
#include "simulation/simulated_episode.h"
#include "simulation/view_report.h"

namespace sfnn::experiment {
namespace {

std::string path_in(const std::string& dir, const std::string& name) {
  return (std::filesystem::path(dir) / name).string();
}

std::string scan_name(int scan) {
  char text[32];
  std::snprintf(text, sizeof text, "scan_%02d", scan);
  return text;
}

}  // namespace

const NameTable<Snapshots>& snapshot_choices() {
  static const NameTable<Snapshots> kNames = {
      {"none", Snapshots::kNone}, {"last", Snapshots::kLast}, {"all", Snapshots::kAll}};
  return kNames;
}

const char* to_string(Snapshots snapshots) {
  return name_of(snapshot_choices(), snapshots).c_str();
}

int TrialRun::collisions() const {
  int n = 0;
  for (const MoveAudit& m : moves) n += m.collision;
  return n;
}

int TrialRun::false_detections() const {
  int n = 0;
  for (const ScanTruth& t : truths) n += t.false_detection;
  return n;
}

TrialWorkspace::TrialWorkspace(const LoadedScenario& loaded, int threads_)
    : caster(loaded.scene.mesh),
      audit(loaded.model, loaded.scene.mesh, loaded.scene.truth),
      perception(loaded.perception, threads_),
      threads(threads_) {}

TrialRun run_trial(const LoadedScenario& loaded, const std::string& strategy, int start,
                   const robot::JointVector& q_start, std::uint64_t run_seed,
                   const TrialRunOptions& options) {
  TrialWorkspace workspace(loaded, options.threads);
  return run_trial(loaded, workspace, strategy, start, q_start, run_seed, options);
}

namespace {

// The pictures a trial writes as it goes: each scan's depth and planes (keep_scans), the
// third-person snapshots of every scan (all) or of the last one (last, kept until the trial
// ends), and their filmstrip.
class TrialPictures {
 public:
  TrialPictures(const LoadedScenario& loaded, TrialWorkspace& workspace,
                const SimulatedWorld& world, const TrialRunOptions& options)
      : loaded_(loaded), workspace_(workspace), world_(world), options_(options) {
    if (options.keep_scans || options.snapshots != Snapshots::kNone)
      ensure_directory(options.out_dir);
  }

  void on_scan(int scan, const sensor::Scan& measured, const perception::PlaneFrame& frame,
               const detection::FrameDetection& found) {
    if (options_.keep_scans) {
      const std::string base = path_in(options_.out_dir, scan_name(scan));
      const auto& k = measured.image.intrinsics;
      render::write_depth_png(measured.image, base + "_depth.png");
      render::write_depth_preview_png(measured.image, k.min_range, k.max_range,
                                      base + "_depth_preview.png");
      write_planes_png(measured.image, frame, found, base + "_planes.png");
    }
    if (options_.snapshots == Snapshots::kAll)
      film_.push_back(snapshot(scan, measured, frame, found));
    if (options_.snapshots == Snapshots::kLast) last_ = snapshot(scan, measured, frame, found);
  }

  // The snapshots as PNGs, captioned with the trial, and the filmstrip of them.
  void finish(const TrialRun& run) {
    if (last_) film_.push_back(std::move(*last_));
    for (std::size_t i = 0; i < film_.size(); ++i) {
      const int scan =
          options_.snapshots == Snapshots::kLast ? run.result.scans - 1 : static_cast<int>(i);
      render::write_rgb_png(
          film_[i].snapshot, film_[i].snapshot_width, film_[i].snapshot_height,
          {run.scenario + " " + run.variant + " start " + std::to_string(run.start),
           film_[i].caption},
          path_in(options_.out_dir, "snapshot_" + scan_name(scan).substr(5) + ".png"));
    }
    if (!film_.empty()) {
      const auto& k = loaded_.intrinsics;
      render::write_filmstrip_png(film_, k.min_range, k.max_range, 320,
                                  path_in(options_.out_dir, "filmstrip.png"));
    }
  }

 private:
  render::FilmstripFrame snapshot(int scan, const sensor::Scan& measured,
                                  const perception::PlaneFrame& frame,
                                  const detection::FrameDetection& found) const {
    render::FilmstripFrame f;
    f.snapshot = render_trial_snapshot(loaded_, workspace_.caster, world_.executed(),
                                       measured.image, frame, found);
    f.snapshot_width = snapshot_k_.width;
    f.snapshot_height = snapshot_k_.height;
    f.depth = measured.image;
    f.caption = "scan " + std::to_string(scan + 1) + ": tunnel " +
                detection::to_string(found.tunnel.status) + ", manhole " +
                detection::to_string(found.manhole.status) + ", " +
                std::to_string(frame.planes.size()) + " planes";
    return f;
  }

  const LoadedScenario& loaded_;
  TrialWorkspace& workspace_;
  const SimulatedWorld& world_;
  const TrialRunOptions& options_;
  const sensor::Intrinsics snapshot_k_ = snapshot_intrinsics();
  std::vector<render::FilmstripFrame> film_;
  std::optional<render::FilmstripFrame> last_;
};

}  // namespace

TrialRun run_trial(const LoadedScenario& loaded, TrialWorkspace& workspace,
                   const std::string& strategy, int start, const robot::JointVector& q_start,
                   std::uint64_t run_seed, const TrialRunOptions& options) {
  if (!options.out_dir.empty()) prepare_trial_folder(options.out_dir);
  SimulatedEpisode trial(loaded, workspace, strategy, run_seed, options);
  std::unique_ptr<TrialPictures> pictures;
  trial.on_world = [&](SimulatedWorld& world) {
    pictures = std::make_unique<TrialPictures>(loaded, workspace, world, options);
    world.on_scan = [&pictures](int scan, const sensor::Scan& /*ideal*/,
                                const sensor::Scan& measured, const perception::PlaneFrame& frame,
                                const detection::FrameDetection& found) {
      pictures->on_scan(scan, measured, frame, found);
    };
  };
  trial.reset(start, q_start);
  while (!trial.episode().done()) trial.step_strategy();
  TrialRun run = trial.run();
  std::unique_ptr<mapping::OccupancyMap> map = trial.episode().take_map();
  if (options.save_map && map) {
    ensure_directory(options.out_dir);
    write_text_file(path_in(options.out_dir, "map.ply"), map->ply(true));
  }
  if (options.spare_map) *options.spare_map = std::move(map);
  pictures->finish(run);
  return run;
}

std::string steps_csv(const TrialRun& run) {
  std::ostringstream csv;
  const int dof = static_cast<int>(run.q_start.size());
  csv << "scan";
  for (int j = 1; j <= dof; ++j) csv << ",q" << j << "_deg";
  csv << ",camera_x,camera_y,camera_z,forward_x,forward_y,forward_z,score,backtracked";
  for (int v = 0; v < exploration::kVerdicts; ++v) {
    csv << ",candidates_" << exploration::to_string(static_cast<exploration::Verdict>(v));
  }
  csv << ",planes,tunnel,manhole,manhole_centre_known,move_collision,move_min_distance,"
         "tunnel_visible,tunnel_correct,manhole_visible,manhole_correct\n";
  for (const exploration::StepRecord& s : run.result.steps) {
    csv << s.scan;
    for (const double d : robot::q_to_degrees(s.q)) csv << ',' << format_significant(d);
    const Vec3 p = s.X_WC.translation();
    const Vec3 f = s.X_WC.linear().col(2);
    csv << ',' << format_significant(p.x()) << ',' << format_significant(p.y()) << ','
        << format_significant(p.z()) << ',' << format_significant(f.x()) << ','
        << format_significant(f.y()) << ',' << format_significant(f.z()) << ','
        << format_significant(s.score) << ',' << s.backtracked;
    for (const int n : s.verdicts) csv << ',' << n;
    csv << ',' << s.planes << ',' << detection::to_string(s.found.tunnel.status) << ','
        << detection::to_string(s.found.manhole.status) << ',' << s.manhole_centre.has_value();
    const MoveAudit* move = nullptr;
    for (const MoveAudit& m : run.moves) {
      if (m.to_scan == s.scan) move = &m;
    }
    csv << ',' << (move ? std::to_string(move->collision) : "") << ','
        << (move ? format_significant(move->min_distance) : "");
    const ScanTruth* truth = s.scan < static_cast<int>(run.truths.size())
                                 ? &run.truths[static_cast<std::size_t>(s.scan)]
                                 : nullptr;
    if (truth) {
      csv << ',' << truth->score.visibility.tunnel << ',' << truth->tunnel_correct << ','
          << (truth->score.visibility.manhole >= 0) << ',' << truth->manhole_correct;
    } else {
      csv << ",,,,";
    }
    csv << '\n';
  }
  return csv.str();
}

std::string candidates_csv(const TrialRun& run) {
  std::ostringstream csv;
  const int dof = static_cast<int>(run.q_start.size());
  csv << "scan,candidate,around,joint,sign";
  for (int j = 1; j <= dof; ++j) csv << ",q" << j << "_deg";
  csv << ",objective,gain,verdict,motion_checked\n";
  const auto rows = [&csv](int scan, const std::vector<exploration::Candidate>& candidates) {
    for (std::size_t i = 0; i < candidates.size(); ++i) {
      const exploration::Candidate& c = candidates[i];
      csv << scan << ',' << i << ',' << c.around << ','
          << (c.joint >= 0 ? std::to_string(c.joint + 1) : "") << ','
          << (c.joint >= 0 ? std::to_string(c.sign) : "");
      for (const double d : robot::q_to_degrees(c.q)) csv << ',' << format_significant(d);
      csv << ',' << format_significant(c.objective) << ',' << format_significant(c.gain) << ','
          << exploration::to_string(c.verdict) << ',' << c.motion_checked << '\n';
    }
  };
  for (const exploration::StepRecord& s : run.result.steps) rows(s.scan, s.candidates);
  // The choice that found nothing, for the scan that was never taken.
  rows(run.result.scans, run.result.last_candidates);
  return csv.str();
}

std::string timing_csv(const TrialRun& run) {
  std::ostringstream csv;
  csv << "scan,choose_ms,move_ms,scan_ms,perception_ms,detection_ms,mapping_ms\n";
  for (const exploration::StepRecord& s : run.result.steps) {
    const exploration::StepTimes& t = s.times;
    csv << s.scan << ',' << format_significant(t.choose) << ',' << format_significant(t.move) << ','
        << format_significant(t.scan) << ',' << format_significant(t.perception) << ','
        << format_significant(t.detection) << ',' << format_significant(t.mapping) << '\n';
  }
  return csv.str();
}

namespace {

// What the simulator's audit and the scoring saw over the trial (never what the strategy saw).
void write_ground_truth(YamlWriter& out, const TrialRun& run, const Scenario& s) {
  out.key("ground_truth").begin_map();
  out.key("start_in_contact").value(run.start_audit.in_contact());
  out.key("collisions").value(run.collisions());
  out.key("moves").value(static_cast<int>(run.moves.size()));
  double nearest = std::numeric_limits<double>::infinity();
  for (const MoveAudit& m : run.moves) nearest = std::min(nearest, m.min_distance);
  out.key("min_distance_m").value(nearest);
  out.key("contacts").begin_list();
  for (const MoveAudit& m : run.moves) {
    if (m.collision) out.value("before scan " + std::to_string(m.to_scan) + ": " + m.contact);
  }
  out.end_list();
  out.key("false_detections").value(run.false_detections());
  int first_visible = -1, first_correct = -1;
  for (std::size_t i = 0; i < run.truths.size(); ++i) {
    const ScanTruth& t = run.truths[i];
    const bool visible = (s.stop_on.tunnel && t.score.visibility.tunnel) ||
                         (s.stop_on.manhole && t.score.visibility.manhole >= 0);
    const bool correct =
        (s.stop_on.tunnel && t.tunnel_correct) || (s.stop_on.manhole && t.manhole_correct);
    if (visible && first_visible < 0) first_visible = static_cast<int>(i);
    if (correct && first_correct < 0) first_correct = static_cast<int>(i);
  }
  out.key("first_scan_showing_feature").value(first_visible);
  out.key("first_correct_detection").value(first_correct);
  out.end_map();
}

void write_exploration(YamlWriter& out, const Scenario& s) {
  const auto& e = s.exploration;
  out.key("exploration").begin_map();
  out.key("delta_q_deg").value(e.delta_q_deg);
  out.key("objective").value(e.objective);
  out.key("plane_set").value(e.merge_planes ? "merged" : "latest");
  out.key("map_resolution").value(s.map.resolution);
  out.key("prior_free").begin_map();
  out.key("start_margin").value(s.start_margin);
  out.key("boxes").value(static_cast<int>(s.free_boxes.size()));
  out.end_map();
  out.end_map();
}

}  // namespace

std::string trial_yaml(const TrialRun& run, const LoadedScenario& loaded) {
  const Scenario& s = loaded.scenario;
  YamlWriter out;
  out.begin_map().key("trial").begin_map();
  out.key("scenario").value(run.scenario).key("scenario_file").value(s.source);
  out.key("scene").value(run.scene).key("base").value(s.base);
  out.key("strategy").value(run.strategy);
  out.key("start").value(run.start);
  // Degrees back from radians carry a last-bit residue (-52.00000000000001): round it off.
  std::vector<double> q_start_deg = robot::q_to_degrees(run.q_start);
  for (double& d : q_start_deg) d = std::round(d * 1e9) / 1e9;
  out.key("q_start_deg").numbers(q_start_deg);
  out.key("seed").value(std::to_string(run.seed));
  out.key("c_max").value(s.c_max);
  out.key("scans").value(run.result.scans);
  out.key("found").value(run.result.found.empty() ? std::string("none") : run.result.found);
  out.key("end").value(exploration::to_string(run.result.end));
  if (!run.result.failure.empty()) out.key("failure").value(run.result.failure);
  if (run.result.end == exploration::TrialEnd::kNoCandidate ||
      run.result.end == exploration::TrialEnd::kStrategyFailed) {
    out.key("last_candidates").begin_map();
    for (const auto& [name, verdict] : exploration::verdicts()) {
      out.key(name).value(run.result.last_verdicts[static_cast<std::size_t>(verdict)]);
    }
    out.end_map();
  }
  write_ground_truth(out, run, s);
  write_exploration(out, s);
  out.key("map_cells").begin_map();
  for (const auto& [name, state] : mapping::cell_states()) {
    out.key(name).value(static_cast<std::int64_t>(run.result.map_counts[static_cast<int>(state)]));
  }
  out.end_map();
  out.end_map().end_map();
  return out.str();
}

void prepare_trial_folder(const std::string& dir) {
  // record.csv is the Table II runner's manifest of a trial, trial.yaml the trial's own.
  prepare_output_folder(dir, {"record.csv", "trial.yaml"},
                        {"steps.csv", "candidates.csv", "timing.csv", "map.ply", "filmstrip.png",
                         "scan_*", "snapshot_*"});
}

void write_trial(const TrialRun& run, const LoadedScenario& loaded, const std::string& dir) {
  ensure_directory(dir);
  write_text_file(path_in(dir, "steps.csv"), steps_csv(run));
  write_text_file(path_in(dir, "candidates.csv"), candidates_csv(run));
  write_text_file(path_in(dir, "timing.csv"), timing_csv(run));
  write_text_file(path_in(dir, "trial.yaml"), trial_yaml(run, loaded));  // last: it finished
}

}  // namespace sfnn::experiment
