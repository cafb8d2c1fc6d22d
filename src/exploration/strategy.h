#pragma once

// A strategy picks the robot's next pose from what it knows (exploration/step.h). Each is a small
// class behind this interface, registered by name so that a scenario can select it.
//
// Adding one: a class deriving from Strategy in its own file with a factory
// `std::unique_ptr<Strategy> make_NAME(const ExplorationParams&)`, and one line in
// exploration/strategies.def.

#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "exploration/exploration_params.h"
#include "exploration/step.h"

namespace sfnn::exploration {

// Thrown by a strategy that cannot choose at this step (a policy from outside the build raised,
// ran out of time or chose what it may not): the trial ends as strategy_failed with the message
// as its reason, and a run goes on with its next trial.
class StrategyFailure : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct Decision {
  int candidate = -1;                                       // index into Step::candidates()
  double score = std::numeric_limits<double>::quiet_NaN();  // what chose it (objective, gain)
  // When >= 0, the robot first moves back along its path to path()[backtrack_to] (passing the
  // poses in between, without scanning), then to the candidate.
  int backtrack_to = -1;
};

class Strategy {
 public:
  virtual ~Strategy() = default;
  virtual std::string name() const = 0;
  // The next pose, or nothing when no candidate is left. A decision's candidate must be safe at
  // its end, unvisited, within the limits, and its motion checked.
  virtual std::optional<Decision> choose(Step& step) = 0;
};

using StrategyFactory = std::unique_ptr<Strategy> (*)(const ExplorationParams& params);

struct StrategyInfo {
  const char* name;
  const char* summary;
  StrategyFactory make;
};

// Every registered strategy, in a fixed order.
const std::vector<StrategyInfo>& strategies();
std::vector<std::string> strategy_names();

// Strategies from outside the build, named SCHEME:SPEC (the Python module's
// python:FILE.py:FUNCTION): a factory registered at run time makes one from its SPEC, whose
// files are relative to `base_dir` ("" for the working directory).
using StrategySchemeFactory = std::function<std::unique_ptr<Strategy>(
    const std::string& spec, const ExplorationParams& params, const std::string& base_dir)>;
// `usage` says how a name of the scheme reads, for messages ("python:FILE.py:FUNCTION").
void register_strategy_scheme(const std::string& scheme, const std::string& usage,
                              StrategySchemeFactory factory);
// Whether `name` is a registered strategy or names a registered scheme.
bool is_strategy_name(const std::string& name);

// Throws UsageError listing the known names (and schemes); a scheme's factory throws what it
// throws (DataError for a spec it cannot load).
std::unique_ptr<Strategy> make_strategy(const std::string& name, const ExplorationParams& params,
                                        const std::string& base_dir = "");

// Of `indices`, the safe candidate with the highest score above `floor` whose motion is safe,
// ties to the earlier index (Algorithm 1's strict "score > best"); motions are checked lazily,
// best first. Nothing when none qualifies.
std::optional<Decision> best_reachable(Step& step, const std::vector<int>& indices,
                                       const std::function<double(int)>& score, double floor);
// The same decision, for a score that costs much more than an upper bound of it
// (upper_bound(i) >= score(i)): a candidate is scored only once its bound tops every score and
// bound left, so the candidates that could not have won are never scored.
std::optional<Decision> best_reachable(Step& step, const std::vector<int>& indices,
                                       const std::function<double(int)>& score,
                                       const std::function<double(int)>& upper_bound, double floor);
// The same decision for a score refined in pieces: refine(i) does one more piece of candidate
// i's work and returns what it then knows, a bound that never rises and never falls below the
// score (at most upper_bound(i)) or the score itself. A candidate is refined only while its
// bound tops every score and bound left, and set aside as soon as it does not, so that most of
// the candidates that could not have won are never scored whole.
std::optional<Decision> best_reachable(Step& step, const std::vector<int>& indices,
                                       const std::function<ScoreSoFar(int)>& refine,
                                       const std::function<double(int)>& upper_bound, double floor);

}  // namespace sfnn::exploration
