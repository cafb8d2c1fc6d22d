"""Tunes a linear policy by random search on map a (tunnel_a), then evaluates it on map b
(girder_b), which the search never saw.

The policy scores each safe neighbour by w . f, with f = (the tunnel objective g_t, the manhole
objective g_m, NN's gain as a fraction of the best gain among the safe neighbours), and takes the
best (the first of equals). Random search draws weight vectors uniformly on the unit sphere's
positive part, runs each from the training starts and keeps the one with the fewest mean scans
(Table II's count: c_max for a trial that does not find the feature). The result on the held-out
map is printed beside SFNN's from the same starts.

    PYTHONPATH=build/python /usr/bin/python3 examples/tune_linear_policy.py          # ~40 s
    PYTHONPATH=build/python /usr/bin/python3 examples/tune_linear_policy.py --draws 2 --starts 2
"""

import argparse
import pathlib
import time

import numpy as np

import sfnn_bench

SCENARIOS = pathlib.Path(__file__).resolve().parents[1] / "configs" / "scenarios"
FEATURES = ("tunnel", "manhole", "gain fraction")


def features(candidates):
    safe = [c for c in candidates if c["safe"]]
    best_gain = max((c["gain"] for c in safe), default=0.0)
    return safe, np.array([[c["scores"]["tunnel"], c["scores"]["manhole"],
                            c["gain"] / best_gain if best_gain > 0 else 0.0] for c in safe])


def run_policy(env, weights, start):
    """Scans to detection (c_max when not found) of the linear policy from `start`."""
    env.reset(start=start)
    while not env.done:
        safe, f = features(env.candidates())
        if not safe:
            env.end_without_candidate()
            break
        env.step(safe[int(np.argmax(f @ weights))]["index"])
    return outcome(env)


def outcome(env):
    """Table II's count (c_max for a trial that does not find the feature), and whether found."""
    found = env.end == "found"
    return (env.scans if found else env.c_max), found


def run_sfnn(env, start):
    env.reset(start=start)
    while not env.done:
        env.step_strategy()
    return outcome(env)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--draws", type=int, default=12, help="weight vectors tried")
    parser.add_argument("--starts", type=int, default=6, help="starts per map (0..N-1)")
    parser.add_argument("--seed", type=int, default=0, help="the search's own generator")
    args = parser.parse_args()
    clock = time.time()
    rng = np.random.default_rng(args.seed)
    train = sfnn_bench.Episode(SCENARIOS / "tunnel_a.yaml", seed=1)
    starts = range(args.starts)
    best, best_mean = None, np.inf
    for draw in range(args.draws):
        w = np.abs(rng.normal(size=len(FEATURES)))
        w /= np.linalg.norm(w)
        mean = np.mean([run_policy(train, w, s)[0] for s in starts])
        print(f"draw {draw + 1}/{args.draws}: w = {np.round(w, 3)}, mean scans {mean:.2f} "
              f"on tunnel_a")
        if mean < best_mean:
            best, best_mean = w, mean
    held_out = sfnn_bench.Episode(SCENARIOS / "girder_b.yaml", seed=1)
    sfnn = sfnn_bench.Episode(SCENARIOS / "girder_b.yaml", seed=1, strategy="sfnn")
    tuned = [run_policy(held_out, best, s) for s in starts]
    baseline = [run_sfnn(sfnn, s) for s in starts]
    weights = ", ".join(f"{name} {w:.3f}" for name, w in zip(FEATURES, best))
    print(f"tuned on tunnel_a (starts 0-{args.starts - 1}): {weights}; "
          f"mean scans {best_mean:.2f} there")
    for name, results in (("tuned", tuned), ("sfnn", baseline)):
        scans = [r[0] for r in results]
        print(f"held out, girder_b (starts 0-{args.starts - 1}): {name} mean scans "
              f"{np.mean(scans):.2f}, found {sum(r[1] for r in results)}/{len(results)}")
    print(f"took {time.time() - clock:.0f} s")


if __name__ == "__main__":
    main()
