// A global next-best-view baseline in the style of NBVP (Bircher et al. 2016), beyond the paper's
// table: draw poses uniformly over the whole joint space until `samples` of them are unvisited and
// safe (or 50 times as many draws), and go to the one with the best information gain per
// joint-space distance (radians), reached by a straight joint-space motion checked like any other.

#include "exploration/strategy.h"

namespace sfnn::exploration {
namespace {

class SampledNbv final : public Strategy {
 public:
  explicit SampledNbv(const ExplorationParams& params) : samples_(params.sampled_nbv.samples) {}
  std::string name() const override { return "sampled_nbv"; }
  std::optional<Decision> choose(Step& step) override {
    const robot::RobotModel& model = step.knowledge().model;
    const robot::JointVector lower = model.lower_limits();
    const robot::JointVector upper = model.upper_limits();
    std::vector<int> drawn;
    int safe = 0;
    for (int draw = 0; draw < 50 * samples_ && safe < samples_; ++draw) {
      robot::JointVector q(model.dof());
      for (int j = 0; j < model.dof(); ++j) q[j] = step.rng().uniform(lower[j], upper[j]);
      // Only the safe ones are kept in the step's record: the rest are the sampler's misses.
      const int i = step.consider_if_safe(q, step.here());
      if (i >= 0) {
        drawn.push_back(i);
        ++safe;
      }
    }
    // The gain, 1200 rays through the map, is the step's cost: a sample is weighed, a piece of
    // its rays at a time, only while the cells its rays could still cross unknown (those of the
    // rays counted, and every cell of the rest) could make it the best.
    const auto per_distance = [&step](int i, double cells) {
      const double distance = (step.candidate(i).q - step.q()).norm();
      return distance > 0.0 ? cells / distance : 0.0;
    };
    return best_reachable(
        step, drawn,
        [&](int i) {
          const ScoreSoFar gain = step.refine_gain(i);
          return ScoreSoFar{per_distance(i, gain.value), gain.exact};
        },
        [&](int i) { return per_distance(i, step.gain_bound(i)); }, 0.0);
  }

 private:
  int samples_;
};

}  // namespace

std::unique_ptr<Strategy> make_sampled_nbv(const ExplorationParams& params) {
  return std::make_unique<SampledNbv>(params);
}

}  // namespace sfnn::exploration
