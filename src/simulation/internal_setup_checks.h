#pragma once

// The simulator's checks of a pose while it sets trials up (start_protocol's draws, walks and
// difficulty searches): the ground-truth audit, the tunnel's walls and the ideal scan through the
// robot's own perception and detectors, scored against the truth. Internal to experiment/.

#include <algorithm>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/format.h"
#include "core/random.h"
#include "detection/scoring.h"
#include "robot/collision/collision_world.h"
#include "robot/ellipsoids.h"
#include "robot/kinematics.h"
#include "simulation/scenario.h"
#include "simulation/view_pipeline.h"
#include "world/free_space.h"

namespace sfnn::experiment::internal {

inline std::string part_name(const world::GroundTruth& truth, int id) {
  const world::Part* part = truth.part(id);
  return part ? part->name : "#" + std::to_string(id);
}

// The simulator's checks of a pose while setting trials up: the audit (free, with clearance),
// the tunnel's walls (camera inside) and the ideal scan through the robot's own perception and
// detectors, scored against the truth.
class SetupChecks {
 public:
  explicit SetupChecks(const LoadedScenario& loaded)
      : loaded_(loaded),
        protocol_(loaded.scenario.starts),
        audit_(loaded.model, loaded.scene.mesh, loaded.scene.truth, audit_options(protocol_)),
        stationary_(robot::stationary_ellipsoids(loaded.model)),
        walls_(loaded.scene.truth),
        view_(loaded.scene, loaded.intrinsics, ideal_, loaded.perception, loaded.detection, 1),
        delta_q_deg_(loaded.scenario.exploration.delta_q_deg) {}

  // A link no joint moves touches the steel in every pose: the base is in the wrong place.
  void check_stationary_links_clear() {
    const robot::RobotModel& model = loaded_.model;
    const robot::CollisionReport at_default = audit_.check(loaded_.X_WB, model.default_q());
    for (const robot::Proximity& p : at_default.contacts) {
      if (p.link_b == robot::Proximity::kScene && stationary_[static_cast<std::size_t>(p.link_a)]) {
        throw DataError(loaded_.scenario.source + ": base '" + loaded_.scenario.base + "': link '" +
                        model.links()[static_cast<std::size_t>(p.link_a)].name +
                        "' (which no joint moves) touches scene part '" +
                        part_name(loaded_.scene.truth, p.part) + "' in every pose (" +
                        format_double(p.distance) + " m): move the base");
      }
    }
  }

  // A uniform draw in the joint limits, in whole degrees (as the visited database stores poses),
  // when it is free with the clearance and the camera is inside.
  std::optional<std::vector<double>> draw(Rng& rng) {
    const robot::RobotModel& model = loaded_.model;
    const robot::JointVector lower = model.lower_limits(), upper = model.upper_limits();
    std::vector<double> degrees(static_cast<std::size_t>(model.dof()));
    for (int j = 0; j < model.dof(); ++j) {
      degrees[static_cast<std::size_t>(j)] =
          std::round(rad_to_deg(rng.uniform(lower[j], upper[j])));
    }
    const robot::JointVector q = robot::q_from_degrees(degrees);
    if (!model.within_limits(q)) return std::nullopt;
    // The camera's place is one pose and a lookup; the audit is Bullet's distances from every
    // link to the steel. A third of the draws have the camera outside, so it is asked first.
    if (!camera_inside(q)) return std::nullopt;
    if (!clear(q)) return std::nullopt;
    return degrees;
  }

  bool clear(const std::vector<double>& degrees) { return clear(robot::q_from_degrees(degrees)); }
  bool clear(const robot::JointVector& q) {
    if (moving_clearance(audit_.check(loaded_.X_WB, q)) >= protocol_.clearance) return true;
    ++refused_audit_;
    return false;
  }

  bool camera_inside(const robot::JointVector& q) {
    const Pose X_WC = robot::camera_pose(loaded_.model, loaded_.X_WB, q);
    if (walls_.empty() || walls_.at(X_WC.translation()).depth >= protocol_.camera_inside) {
      return true;
    }
    ++refused_outside_;
    return false;
  }

