#pragma once

// Parameters of exploration (Algorithm 1, the safety check, the objectives and the strategies),
// read strictly from the `exploration:` map of a scenario file. The paper gives none of these
// numbers but c_max; each default below is chosen on physical grounds, stated beside it, before
// any full run, and the same for every strategy.

#include <limits>
#include <string>
#include <vector>

#include "core/config.h"
#include "core/name_table.h"
#include "core/params.h"

namespace sfnn::exploration {

// Which unknown cells eq. 13 counts as obstacles: every cell no scan has seen (the paper's "all
// ... unknown voxels"), or only those inside the region the scans observed (some scan's field of
// view, out to the camera's far range); an unknown cell outside every view then counts as free.
enum class UnknownCells { kAll, kObservedRegion };
const NameTable<UnknownCells>& unknown_cells_choices();

// How a printed equation is read where it and its sentence disagree (docs/paper-map.md).
enum class Reading { kSentence, kPrinted };
const NameTable<Reading>& readings();

// How a strategy chooses among candidates whose scores tie: the first in Algorithm 1's order
// (its strict "score > best"), or, among those within `tolerance` of the best score (relative),
// the one whose camera moves and turns the most.
enum class TieRule { kFirst, kViewChange };
const NameTable<TieRule>& tie_rules();

struct SafetyParams {
  // Eq. 13 tests cell centres; each ellipsoid is grown by this much along its axes so that a
  // cell the ellipsoid itself reaches into is caught. < 0: half the map cell's diagonal.
  double cell_margin = -1.0;
  // The robot's own links: non-adjacent ellipsoids grown by this much must not overlap, m.
  // 0.01 m is the sampling gap of the check's 200 surface points on a 0.07 x 0.19 m ellipsoid.
  double self_margin = 0.01;
  bool self_collision = true;
  UnknownCells unknown_cells = UnknownCells::kAll;
};

struct TieParams {
  TieRule rule = TieRule::kFirst;
  // Scores this close to the best (a fraction of it) tie under kViewChange: plane areas, which
  // scale every objective, are measured two ways that agree within 2 % (perception/plane.h).
  double tolerance = 0.02;
};

struct ObjectiveParams {
  // g_m (eq. 7-12).
  struct Manhole {
    // Planes seen at more than this angle between the view and their normal are dropped: the
    // structured-light camera loses readings from 70 degrees of incidence on.
    double theta_ignore_deg = 70.0;
    // Planes farther than this (eq. 4's distance) are dropped: beyond 2.8 m the sensor's axial
    // noise (1.2 mm + 1.9 mm (z - 0.4)^2) exceeds the manhole detector's 12 mm residual bound.
    double d_max = 2.8;
    // Ideal distance to the plate: a 0.7 m manhole and its rim fill 60 % of the camera's 45
    // degree vertical field of view at 1.4 m.
    double d_star = 1.4;
    // Eq. 7, and eq. 8-10, as their sentences say (the default) or as printed.
    Reading eq7 = Reading::kSentence;
    Reading eq8_10 = Reading::kSentence;
  } manhole;
  // The `weighted` objective: sum of weight * g over named objectives (the paper's future work).
  struct Term {
    std::string objective;  // a registered objective but 'weighted'
    double weight = 1.0;
  };
  struct Weighted {
    std::vector<Term> terms{{"tunnel", 1.0}, {"manhole", 1.0}};
  } weighted;
};

struct GainParams {
  // NN's information gain casts every ray_stride-th pixel's ray of a candidate camera: 16 gives
  // 40 x 30 rays, 2.8 cm apart at 1 m, about one per 0.02 m map cell across a wall at 0.7 m.
  int ray_stride = 16;
  // A candidate is worth moving to (NNB, sampled NBV) when its rays would cross at least this
  // fraction of what a scan into wholly unknown space would (every ray unknown to the far
  // range): 1 %, about 0.13 m^3 of the 13 m^3 the camera's frustum holds.
  double min_gain_fraction = 0.01;
};

struct SampledNbvParams {
  int samples = 100;  // poses drawn over the whole joint space per step
};

// Strategies from outside the build (python:FILE.py:FUNCTION).
struct ExternalStrategyParams {
  // A choice taking longer ends the trial as strategy_failed: a policy stuck in a loop must not
  // hold a run of hundreds of trials. 10 s is some 200 times what a built-in strategy's whole
  // step takes (docs/PERFORMANCE.md).
  double step_timeout_s = 10.0;
};

struct ExplorationParams {
  // Algorithm 1's step: each joint +-delta_q. 10 degrees turns the camera by under a quarter of
  // its 45 degree vertical field of view, so successive scans overlap by three quarters, and
  // moves the hand by at most 0.2 m, well inside the 0.6-0.75 m from a tunnel's centre line to
  // its walls.
  double delta_q_deg = 10.0;
  // Which planes the objectives read: the latest scan's (the paper's "latest plane set") or all
  // scans merged (`plane_set: latest | merged`).
  bool merge_planes = false;
  std::string objective = "tunnel";  // SFNN's
  TieParams ties;
  SafetyParams safety;
  ObjectiveParams objectives;
  GainParams gain;
  SampledNbvParams sampled_nbv;
  ExternalStrategyParams external_strategy;

