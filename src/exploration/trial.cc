#include "exploration/trial.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/timer.h"
#include "perception/perception.h"
#include "perception/plane_set.h"
#include "robot/ellipsoids.h"
#include "robot/kinematics.h"

namespace sfnn::exploration {
namespace {

double ms_since(const Stopwatch& clock) { return clock.seconds() * 1e3; }

std::array<int, kVerdicts> count_verdicts(const std::vector<Candidate>& candidates) {
  std::array<int, kVerdicts> counts{};
  for (const Candidate& c : candidates) ++counts[static_cast<std::size_t>(c.verdict)];
  return counts;
}

using PriorFilter = std::function<bool(const mapping::OccupancyMap&, const mapping::CellIndex&)>;

// The cells inside the moving links' ellipsoids at `q`, grown by `margin`, become free: the
// robot's body is there (the base footpad is left out: it stands in its surface).
void free_body(mapping::OccupancyMap& map, const robot::RobotModel& model, const Pose& X_WB,
               const robot::JointVector& q, double margin, const PriorFilter& keep) {
  const std::vector<Pose> X_WL = robot::link_poses(model, X_WB, q);
  for (const robot::Ellipsoid& e : model.ellipsoids()) {
    if (e.link == 0) continue;
    const Pose& X = X_WL[static_cast<std::size_t>(e.link)];
    const Vec3 grown = e.semi_axes + Vec3::Constant(margin);
    const Mat3 A = grown.cwiseInverse().asDiagonal() * X.linear().transpose();
    const Vec3 centre = X * e.centre;
    const Vec3 half = (X.linear() * grown.asDiagonal()).rowwise().norm();
    map.mark_free(Eigen::AlignedBox3d(centre - half, centre + half), [&](const Vec3& p) {
      return (A * (p - centre)).squaredNorm() < 1.0 && (!keep || keep(map, map.cell_of(p)));
    });
  }
}

}  // namespace

std::unique_ptr<mapping::OccupancyMap> initial_map(const TrialSetup& setup) {
  const robot::RobotModel& model = *setup.model;
  std::unique_ptr<mapping::OccupancyMap> map;
  if (setup.spare_map && *setup.spare_map &&
      (*setup.spare_map)->same_grid(setup.map_bounds, setup.map)) {
    map = std::move(*setup.spare_map);
    map->clear();
  } else {
    if (setup.spare_map) setup.spare_map->reset();  // not two grids at once
    map = std::make_unique<mapping::OccupancyMap>(setup.map_bounds, setup.map);
  }
  const PriorFilter& keep = setup.prior_is_free;
  free_body(*map, model, setup.X_WB, setup.start, setup.start_margin, keep);
  if (setup.swept_from) {
    // Poses no more than half the margin apart at any robot point (and at least half a cell):
    // their grown bodies overlap, so the union covers the sweep grown by three quarters of it.
    const robot::JointVector& from = *setup.swept_from;
    const double travel = robot::reach_per_joint(model).dot((setup.start - from).cwiseAbs());
    const double spacing = std::max(0.5 * map->resolution(), 0.5 * setup.start_margin);
    const int n = std::max(1, static_cast<int>(std::ceil(travel / spacing)));
    for (int k = 0; k < n; ++k) {
      free_body(*map, model, setup.X_WB, from + (static_cast<double>(k) / n) * (setup.start - from),
                setup.start_margin, keep);
    }
  }
  for (const Eigen::AlignedBox3d& box : setup.free_boxes) {
    map->mark_free(box, [&](const Vec3& p) { return !keep || keep(*map, map->cell_of(p)); });
  }
  return map;
}

const NameTable<TrialEnd>& trial_ends() {
  static const NameTable<TrialEnd> kNames = {{"found", TrialEnd::kFound},
                                             {"c_max", TrialEnd::kMaxScans},
                                             {"no_candidate", TrialEnd::kNoCandidate}};
  return kNames;
}

const char* to_string(TrialEnd end) { return name_of(trial_ends(), end).c_str(); }

namespace {

void check_setup(const TrialSetup& setup) {
  if (setup.model == nullptr) throw std::invalid_argument("run_trial: no robot model");
  const std::string problem = setup.exploration.check();
  if (!problem.empty()) throw std::invalid_argument("ExplorationParams: " + problem);
  if (setup.c_max < 1) throw std::invalid_argument("run_trial: c_max must be at least 1");
  const std::string limits = setup.model->check_q(setup.start);
  if (!limits.empty()) throw std::invalid_argument("run_trial: start pose: " + limits);
}

perception::PerceptionParams::PlaneSetParams plane_set_params(const TrialSetup& setup) {
  perception::PerceptionParams::PlaneSetParams params = setup.perception.plane_set;
  params.merge = setup.exploration.merge_planes;
  return params;
}

// Whether the scan found what ends the trial: the tunnel, the manhole.
using Found = std::pair<bool, bool>;

// One trial's state, from the start scan to its end: what the robot knows (map, planes, path,
// visited poses, the last manhole candidate and tunnel axis) and the parts that act on it.
class Trial {
 public:
  Trial(const TrialSetup& setup, RobotWorld& world)
      : setup_(setup),
        model_(*setup.model),
        world_(world),
        map_(initial_map(setup)),
        own_perception_(setup.reuse_perception ? nullptr
                                               : std::make_unique<perception::Perception>(
                                                     setup.perception, setup.threads)),
        perception_(setup.reuse_perception ? *setup.reuse_perception : *own_perception_),
        plane_set_(plane_set_params(setup)),
        safety_(model_, setup.X_WB, setup.exploration.safety, map_->resolution()),
        objective_(make_objective(setup.exploration.objective, setup.exploration.objectives)),
        strategy_(make_strategy(setup.strategy, setup.exploration)),
        gain_(setup.intrinsics, setup.exploration.gain.ray_stride),
        rng_(setup.strategy_seed),
        path_{setup.start} {
    visited_.add(setup.base, setup.start);
  }

