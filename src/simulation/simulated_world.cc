#include "simulation/simulated_world.h"

#include "core/random.h"
#include "robot/kinematics.h"
#include "simulation/seeds.h"

namespace sfnn::experiment {

SimulatedWorld::SimulatedWorld(const LoadedScenario& loaded, const sensor::RayCaster& caster,
                               robot::CollisionWorld& audit, const robot::JointVector& start,
                               const std::string& strategy, int start_index, std::uint64_t run_seed,
                               int threads)
    : loaded_(loaded),
      caster_(caster),
      audit_(audit),
      minimum_(wall_minimum(loaded.perception, loaded.detection)),
      strategy_(strategy),
      start_index_(start_index),
      run_seed_(run_seed),
      threads_(threads),
      executed_(start) {
  start_audit_ = audit_.check(loaded.X_WB, start);
}

void SimulatedWorld::place(const robot::JointVector& q) {
  if (moves_made_ == 0 && truths_.empty() && q == executed_) return;  // already so, audited
  executed_ = q;
  moves_made_ = 0;
  moves_.clear();
  truths_.clear();
  start_audit_ = audit_.check(loaded_.X_WB, q);
}

robot::JointVector SimulatedWorld::executed_pose(const robot::JointVector& commanded, int move) {
  const double sd = loaded_.scenario.encoder_error_deg;
  if (!(sd > 0.0)) return commanded;
  Rng rng(stream_seed(run_seed_, Stream::kEncoder,
                      StreamKey(loaded_.scene.name)
                          .trial(loaded_.scenario.base, start_index_, strategy_)
                          .scan(move)));
  robot::JointVector q = commanded;
  for (Eigen::Index j = 0; j < q.size(); ++j) q[j] += deg_to_rad(rng.normal(0.0, sd));
  // The joints stop at their limits.
  return q.cwiseMax(loaded_.model.lower_limits()).cwiseMin(loaded_.model.upper_limits());
}

void SimulatedWorld::move(const robot::JointVector& /*from*/, const robot::JointVector& to) {
  // The joints go from where they really are to the commanded pose, reached within the error.
  const robot::JointVector target = executed_pose(to, moves_made_++);
  const robot::SweepReport sweep = audit_.check_motion(loaded_.X_WB, executed_, target - executed_);
  MoveAudit a;
  a.to_scan = static_cast<int>(truths_.size());
  a.collision = !sweep.collision_free();
  a.min_distance = sweep.min_distance;
  if (a.collision) {
    const robot::Proximity& first = sweep.at_first_contact.contacts.front();
    const world::Part* part = loaded_.scene.truth.part(first.part);
    a.contact = robot::describe(first, loaded_.model,
                                first.link_b == robot::Proximity::kScene && part ? part->name : "");
    a.links = sweep.at_first_contact.links_in_contact();
  }
  moves_.push_back(std::move(a));
  executed_ = target;
}

bool SharedStartRender::take(const Pose& X_WC, sensor::Scan& ideal, sensor::Scan& measured) const {
  const std::lock_guard<std::mutex> lock(mutex_);
  if (!kept_ || X_WC.matrix() != X_WC_.matrix()) return false;
  ideal = ideal_;
  measured = measured_;
  ++taken_;
  return true;
}

int SharedStartRender::taken() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return taken_;
}

void SharedStartRender::keep(const Pose& X_WC, const sensor::Scan& ideal,
                             const sensor::Scan& measured) {
  const std::lock_guard<std::mutex> lock(mutex_);
  if (kept_) return;
  X_WC_ = X_WC;
  ideal_ = ideal;
  measured_ = measured;
  kept_ = true;
}

sensor::DepthImage SimulatedWorld::scan(const robot::JointVector& /*q*/, int scan) {
  const Pose X_WC = robot::camera_pose(loaded_.model, loaded_.X_WB, executed_);
  SharedStartRender* shared = scan == 0 ? shared_start_ : nullptr;
  if (shared && shared->take(X_WC, ideal_, measured_)) return measured_.image;
  caster_.render(loaded_.intrinsics, X_WC, ideal_, threads_);
  measured_ = ideal_;
  // The start scan is the same for every strategy from a start, so paired comparisons begin
  // from the same image; later scans draw from the strategy's own stream.
  const std::string owner = scan == 0 ? std::string() : strategy_;
  loaded_.scenario.noise->apply(measured_,
                                stream_seed(run_seed_, Stream::kSensorNoise,
                                            StreamKey(loaded_.scene.name)
                                                .trial(loaded_.scenario.base, start_index_, owner)
                                                .scan(scan)));
  if (shared) shared->keep(X_WC, ideal_, measured_);
  return measured_.image;
}

void SimulatedWorld::observed(int scan, const perception::PlaneFrame& frame,
                              const detection::FrameDetection& found) {
  if (on_scan) on_scan(scan, ideal_, measured_, frame, found);
  ScanTruth t;
  // Judged from where the camera really was: the robot placed them by its commanded pose.
  const Pose real = robot::camera_pose(loaded_.model, loaded_.X_WB, executed_);
  const detection::FrameDetection judged = detection::moved(found, real * frame.X_WC.inverse());
  t.score = score_view(ideal_, loaded_.scene, judged, minimum_);
  t.tunnel_correct = t.score.tunnel_correct(judged);
  t.manhole_correct = t.score.manhole_correct(judged);
  t.false_detection =
      (found.tunnel.found() && !t.tunnel_correct) || (found.manhole.found() && !t.manhole_correct);
  truths_.push_back(t);
}

}  // namespace sfnn::experiment