  // "" when usable, else the field at fault and what was expected.
  std::string check() const;
};

NumberRule delta_q_deg_rule();        // Algorithm 1's step
const NameTable<bool>& plane_sets();  // plane_set: latest (false), merged (true)
// What `objective` may name: every registered objective.
std::vector<std::string> objective_choices();
// What a weighted term may name: every registered objective but 'weighted' itself.
std::vector<std::string> term_objective_choices();

// Every key and rule of the `exploration:` map, listed once: the reader, check(), the writer and
// a run config's `set:` overrides all go through these (core/params.h). A new knob is a member
// with its default and one line here.
template <typename Fields>
void fields(SafetyParams& p, Fields& f) {
  const NumberRule at_most_half_a_metre{
      "a number of metres up to 0.5 (below 0: half a map cell's diagonal)",
      -std::numeric_limits<double>::infinity(), 0.5};
  f.number("cell_margin", p.cell_margin, at_most_half_a_metre);
  f.number("self_margin", p.self_margin, NumberRule::between(0, 0.1, "metres"));
  f.boolean("self_collision", p.self_collision);
  f.choice("unknown_cells", p.unknown_cells, unknown_cells_choices());
}

template <typename Fields>
void fields(TieParams& p, Fields& f) {
  f.choice("rule", p.rule, tie_rules());
  f.number("tolerance", p.tolerance, NumberRule::between(0, 1, "a fraction of the best score"));
}

template <typename Fields>
void fields(ObjectiveParams::Manhole& p, Fields& f) {
  f.number("theta_ignore_deg", p.theta_ignore_deg, NumberRule::between(0, 90, "degrees"));
  f.number("d_max", p.d_max, NumberRule::positive("metres"));
  f.number("d_star", p.d_star, NumberRule::positive("metres"));
  f.choice("eq7", p.eq7, readings());
  f.choice("eq8_10", p.eq8_10, readings());
}

template <typename Fields>
void fields(ObjectiveParams::Term& p, Fields& f) {
  f.name("objective", p.objective, term_objective_choices());
  f.number("weight", p.weight, NumberRule::any());  // any finite number
}

template <typename Fields>
void fields(ObjectiveParams::Weighted& p, Fields& f) {
  f.list("terms", p.terms, "a list of {objective, weight}");
}

template <typename Fields>
void fields(ObjectiveParams& p, Fields& f) {
  f.section("manhole", p.manhole);
  f.section("weighted", p.weighted);
}

template <typename Fields>
void fields(GainParams& p, Fields& f) {
  f.integer("ray_stride", p.ray_stride, NumberRule::between(1, 64, "pixels"));
  f.number("min_gain_fraction", p.min_gain_fraction, NumberRule::between(0, 1, "a fraction"));
}

template <typename Fields>
void fields(SampledNbvParams& p, Fields& f) {
  f.integer("samples", p.samples, NumberRule::between(1, 100000, "poses"));
}

template <typename Fields>
void fields(ExternalStrategyParams& p, Fields& f) {
  f.number("step_timeout_s", p.step_timeout_s, NumberRule::between(0.001, 86400, "seconds"));
}

template <typename Fields>
void fields(ExplorationParams& p, Fields& f) {
  f.number("delta_q_deg", p.delta_q_deg, delta_q_deg_rule());
  f.choice("plane_set", p.merge_planes, plane_sets());
  f.name("objective", p.objective, objective_choices());
  f.section("ties", p.ties);
  f.section("safety", p.safety);
  f.section("objectives", p.objectives);
  f.section("gain", p.gain);
  f.section("sampled_nbv", p.sampled_nbv);
  f.section("external_strategy", p.external_strategy);
  f.require(p.objective != "weighted" || !p.objectives.weighted.terms.empty(), "objective",
            "terms in objectives.weighted.terms for the objective 'weighted'");
}

// Reads an `exploration:` map; every error names the file, line and key.
ExplorationParams read_exploration_params(const ConfigNode& node);

}  // namespace sfnn::exploration
