// NN (after the paper's ref. [5]): of the safe unvisited neighbours, the one whose camera rays
// would cross the most unknown cells. Like Algorithm 1, a gain must beat 0.

#include "exploration/strategy.h"

namespace sfnn::exploration {
namespace {

class Nn final : public Strategy {
 public:
  std::string name() const override { return "nn"; }
  std::optional<Decision> choose(Step& step) override {
    const std::vector<int> candidates = step.neighbours(step.here());
    return best_reachable(
        step, candidates, [&step](int i) { return step.gain(i); }, 0.0);
  }
};

}  // namespace

std::unique_ptr<Strategy> make_nn(const ExplorationParams& /*params*/) {
  return std::make_unique<Nn>();
}

}  // namespace sfnn::exploration
