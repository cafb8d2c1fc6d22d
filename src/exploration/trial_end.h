#pragma once

#include "core/name_table.h"

namespace sfnn::exploration {

// How a trial ended; the names are those of trials.csv's `end` column.
enum class TrialEnd {
  kFound,           // a key feature the scenario names was detected
  kMaxScans,        // c_max scans taken without it
  kNoCandidate,     // the strategy had no pose left to go to
  kStrategyFailed,  // the strategy could not choose (a policy from outside the build failed)
};
const NameTable<TrialEnd>& trial_ends();
const char* to_string(TrialEnd end);

}  // namespace sfnn::exploration
