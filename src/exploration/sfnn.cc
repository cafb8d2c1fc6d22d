// SFNN (the paper's Algorithm 1 with its objectives): of the neighbours q +- delta_q that are
// within the limits, unvisited and safe, the one with the highest objective. Algorithm 1 starts
// from a best score of 0 and takes a candidate only when it scores higher, so a step where every
// candidate scores 0 (no plane in view) ends the trial.

#include "exploration/strategy.h"

namespace sfnn::exploration {
namespace {

class Sfnn final : public Strategy {
 public:
  std::string name() const override { return "sfnn"; }
  std::optional<Decision> choose(Step& step) override {
    const std::vector<int> candidates = step.neighbours(step.here());
    return best_reachable(
        step, candidates, [&step](int i) { return step.objective(i); }, 0.0);
  }
};

}  // namespace

std::unique_ptr<Strategy> make_sfnn(const ExplorationParams& /*params*/) {
  return std::make_unique<Sfnn>();
}

}  // namespace sfnn::exploration
