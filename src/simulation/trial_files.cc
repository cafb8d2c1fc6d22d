#include "simulation/trial_files.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <sstream>
#include <vector>

#include "core/files.h"
#include "core/format.h"
#include "core/yaml_writer.h"
#include "robot/kinematics.h"

namespace sfnn::experiment {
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
  out.key("start_margin").value(s.prior_free.start_margin);
  out.key("boxes").value(static_cast<int>(s.prior_free.boxes.size()));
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
