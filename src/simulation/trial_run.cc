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
#include "simulation/trial_files.h"
#include "simulation/view_files.h"

namespace sfnn::experiment {
namespace {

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
      write_depth_pictures(measured.image, base + "_");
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

}  // namespace sfnn::experiment
