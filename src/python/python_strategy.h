#pragma once

// Strategies written in Python, for the runner and `sfnn-bench explore`: a strategy named
// python:FILE.py:FUNCTION calls FUNCTION(obs, candidates) at every step, in an interpreter the
// program starts on first use (Debian's python3, its numpy). obs is what the robot knows
// (python/observation.h) plus rng_seed, a draw from the trial's strategy stream for a policy's
// own randomness; candidates are Algorithm 1's neighbours with their verdicts (motions checked),
// scores and gains. FUNCTION returns a safe candidate's index, or (index, score) to record the
// score, or None when it takes none (the trial ends for want of a candidate).

namespace sfnn::python {

// Registers the "python" strategy scheme (exploration::register_strategy_scheme).
void register_python_strategies();

}  // namespace sfnn::python