  // One of Algorithm 1's moves from q (degrees), within the limits, free along the motion by the
  // audit, with the camera inside at its end.
  std::optional<std::vector<double>> move(const std::vector<double>& from, int joint, int sign) {
    std::vector<double> to = from;
    to[static_cast<std::size_t>(joint)] += sign * delta_q_deg_;
    const robot::JointVector q = robot::q_from_degrees(from), q_to = robot::q_from_degrees(to);
    if (!loaded_.model.within_limits(q_to)) return std::nullopt;
    if (!camera_inside(q_to)) return std::nullopt;
    if (!audit_.check_motion(loaded_.X_WB, q, q_to - q).collision_free()) {
      ++refused_audit_;
      return std::nullopt;
    }
    return to;
  }

  struct View {
    bool found = false;    // the detector reports a feature the scenario stops on
    bool correct = false;  // ... and the truth calls it correct
  };
  View view(const std::vector<double>& degrees) {
    const robot::JointVector q = robot::q_from_degrees(degrees);
    ++views_;
    const ViewResult& r = view_.detect_ideal(robot::camera_pose(loaded_.model, loaded_.X_WB, q));
    const exploration::StopOn& stop = loaded_.scenario.stop_on;
    View v;
    v.found = (stop.tunnel && r.found.tunnel.found()) || (stop.manhole && r.found.manhole.found());
    v.correct = (stop.tunnel && r.score.tunnel_correct(r.found)) ||
                (stop.manhole && r.score.manhole_correct(r.found));
    return v;
  }

  // Whether the view detects a feature the scenario stops on, correctly by the truth. Views that
  // no correct detection can come from by the frustum's bounds (detection/scoring.h) are not
  // rendered: the bounds are necessary conditions of the score, so the answer is the render's.
  bool shows_correctly(const std::vector<double>& degrees) {
    const Pose X_WC =
        robot::camera_pose(loaded_.model, loaded_.X_WB, robot::q_from_degrees(degrees));
    const world::GroundTruth& truth = loaded_.scene.truth;
    const exploration::StopOn& stop = loaded_.scenario.stop_on;
    bool may = stop.tunnel && truth.tunnel &&
               detection::tunnel_may_be_correct(X_WC, loaded_.intrinsics, *truth.tunnel);
    for (const world::GtManhole& m : truth.manholes) {
      may = may || (stop.manhole && detection::manhole_may_be_correct(X_WC, loaded_.intrinsics, m));
    }
    if (may) return view(degrees).correct;
    ++views_;
    ++bounded_;
    return false;
  }

  int views() const { return views_; }
  int bounded_views() const { return bounded_; }  // of them, answered by the bounds alone
  // A new start: the refusals counted are its own.
  void new_start() { refused_audit_ = refused_outside_ = 0; }
  // Why draws or moves were refused (by the first check that refused each), for the message
  // when none is kept.
  std::string refusals() const {
    return std::to_string(refused_audit_) + " nearer the steel than clearance " +
           format_double(protocol_.clearance) + " m or not free along the move, " +
           std::to_string(refused_outside_) + " with the camera outside the tunnel";
  }

 private:
  static robot::CollisionOptions audit_options(const StartProtocol& p) {
    robot::CollisionOptions options;
    options.distance_range = std::max(options.distance_range, 2 * p.clearance);
    return options;
  }

  // A stationary link (the base turret, round about its yaw axis) is as near the steel in every
  // pose, where the base stands decides it: the clearance is asked of the links a pose moves.
  double moving_clearance(const robot::CollisionReport& r) const {
    for (const robot::Proximity& p : r.near) {  // nearest first
      if (p.link_b == robot::Proximity::kScene && stationary_[static_cast<std::size_t>(p.link_a)])
        continue;
      return p.distance;
    }
    return std::numeric_limits<double>::infinity();
  }

  const LoadedScenario& loaded_;
  const StartProtocol& protocol_;
  robot::CollisionWorld audit_;
  const std::vector<bool> stationary_;
  const world::TunnelWalls walls_;
  const sensor::NoNoise ideal_;
  ViewPipeline view_;
  const double delta_q_deg_;
  int refused_audit_ = 0, refused_outside_ = 0, views_ = 0, bounded_ = 0;
};

}  // namespace sfnn::experiment::internal
