// RAND (the paper's Table I): a neighbour drawn uniformly from those within the limits,
// unvisited and safe. A draw whose motion fails the swept check is dropped and another drawn, so
// the pose taken is uniform over the neighbours that are safe all the way.

#include "exploration/strategy.h"

namespace sfnn::exploration {
namespace {

class Rand final : public Strategy {
 public:
  std::string name() const override { return "rand"; }
  std::optional<Decision> choose(Step& step) override {
    std::vector<int> pool = step.safe(step.neighbours(step.here()));
    while (!pool.empty()) {
      const std::size_t k = step.rng().uniform_index(pool.size());
      const int i = pool[k];
      if (step.motion_safe(i)) return Decision{i, std::numeric_limits<double>::quiet_NaN(), -1};
      pool.erase(pool.begin() + static_cast<std::ptrdiff_t>(k));
    }
    return std::nullopt;
  }
};

}  // namespace

std::unique_ptr<Strategy> make_rand(const ExplorationParams& /*params*/) {
  return std::make_unique<Rand>();
}

}  // namespace sfnn::exploration
