"""Frontier-weighted SFNN: an example strategy in Python for sfnn-bench's runner.

SFNN (the paper's Algorithm 1) takes the safe neighbour with the highest key-feature objective
g(q, Pi). This policy weights that objective by how much unknown space the candidate's camera
would cross (NN's information gain, as a fraction of the best gain among the safe neighbours):

    score = g(q, Pi) * (1 + gain / max gain) / 2

so between two views that face the feature alike it prefers the one that looks into the unknown.
When no plane guides it (every g is 0, where SFNN ends its trial) it takes the neighbour with the
most gain, as NN does. The weights are the example's own choice (half SFNN, half frontier), set
before any run and not tuned.

    sfnn-bench run configs/python_example.yaml --out results/python_example

The runner calls choose(obs, candidates) at every step: obs is what the robot knows (depth,
planes, camera pose, joint angles, detections, map counts, rng_seed), candidates the 14
neighbours with their verdicts (motions checked), objective, every objective's score and gain.
It returns a safe candidate's index, (index, score) to record the score, or None to stop.
"""


def choose(obs, candidates):
    safe = [c for c in candidates if c["safe"]]
    if not safe:
        return None
    best_gain = max(c["gain"] for c in safe)

    def weighted(c):
        frontier = c["gain"] / best_gain if best_gain > 0 else 0.0
        return c["objective"] * (1.0 + frontier) / 2.0

    best = max(safe, key=weighted)  # the first of equals, as Algorithm 1's strict "score > best"
    if weighted(best) > 0:
        return best["index"], weighted(best)
    most = max(safe, key=lambda c: c["gain"])
    return (most["index"], most["gain"]) if most["gain"] > 0 else None
