#include "exploration/trial.h"

#include <algorithm>
#include <cmath>

#include "exploration/episode.h"
#include "robot/ellipsoids.h"
#include "robot/kinematics.h"

namespace sfnn::exploration {
namespace {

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

std::unique_ptr<mapping::OccupancyMap> blank_map(const TrialSetup& setup) {
  std::unique_ptr<mapping::OccupancyMap> map;
  if (setup.spare_map && *setup.spare_map &&
      (*setup.spare_map)->same_grid(setup.map_bounds, setup.map)) {
    map = std::move(*setup.spare_map);
    map->clear();
  } else {
    if (setup.spare_map) setup.spare_map->reset();  // not two grids at once
    map = std::make_unique<mapping::OccupancyMap>(setup.map_bounds, setup.map);
  }
  return map;
}

void add_prior(mapping::OccupancyMap& map, const TrialSetup& setup) {
  const robot::RobotModel& model = *setup.model;
  const PriorFilter& keep = setup.prior_is_free;
  free_body(map, model, setup.X_WB, setup.start, setup.start_margin, keep);
  if (setup.swept_from) {
    // Poses no more than half the margin apart at any robot point (and at least half a cell):
    // their grown bodies overlap, so the union covers the sweep grown by three quarters of it.
    const robot::JointVector& from = *setup.swept_from;
    const double travel = robot::reach_per_joint(model).dot((setup.start - from).cwiseAbs());
    const double spacing = std::max(0.5 * map.resolution(), 0.5 * setup.start_margin);
    const int n = std::max(1, static_cast<int>(std::ceil(travel / spacing)));
    for (int k = 0; k < n; ++k) {
      free_body(map, model, setup.X_WB, from + (static_cast<double>(k) / n) * (setup.start - from),
                setup.start_margin, keep);
    }
  }
  for (const Eigen::AlignedBox3d& box : setup.free_boxes) {
    map.mark_free(box, [&](const Vec3& p) { return !keep || keep(map, map.cell_of(p)); });
  }
}

std::unique_ptr<mapping::OccupancyMap> initial_map(const TrialSetup& setup) {
  std::unique_ptr<mapping::OccupancyMap> map = blank_map(setup);
  add_prior(*map, setup);
  return map;
}

const NameTable<TrialEnd>& trial_ends() {
  static const NameTable<TrialEnd> kNames = {{"found", TrialEnd::kFound},
                                             {"c_max", TrialEnd::kMaxScans},
                                             {"no_candidate", TrialEnd::kNoCandidate},
                                             {"strategy_failed", TrialEnd::kStrategyFailed}};
  return kNames;
}

const char* to_string(TrialEnd end) { return name_of(trial_ends(), end).c_str(); }

TrialResult run_trial(const TrialSetup& setup, RobotWorld& world,
                      std::unique_ptr<mapping::OccupancyMap>* map_out) {
  Episode episode(setup, world);
  const std::unique_ptr<Strategy> strategy = make_strategy(setup.strategy, setup.exploration);
  episode.reset();
  while (!episode.done()) take_strategy_step(episode, *strategy);
  TrialResult result = episode.result();
  std::unique_ptr<mapping::OccupancyMap> map = episode.take_map();
  if (map_out) {
    *map_out = std::move(map);
  } else if (setup.spare_map) {
    *setup.spare_map = std::move(map);
  }
  return result;
}

}  // namespace sfnn::exploration
