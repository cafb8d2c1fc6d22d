#pragma once

// How a scenario's start poses are made: its `starts:` map. The simulator may use ground truth
// to set a trial up, and does so here (the audit keeps every start free, the tunnel's walls keep
// the camera inside, the scoring confirms a detecting view); the robot is told none of it.
//
//   uniform       uniform draws in the joint limits, in whole degrees, kept when the moving links
//                 keep `clearance` from the steel, the camera is `camera_inside` within the
//                 tunnel, and the start's ideal scan does not show the feature the scenario stops
//                 on.
//   near_feature  a pose drawn as uniform's whose ideal scan does show the feature (the detector
//                 finds it and the scoring calls it correct), then `steps` random moves of
//                 Algorithm 1 (one joint +-delta_q, never back to a pose of the walk), each audited
//                 free along the motion with the camera inside; kept when the end keeps the
//                 clearance and its scan does not show the feature. So `steps` bounds the start's
//                 distance to a detecting view in Algorithm 1's own moves: the walk back is one.
//   listed        the poses given, in degrees.
//
// Each start can also be measured: the fewest Algorithm 1 moves (audited free, camera inside) to
// a pose whose ideal scan shows the feature, by a breadth-first search bounded at
// `difficulty_depth`.

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/config.h"
#include "core/name_table.h"
#include "robot/robot_model.h"

namespace sfnn::experiment {

enum class StartProtocolKind { kUniform, kNearFeature, kListed };
const NameTable<StartProtocolKind>& start_protocols();
const char* to_string(StartProtocolKind kind);

// The deepest difficulty search a scenario may ask for: each level multiplies the views by the
// moves of Algorithm 1 (14 for 7 joints).
inline constexpr int kMaxDifficultyDepth = 3;

struct StartProtocol {
  StartProtocolKind kind = StartProtocolKind::kUniform;
  int count = 20;              // uniform, near_feature
  double clearance = 0.02;     // m, of the moving links from the steel at the start
  double camera_inside = 0.1;  // m, of the camera from the tunnel's walls
  int max_draws = 20000;       // uniform draws per start
  struct NearFeature {
    int steps = 0;  // k; 0 when not given (required for near_feature)
    // Uniform draws for the detecting poses of one start: 4 times the most a shipped start
    // needs (lab_c's start 6, 2548; girder_b's at most 1455), so that a scene where no pose
    // shows the feature is refused after about 2 minutes of views, not searched for ever.
    int max_draws = 10000;
    int max_walks = 200;  // walks from one detecting pose before another is drawn
  } near_feature;
  // Bound of the breadth-first search for each start's difficulty, at most
  // kMaxDifficultyDepth; 0: not measured.
  int difficulty_depth = 0;
  std::vector<std::vector<double>> poses_deg;  // listed

  int start_count() const {
    return kind == StartProtocolKind::kListed ? static_cast<int>(poses_deg.size()) : count;
  }
};

// Reads a scenario's `starts:` map; every error names the file, line and key.
StartProtocol read_start_protocol(const ConfigNode& node);

// One start as its protocol made it.
struct StartPose {
  // The pose in degrees as the protocol made it (whole degrees but for listed poses) and in
  // radians, q = q_from_degrees(q_deg), so that a start read back from its file is the same.
  std::vector<double> q_deg;
  robot::JointVector q;
  StartProtocolKind protocol = StartProtocolKind::kUniform;
  int steps = 0;                                  // near_feature's k, else 0
  std::optional<std::vector<double>> source_deg;  // near_feature: the detecting pose walked from
  int draws = 0;  // uniform draws it took (the source's, near_feature)
  int walks = 0;  // near_feature: walks tried from its sources
  // Fewest Algorithm 1 moves to a detecting pose: kNotMeasured, 1..depth, or depth + 1 for
  // "more than depth".
  static constexpr int kNotMeasured = -1;
  int difficulty = kNotMeasured;
  int difficulty_depth = 0;
  int difficulty_views =
      0;                 // poses the search looked at (rendered, or ruled out by the view bounds)
  double draw_ms = 0.0;  // wall-clock time to make it
  double difficulty_ms = 0.0;

  // "" (not measured), "1", "2", or ">2" past the bound.
  std::string difficulty_text() const;
};

// starts/<map>.csv of a run, a row per start: its index, protocol and k, the pose (degrees), the
// detecting pose it walked from (degrees joined by ';', "" for none), the search's bound and the
// difficulty it found, and the draws, walks and views it took. Byte-identical for the same
// scenario and seed (no times: those go to the run's timing.csv).
std::string starts_csv(const std::vector<StartPose>& starts, int dof);
// Parses what starts_csv wrote; throws DataError naming `file` and the line.
std::vector<StartPose> read_starts_csv(const std::string& text, const std::string& file, int dof);

struct LoadedScenario;

// What making starts keeps from one start to the next, safe to share between threads:
// near_feature's detecting poses, drawn once for every k (start i of a scenario walks from the
// detecting poses of start i's own stream, whatever its k, so a run with several k draws each of
// them once), and each thread's simulator checks of each scenario (the audit's Bullet world, the
// ray caster and the perception, which take a while to build).
class StartCache {
 public:
  StartCache();
  ~StartCache();
  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
  friend struct StartCacheAccess;
};

// Start `index` of the scenario by its protocol, each index from its own random streams, so any
// one can be made alone; with a cache or without, the same start. Throws UsageError for an index
// out of range, DataError (naming the scenario, its base and the feature) when the protocol's
// draws are spent without a start.
StartPose start_pose(const LoadedScenario& loaded, int index, StartCache* cache = nullptr);

// The start's difficulty by the scenario's difficulty_depth (nothing when it is 0).
void measure_difficulty(const LoadedScenario& loaded, StartPose& start,
                        StartCache* cache = nullptr);

}  // namespace sfnn::experiment
