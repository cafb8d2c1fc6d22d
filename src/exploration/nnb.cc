// NNB (after the paper's ref. [11]): NN, but when no neighbour of the current pose gains enough
// (GainParams::min_gain_fraction of a scan into unknown space), the robot backtracks along its
// own path to the last pose that has a neighbour which does, and moves on from there. The
// backtrack passes poses already scanned, so it costs no scan: a scan there would show nothing
// new, and the paper counts scans. When no pose of the path has a useful neighbour, NNB takes
// what NN would.

#include "exploration/strategy.h"

namespace sfnn::exploration {
namespace {

class Nnb final : public Strategy {
 public:
  std::string name() const override { return "nnb"; }
  std::optional<Decision> choose(Step& step) override {
    const auto gain = [&step](int i) { return step.gain(i); };
    const double useful = step.min_useful_gain();
    const std::vector<int> here = step.neighbours(step.here());
    if (auto d = best_reachable(step, here, gain, useful)) return d;
    for (int back = step.here() - 1; back >= 0; --back) {
      auto d = best_reachable(step, step.neighbours(back), gain, useful);
      if (!d) continue;
      // The way back: each leg of the path, as the map now knows it.
      bool clear = true;
      for (int k = step.here(); k > back && clear; --k) clear = step.path_motion_safe(k, k - 1);
      if (!clear) continue;
      d->backtrack_to = back;
      return d;
    }
    return best_reachable(step, here, gain, 0.0);
  }
};

}  // namespace

std::unique_ptr<Strategy> make_nnb(const ExplorationParams& /*params*/) {
  return std::make_unique<Nnb>();
}

}  // namespace sfnn::exploration
