#include "exploration/episode.h"

#include <stdexcept>
#include <string>
#include <utility>

#include "core/timer.h"
#include "robot/kinematics.h"

namespace sfnn::exploration {
namespace {

double ms_since(const Stopwatch& clock) { return clock.seconds() * 1e3; }

std::array<int, kVerdicts> count_verdicts(const std::vector<Candidate>& candidates) {
  std::array<int, kVerdicts> counts{};
  for (const Candidate& c : candidates) ++counts[static_cast<std::size_t>(c.verdict)];
  return counts;
}

const TrialSetup& checked(const TrialSetup& setup) {
  if (setup.model == nullptr) throw std::invalid_argument("run_trial: no robot model");
  const std::string problem = setup.exploration.check();
  if (!problem.empty()) throw std::invalid_argument("ExplorationParams: " + problem);
  if (setup.c_max < 1) throw std::invalid_argument("run_trial: c_max must be at least 1");
  const std::string limits = setup.model->check_q(setup.start);
  if (!limits.empty()) throw std::invalid_argument("run_trial: start pose: " + limits);
  return setup;
}

perception::PerceptionParams::PlaneSetParams plane_set_params(const TrialSetup& setup) {
  perception::PerceptionParams::PlaneSetParams params = setup.perception.plane_set;
  params.merge = setup.exploration.merge_planes;
  return params;
}

}  // namespace

Episode::Episode(const TrialSetup& setup, RobotWorld& world)
    : setup_(checked(setup)),
      model_(*setup.model),
      world_(world),
      own_perception_(setup.reuse_perception ? nullptr
                                             : std::make_unique<perception::Perception>(
                                                   setup.perception, setup.threads)),
      perception_(setup.reuse_perception ? *setup.reuse_perception : *own_perception_),
      plane_set_(plane_set_params(setup)),
      objective_(make_objective(setup.exploration.objective, setup.exploration.objectives)),
      gain_(setup.intrinsics, setup.exploration.gain.ray_stride),
      rng_(setup.strategy_seed) {}

Episode::~Episode() = default;

void Episode::reset(const std::optional<robot::JointVector>& start) {
  if (start) {
    const std::string limits = model_.check_q(*start);
    if (!limits.empty()) throw std::invalid_argument("Episode::reset: start pose: " + limits);
    setup_.start = *start;
  }
  world_.place(setup_.start);
  if (map_ && setup_.spare_map && !*setup_.spare_map) *setup_.spare_map = std::move(map_);
  // When another trial of this start has kept its start scan's map (the prior and that scan), the
  // prior waits: the start scan is most likely the kept one, whose map replaces ours whole, and
  // only if it is not is the prior made, before the scan is mapped. The map is the same either way.
  prior_pending_ = setup_.shared_start && setup_.shared_start->kept();
  map_ = prior_pending_ ? blank_map(setup_) : initial_map(setup_);
  plane_set_.clear();
  safety_ = std::make_unique<SafetyCheck>(model_, setup_.X_WB, setup_.exploration.safety,
                                          map_->resolution());
  rng_ = Rng(setup_.strategy_seed);
  visited_ = VisitedSet();
  visited_.add(setup_.base, setup_.start);
  path_ = {setup_.start};
  manhole_centre_.reset();
  tunnel_axis_.reset();
  result_ = TrialResult();
  end_.reset();
  observe(setup_.start, StepRecord());
}

void Episode::check_not_done(const char* what) const {
  if (!map_) throw std::logic_error(std::string("Episode::") + what + ": reset() first");
  if (end_) {
    throw std::logic_error(std::string("Episode::") + what + ": the episode has ended (" +
                           to_string(*end_) + ")");
  }
}

Step Episode::begin_step() {
  check_not_done("begin_step");
  return Step(Knowledge{model_, setup_.X_WB, setup_.base, path_, plane_set_.planes(),
                        manhole_centre_, *map_, visited_, setup_.exploration, *safety_, *objective_,
                        gain_, rng_, &image_, &result_.steps.back().found, scans()});
}

std::vector<Candidate> Episode::candidates(bool check_motion) {
  Step step = begin_step();
  step.examine_neighbours(check_motion);
  return step.candidates();
}

void Episode::step_to_neighbour(int i, double score) {
  Stopwatch clock;
  Step step = begin_step();
  const std::vector<int> around = step.examine_neighbours(/*check_motion=*/false);
  if (i < 0 || i >= static_cast<int>(around.size())) {
    throw std::invalid_argument("Episode::step_to_neighbour: no neighbour " + std::to_string(i) +
                                " among " + std::to_string(around.size()));
  }
  const int chosen = around[static_cast<std::size_t>(i)];
  if (step.candidate(chosen).verdict == Verdict::kSafe) step.motion_safe(chosen);
  this->step(step, Decision{chosen, score, -1}, ms_since(clock));
}

void Episode::step(Step& step, const Decision& decision, double choose_ms) {
  check_not_done("step");
  const int n = static_cast<int>(step.candidates().size());
  if (decision.candidate < 0 || decision.candidate >= n) {
    throw std::invalid_argument("Episode::step: no candidate " +
                                std::to_string(decision.candidate) + " among " + std::to_string(n));
  }
  Candidate& chosen = step.candidate(decision.candidate);
  if (chosen.verdict != Verdict::kSafe || !chosen.motion_checked) {
    throw std::invalid_argument(
        std::string("Episode::step: candidate ") + std::to_string(decision.candidate) + " is " +
        to_string(chosen.verdict) + (chosen.motion_checked ? "" : ", its motion not checked"));
  }
  StepRecord record;
  record.times.choose = choose_ms;
  chosen.verdict = Verdict::kChosen;
  record.candidates = step.candidates();
  record.verdicts = count_verdicts(record.candidates);
  record.score = decision.score;
  const robot::JointVector target = chosen.q;

  Stopwatch clock;
  if (decision.backtrack_to >= 0) {
    for (int k = static_cast<int>(path_.size()) - 1; k > decision.backtrack_to; --k) {
      world_.move(path_[static_cast<std::size_t>(k)], path_[static_cast<std::size_t>(k) - 1]);
      ++record.backtracked;
    }
    path_.resize(static_cast<std::size_t>(decision.backtrack_to) + 1);
  }
  world_.move(path_.back(), target);
  record.times.move = ms_since(clock);
  path_.push_back(target);
  visited_.add(setup_.base, target);
  observe(target, std::move(record));
}

Verdict Episode::step_to(const robot::JointVector& q) {
  Stopwatch clock;
  Step step = begin_step();
  const int i = step.consider(q, step.here());
  if (step.candidate(i).verdict != Verdict::kSafe) return step.candidate(i).verdict;
  if (!step.motion_safe(i)) return Verdict::kSweptMotion;
  this->step(step, Decision{i, std::numeric_limits<double>::quiet_NaN(), -1}, ms_since(clock));
  return Verdict::kChosen;
}

void Episode::end_without_candidate(const Step& step) {
  check_not_done("end_without_candidate");
  end_early(step, TrialEnd::kNoCandidate);
}

void Episode::end_with_failure(const Step& step, const std::string& reason) {
  check_not_done("end_with_failure");
  end_early(step, TrialEnd::kStrategyFailed);
  result_.failure = reason;
}

void Episode::end_early(const Step& step, TrialEnd end) {
  result_.last_candidates = step.candidates();
  result_.last_verdicts = count_verdicts(result_.last_candidates);
  end_ = end;
  result_.end = *end_;
  result_.found = "";
  result_.map_counts = map_->counts();
}

std::unique_ptr<mapping::OccupancyMap> Episode::take_map() { return std::move(map_); }

void Episode::observe(const robot::JointVector& q, StepRecord record) {
  record.scan = static_cast<int>(result_.steps.size());
  record.q = q;
  record.X_WC = robot::camera_pose(model_, setup_.X_WB, q);
  Stopwatch clock;
  image_ = world_.scan(q, record.scan);
  image_.X_WC = record.X_WC;  // the robot knows its camera by its own kinematics only
  record.times.scan = ms_since(clock);
  // The start scan of another trial of this start, the same bytes: its products, not ours anew.
  clock.restart();
  SharedStart* shared = record.scan == 0 ? setup_.shared_start : nullptr;
  const bool reused = shared && shared->take(image_, frame_, record.found, *map_);
  const double reuse_ms = ms_since(clock);
  if (prior_pending_ && !reused) add_prior(*map_, setup_);
  prior_pending_ = false;
  clock.restart();
  if (!reused) frame_ = perception_.process(image_);
  plane_set_.add(frame_);
  record.times.perception = ms_since(clock);
  clock.restart();
  if (!reused) record.found = detection::detect(frame_, setup_.detection, tunnel_axis_);
  record.times.detection = ms_since(clock);
  world_.observed(record.scan, frame_, record.found);
  if (record.found.tunnel.found()) tunnel_axis_ = record.found.tunnel.axis;
  if (record.found.manhole.status == detection::ManholeStatus::kCandidate) {
    manhole_centre_ = record.found.manhole.centre;
  }
  record.manhole_centre = manhole_centre_;
  record.planes = frame_.planes.size();
  clock.restart();
  if (!reused) map_->integrate(image_, setup_.threads);
  safety_->add_view(record.X_WC, image_.intrinsics);
  if (shared && !reused) shared->keep(image_, frame_, record.found, *map_);
  record.times.mapping = reuse_ms + ms_since(clock);
  result_.steps.push_back(std::move(record));
  result_.scans = static_cast<int>(result_.steps.size());

  const StepRecord& last = result_.steps.back();
  const bool tunnel = setup_.stop_on.tunnel && last.found.tunnel.found();
  const bool manhole = setup_.stop_on.manhole && last.found.manhole.found();
  if (tunnel || manhole) {
    end_ = TrialEnd::kFound;
    result_.found = tunnel && manhole ? "tunnel+manhole" : tunnel ? "tunnel" : "manhole";
  } else if (result_.scans >= setup_.c_max) {
    end_ = TrialEnd::kMaxScans;
    result_.found = "";
  }
  if (end_) {
    result_.end = *end_;
    result_.map_counts = map_->counts();
  }
}

void take_strategy_step(Episode& episode, Strategy& strategy) {
  Stopwatch clock;
  Step step = episode.begin_step();
  std::optional<Decision> decision;
  try {
    decision = strategy.choose(step);
  } catch (const StrategyFailure& failure) {
    episode.end_with_failure(step, failure.what());
    return;
  }
  const double choose_ms = ms_since(clock);
  if (decision) {
    episode.step(step, *decision, choose_ms);
  } else {
    episode.end_without_candidate(step);
  }
}

}  // namespace sfnn::exploration
