#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <mutex>
#include <numeric>
#include <optional>

#include "core/error.h"
#include "exploration/strategy.h"

namespace sfnn::exploration {

#define STRATEGY(name, summary) std::unique_ptr<Strategy> make_##name(const ExplorationParams&);
#include "exploration/strategies.def"
#undef STRATEGY

const std::vector<StrategyInfo>& strategies() {
  static const std::vector<StrategyInfo> kStrategies = {
#define STRATEGY(name, summary) {#name, summary, &make_##name},
#include "exploration/strategies.def"
#undef STRATEGY
  };
  return kStrategies;
}

std::vector<std::string> strategy_names() {
  std::vector<std::string> names;
  for (const StrategyInfo& info : strategies()) names.emplace_back(info.name);
  return names;
}

namespace {

std::mutex& schemes_mutex() {
  static std::mutex mutex;
  return mutex;
}

struct Scheme {
  std::string usage;
  StrategySchemeFactory make;
};

std::map<std::string, Scheme>& schemes() {
  static std::map<std::string, Scheme> registered;
  return registered;
}

std::optional<StrategySchemeFactory> scheme_of(const std::string& name) {
  const std::size_t colon = name.find(':');
  if (colon == std::string::npos) return std::nullopt;
  std::lock_guard<std::mutex> lock(schemes_mutex());
  const auto found = schemes().find(name.substr(0, colon));
  if (found == schemes().end()) return std::nullopt;
  return found->second.make;
}

}  // namespace

void register_strategy_scheme(const std::string& scheme, const std::string& usage,
                              StrategySchemeFactory factory) {
  std::lock_guard<std::mutex> lock(schemes_mutex());
  schemes()[scheme] = Scheme{usage, std::move(factory)};
}

bool is_strategy_name(const std::string& name) {
  for (const StrategyInfo& info : strategies()) {
    if (name == info.name) return true;
  }
  return scheme_of(name).has_value();
}

std::unique_ptr<Strategy> make_strategy(const std::string& name, const ExplorationParams& params,
                                        const std::string& base_dir) {
  std::string known;
  for (const StrategyInfo& info : strategies()) {
    if (name == info.name) return info.make(params);
    known += (known.empty() ? "" : ", ") + std::string(info.name);
  }
  if (const auto factory = scheme_of(name)) {
    return (*factory)(name.substr(name.find(':') + 1), params, base_dir);
  }
  {
    std::lock_guard<std::mutex> lock(schemes_mutex());
    for (const auto& [name, scheme] : schemes()) known += ", " + scheme.usage;
  }
  throw UsageError("unknown strategy '" + name + "' (known: " + known + ")");
}

std::optional<Decision> best_reachable(Step& step, const std::vector<int>& indices,
                                       const std::function<double(int)>& score, double floor) {
  std::vector<std::pair<double, int>> ranked;
  for (const int i : step.safe(indices)) {
    const double s = score(i);
    if (s > floor) ranked.emplace_back(s, i);
  }
  std::stable_sort(ranked.begin(), ranked.end(),
                   [](const auto& a, const auto& b) { return a.first > b.first; });
  const TieParams& ties = step.knowledge().params.ties;
  if (ties.rule == TieRule::kViewChange && !ranked.empty()) {
    // The ties: scores within the tolerance of the best, the biggest change of view first.
    const double best = ranked.front().first;
    const auto end = std::find_if(ranked.begin(), ranked.end(), [&](const auto& r) {
      return r.first < best - ties.tolerance * std::abs(best);
    });
    std::vector<std::pair<double, std::pair<double, int>>> tied;
    for (auto it = ranked.begin(); it != end; ++it) {
      tied.push_back({step.view_change(it->second), *it});
    }
    std::stable_sort(tied.begin(), tied.end(),
                     [](const auto& a, const auto& b) { return a.first > b.first; });
    for (std::size_t k = 0; k < tied.size(); ++k) ranked[k] = tied[k].second;
  }
  for (const auto& [s, i] : ranked) {
    if (step.motion_safe(i)) return Decision{i, s, -1};
  }
  return std::nullopt;
}

std::optional<Decision> best_reachable(Step& step, const std::vector<int>& indices,
                                       const std::function<double(int)>& score,
                                       const std::function<double(int)>& upper_bound,
                                       double floor) {
  return best_reachable(
      step, indices,
      [&score](int i) {
        return ScoreSoFar{score(i), true};
      },
      upper_bound, floor);
}

std::optional<Decision> best_reachable(Step& step, const std::vector<int>& indices,
                                       const std::function<ScoreSoFar(int)>& refine,
                                       const std::function<double(int)>& upper_bound,
                                       double floor) {
  // The view-change rule ranks every score near the best by another measure: all are needed.
  if (step.knowledge().params.ties.rule != TieRule::kFirst) {
    const auto score = [&refine](int i) {
      ScoreSoFar s = refine(i);
      while (!s.exact) s = refine(i);
      return s.value;
    };
    return best_reachable(step, indices, score, floor);
  }
  // A heap of every candidate's bound or, once scored, its score. At equal values a bound comes
  // first and then the earlier candidate, so that a score at the top is the highest of all the
  // scores left, ties to the earlier index: best_reachable's order, without scoring the rest.
  struct Entry {
    double value;
    bool scored;
    int order;                                  // place in `indices`
    bool operator<(const Entry& other) const {  // the heap's top is the greatest
      if (value != other.value) return value < other.value;
      if (scored != other.scored) return scored;
      return order > other.order;
    }
  };
  const std::vector<int> safe = step.safe(indices);
  std::vector<Entry> heap;
  heap.reserve(safe.size());
  for (std::size_t k = 0; k < safe.size(); ++k) {
    const double bound = upper_bound(safe[k]);
    if (bound > floor) heap.push_back({bound, false, static_cast<int>(k)});
  }
  std::make_heap(heap.begin(), heap.end());
  while (!heap.empty()) {
    std::pop_heap(heap.begin(), heap.end());
    Entry top = heap.back();
    heap.pop_back();
    const int i = safe[static_cast<std::size_t>(top.order)];
    if (!top.scored) {
      // Refined while it could still be the top: at least the next entry, above the floor. A
      // bound below the next entry goes back as a bound; one at or below the floor, and so the
      // score, is out.
      const double next =
          heap.empty() ? -std::numeric_limits<double>::infinity() : heap.front().value;
      ScoreSoFar s = refine(i);
      while (!s.exact && s.value >= next && s.value > floor) s = refine(i);
      top.value = s.value;
      top.scored = s.exact;
      if (!(top.value > floor)) continue;
      heap.push_back(top);
      std::push_heap(heap.begin(), heap.end());
    } else if (step.motion_safe(i)) {
      return Decision{i, top.value, -1};
    }
  }
  return std::nullopt;
}

}  // namespace sfnn::exploration
