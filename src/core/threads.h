#pragma once

#include <string>

namespace sfnn {

// The most threads any stage runs (README "Limits"); more than this is refused, not clamped,
// because a user who asks for 100000 has mistyped (libgomp crashed on such a team).
constexpr int kMaxThreads = 256;

// "" when `requested` is a thread count a user may give (0 = every core, up to kMaxThreads);
// otherwise what was expected.
std::string thread_count_problem(long long requested);

// The team a stage runs with for `requested`: itself when positive, else the OpenMP default
// (every core, or OMP_NUM_THREADS), never more than kMaxThreads and never less than 1.
int thread_team(int requested);

}  // namespace sfnn