  TrialResult run(std::unique_ptr<mapping::OccupancyMap>* map_out) {
    TrialResult result;
    StepRecord first;
    Found found = observe(setup_.start, 0, first);
    result.steps.push_back(std::move(first));
    result.scans = 1;
    for (;;) {
      if (found.first || found.second) {
        finish(TrialEnd::kFound, found, result);
        break;
      }
      if (result.scans >= setup_.c_max) {
        finish(TrialEnd::kMaxScans, found, result);
        break;
      }
      StepRecord record;
      const std::optional<robot::JointVector> target = choose(record, result);
      if (!target) {
        finish(TrialEnd::kNoCandidate, found, result);
        break;
      }
      found = observe(*target, result.scans, record);
      result.steps.push_back(std::move(record));
      ++result.scans;
    }
    result.map_counts = map_->counts();
    if (map_out) {
      *map_out = std::move(map_);
    } else if (setup_.spare_map) {
      *setup_.spare_map = std::move(map_);
    }
    return result;
  }

 private:
  // Scan from q, perceive, detect, map.
  Found observe(const robot::JointVector& q, int index, StepRecord& record) {
    record.scan = index;
    record.q = q;
    record.X_WC = robot::camera_pose(model_, setup_.X_WB, q);
    Stopwatch clock;
    sensor::DepthImage image = world_.scan(q, index);
    image.X_WC = record.X_WC;  // the robot knows its camera by its own kinematics only
    record.times.scan = ms_since(clock);
    clock.restart();
    const perception::PlaneFrame frame = perception_.process(image);
    plane_set_.add(frame);
    record.times.perception = ms_since(clock);
    clock.restart();
    record.found = detection::detect(frame, setup_.detection, tunnel_axis_);
    record.times.detection = ms_since(clock);
    world_.observed(index, frame, record.found);
    if (record.found.tunnel.found()) tunnel_axis_ = record.found.tunnel.axis;
    if (record.found.manhole.status == detection::ManholeStatus::kCandidate) {
      manhole_centre_ = record.found.manhole.centre;
    }
    record.manhole_centre = manhole_centre_;
    record.planes = frame.planes.size();
    clock.restart();
    map_->integrate(image, setup_.threads);
    safety_.add_view(record.X_WC, image.intrinsics);
    record.times.mapping = ms_since(clock);
    const bool tunnel = setup_.stop_on.tunnel && record.found.tunnel.found();
    const bool manhole = setup_.stop_on.manhole && record.found.manhole.found();
    return {tunnel, manhole};
  }

  // The strategy's choice, and the move there (backtracking first if it says so); none when no
  // candidate is left, the last step's candidates then kept in `result`.
  std::optional<robot::JointVector> choose(StepRecord& record, TrialResult& result) {
    Stopwatch clock;
    Step step(Knowledge{model_, setup_.X_WB, setup_.base, path_, plane_set_.planes(),
                        manhole_centre_, *map_, visited_, setup_.exploration, safety_, *objective_,
                        gain_, rng_});
    const std::optional<Decision> decision = strategy_->choose(step);
    record.times.choose = ms_since(clock);
    if (!decision) {
      result.last_candidates = step.candidates();
      result.last_verdicts = count_verdicts(result.last_candidates);
      return std::nullopt;
    }
    step.candidate(decision->candidate).verdict = Verdict::kChosen;
    record.candidates = step.candidates();
    record.verdicts = count_verdicts(record.candidates);
    record.score = decision->score;
    const robot::JointVector target = step.candidate(decision->candidate).q;

    clock.restart();
    if (decision->backtrack_to >= 0) {
      for (int k = static_cast<int>(path_.size()) - 1; k > decision->backtrack_to; --k) {
        world_.move(path_[static_cast<std::size_t>(k)], path_[static_cast<std::size_t>(k) - 1]);
        ++record.backtracked;
      }
      path_.resize(static_cast<std::size_t>(decision->backtrack_to) + 1);
    }
    world_.move(path_.back(), target);
    record.times.move = ms_since(clock);
    path_.push_back(target);
    visited_.add(setup_.base, target);
    return target;
  }

  static void finish(TrialEnd end, Found found, TrialResult& result) {
    result.end = end;
    result.found = found.first && found.second ? "tunnel+manhole"
                   : found.first               ? "tunnel"
                   : found.second              ? "manhole"
                                               : "";
  }

  const TrialSetup& setup_;
  const robot::RobotModel& model_;
  RobotWorld& world_;
  std::unique_ptr<mapping::OccupancyMap> map_;
  std::unique_ptr<perception::Perception> own_perception_;
  perception::Perception& perception_;
  perception::PlaneSet plane_set_;
  SafetyCheck safety_;
  const std::unique_ptr<Objective> objective_;
  const std::unique_ptr<Strategy> strategy_;
  const InformationGain gain_;
  Rng rng_;
  VisitedSet visited_;
  std::vector<robot::JointVector> path_;
  std::optional<Vec3> manhole_centre_;
  std::optional<Vec3> tunnel_axis_;
};

}  // namespace

TrialResult run_trial(const TrialSetup& setup, RobotWorld& world,
                      std::unique_ptr<mapping::OccupancyMap>* map_out) {
  check_setup(setup);
  return Trial(setup, world).run(map_out);
}

}  // namespace sfnn::exploration
