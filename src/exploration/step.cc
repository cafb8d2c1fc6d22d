#include "exploration/step.h"

#include <algorithm>
#include <cmath>

#include "robot/kinematics.h"

namespace sfnn::exploration {

Step::Step(const Knowledge& knowledge) : k_(knowledge) {}

Verdict Step::end_pose_verdict(const robot::JointVector& q) {
  if (!k_.model.within_limits(q)) return Verdict::kJointLimit;
  if (k_.visited.contains(k_.base, q)) return Verdict::kVisited;
  return k_.safety.pose(k_.map, q);
}

std::vector<int> Step::neighbours(int around) {
  const robot::JointVector& centre = k_.path[static_cast<std::size_t>(around)];
  const double dq = deg_to_rad(k_.params.delta_q_deg);
  std::vector<int> added;
  for (int joint = 0; joint < k_.model.dof(); ++joint) {
    for (const int sign : {+1, -1}) {
      Candidate c;
      c.q = centre;
      c.q[joint] += sign * dq;
      c.joint = joint;
      c.sign = sign;
      c.around = around;
      c.verdict = end_pose_verdict(c.q);
      candidates_.push_back(std::move(c));
      added.push_back(static_cast<int>(candidates_.size()) - 1);
    }
  }
  return added;
}

std::vector<int> Step::examine_neighbours(bool check_motion) {
  const std::vector<int> around = neighbours(here());
  for (const int i : around) {
    if (candidate(i).verdict != Verdict::kSafe) continue;
    objective(i);
    gain(i);
    if (check_motion) motion_safe(i);
  }
  return around;
}

int Step::consider(const robot::JointVector& q, int around) {
  Candidate c;
  c.q = q;
  c.around = around;
  c.verdict = end_pose_verdict(q);
  candidates_.push_back(std::move(c));
  return static_cast<int>(candidates_.size()) - 1;
}

int Step::consider_if_safe(const robot::JointVector& q, int around) {
  if (!k_.model.within_limits(q) || k_.visited.contains(k_.base, q)) return -1;
  if (!k_.safety.pose_safe(k_.map, q)) return -1;
  Candidate c;
  c.q = q;
  c.around = around;
  candidates_.push_back(std::move(c));
  return static_cast<int>(candidates_.size()) - 1;
}

bool Step::motion_safe(int i) {
  Candidate& c = candidate(i);
  if (c.verdict != Verdict::kSafe) return false;
  if (!c.motion_checked) {
    c.motion_checked = true;
    const robot::JointVector& from = k_.path[static_cast<std::size_t>(c.around)];
    if (k_.safety.motion(k_.map, from, c.q) != Verdict::kSafe) c.verdict = Verdict::kSweptMotion;
  }
  return c.verdict == Verdict::kSafe;
}

bool Step::path_motion_safe(int from, int to) {
  return k_.safety.motion(k_.map, k_.path[static_cast<std::size_t>(from)],
                          k_.path[static_cast<std::size_t>(to)]) == Verdict::kSafe;
}

double Step::objective(int i) {
  Candidate& c = candidate(i);
  if (std::isnan(c.objective)) {
    const Pose X_WC = robot::camera_pose(k_.model, k_.X_WB, c.q);
    c.objective = k_.objective.score(robot::camera_ray(X_WC), {k_.planes, k_.manhole_centre});
  }
  return c.objective;
}

Step::GainCount& Step::gain_count(int i) {
  if (gain_counts_.size() < candidates_.size()) gain_counts_.resize(candidates_.size());
  std::optional<GainCount>& count = gain_counts_[static_cast<std::size_t>(i)];
  if (!count) {
    count.emplace();
    count->X_WC = robot::camera_pose(k_.model, k_.X_WB, candidate(i).q);
  }
  return *count;
}

double Step::gain(int i) {
  Candidate& c = candidate(i);
  if (std::isnan(c.gain)) {
    // The rest of a count refine_gain() began, or all of it.
    GainCount& count = gain_count(i);
    k_.gain.count_rest(k_.map, count.X_WC, count.partial);
    c.gain = count.partial.unknown;
  }
  return c.gain;
}

ScoreSoFar Step::refine_gain(int i) {
  Candidate& c = candidate(i);
  if (!std::isnan(c.gain)) return {c.gain, true};
  const double bound = gain_bound(i);
  GainCount& count = gain_count(i);
  k_.gain.count_piece(k_.map, count.X_WC, count.partial);
  if (count.partial.rays < k_.gain.rays()) return {count.partial.upper(bound), false};
  c.gain = count.partial.unknown;
  return {c.gain, true};
}

double Step::view_change(int i) const {
  const Candidate& c = candidates_[static_cast<std::size_t>(i)];
  const robot::CameraRay to = robot::camera_ray(robot::camera_pose(k_.model, k_.X_WB, c.q));
  const robot::CameraRay from = robot::camera_ray(
      robot::camera_pose(k_.model, k_.X_WB, k_.path[static_cast<std::size_t>(c.around)]));
  const double turn = std::acos(std::clamp(to.direction.dot(from.direction), -1.0, 1.0));
  return (to.centre - from.centre).norm() + turn * 1.0;
}

double Step::gain_bound(int i) {
  GainCount& count = gain_count(i);
  if (std::isnan(count.bound)) count.bound = k_.gain.upper_bound(k_.map, count.X_WC);
  return count.bound;
}

double Step::min_useful_gain() const {
  return k_.params.gain.min_gain_fraction * k_.gain.full_gain(k_.map.resolution());
}

std::vector<int> Step::safe(const std::vector<int>& indices) const {
  std::vector<int> out;
  for (const int i : indices) {
    if (candidates_[static_cast<std::size_t>(i)].verdict == Verdict::kSafe) out.push_back(i);
  }
  return out;
}

}  // namespace sfnn::exploration
