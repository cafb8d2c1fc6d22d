#include "core/threads.h"

#include <omp.h>

#include <algorithm>

namespace sfnn {

std::string thread_count_problem(long long requested) {
  if (requested >= 0 && requested <= kMaxThreads) return "";
  return "expected a thread count from 0 (every core) to " + std::to_string(kMaxThreads) +
         ", got " + std::to_string(requested);
}

int thread_team(int requested) {
  const int team = requested > 0 ? requested : omp_get_max_threads();
  return std::clamp(team, 1, kMaxThreads);
}

}  // namespace sfnn
