// sfnn_bench._core: the harness's trial as a Python object (pybind11). An Episode loads a
// scenario as `sfnn-bench explore` does and is stepped by the caller: to one of Algorithm 1's
// neighbours, to a joint target, or by a registered strategy. Observations are what the robot
// knows (its depth image, plane set, map counts, detections, pose); `info` adds the simulator's
// ground-truth audit of each executed move, which the robot never sees.

#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/config.h"
#include "core/error.h"
#include "exploration/strategy.h"
#include "python/observation.h"
#include "robot/kinematics.h"
#include "simulation/scenario.h"
#include "simulation/simulated_episode.h"
#include "simulation/start_protocol.h"
#include "simulation/trial_files.h"
#include "simulation/trial_run.h"

namespace py = pybind11;

namespace sfnn::python {
namespace {

using experiment::LoadedScenario;

py::dict times_dict(const exploration::StepTimes& t) {
  py::dict d;
  d["choose_ms"] = t.choose;
  d["move_ms"] = t.move;
  d["scan_ms"] = t.scan;
  d["perception_ms"] = t.perception;
  d["detection_ms"] = t.detection;
  d["mapping_ms"] = t.mapping;
  return d;
}

class Episode {
 public:
  Episode(const std::string& scenario_file, std::optional<std::uint64_t> seed,
          const std::string& strategy, int threads, const std::string& set_json)
      : loaded_(std::make_unique<LoadedScenario>(
            experiment::load_all(experiment::load_scenario(scenario_file, overrides(set_json))))),
        workspace_(std::make_unique<experiment::TrialWorkspace>(*loaded_, threads)),
        strategy_(strategy),
        threads_(threads),
        seed_(seed ? *seed : loaded_->scenario.seed) {
    rebuild();
  }

  std::uint64_t seed() const { return seed_; }
  int start_count() const { return loaded_->scenario.start_count(); }
  int dof() const { return loaded_->model.dof(); }
  int c_max() const { return loaded_->scenario.c_max; }
  const std::string& strategy() const { return strategy_; }
  std::string scenario_name() const { return loaded_->scenario.name; }
  std::pair<int, int> image_shape() const {
    return {loaded_->intrinsics.height, loaded_->intrinsics.width};
  }

  // The start's pose by the scenario's protocol (drawn once per index and kept).
  std::vector<double> start_q_deg(int start) { return robot::q_to_degrees(start_q(start)); }

  py::dict reset(std::optional<int> start, std::optional<std::vector<double>> q_deg,
                 std::optional<std::uint64_t> seed) {
    if (start && q_deg) throw std::invalid_argument("reset: give start or q_deg, not both");
    if (seed && *seed != seed_) {
      seed_ = *seed;
      rebuild();
    }
    if (q_deg) {
      const robot::JointVector q = checked_q(*q_deg, "reset: q_deg");
      trial_->reset(-1, q);
    } else {
      const int k = start.value_or(0);
      trial_->reset(k, start_q(k));
    }
    return observation();
  }

  py::dict observation() {
    exploration::Episode& e = trial_->episode();
    const exploration::StepRecord& last = e.observation();
    return observation_dict(RobotView{e.image(), e.planes(), e.map(), last.found,
                                      last.manhole_centre, last.q, last.X_WC, e.scans()});
  }

  py::list candidates() {
    exploration::Episode& e = trial_->episode();
    const std::vector<exploration::Candidate> all = e.candidates(/*check_motion=*/true);
    if (!scores_)
      scores_ = std::make_unique<ObjectiveScores>(loaded_->scenario.exploration.objectives);
    return candidate_list(all, loaded_->model, loaded_->X_WB,
                          {e.planes(), e.observation().manhole_centre}, *scores_);
  }

  py::tuple step(std::optional<int> index, std::optional<std::vector<double>> q_deg) {
    if (index.has_value() == q_deg.has_value()) {
      throw std::invalid_argument("step: give a neighbour index or q_deg, one of them");
    }
    exploration::Episode& e = trial_->episode();
    const int before = e.scans();
    std::string verdict = exploration::to_string(exploration::Verdict::kChosen);
    if (index) {
      e.step_to_neighbour(*index);
    } else {
      verdict = exploration::to_string(e.step_to(checked_q(*q_deg, "step: q_deg")));
    }
    // Refused (visited, unsafe): the robot stays, and no move or scan is this step's.
    return py::make_tuple(observation(), info(verdict, e.scans() > before));
  }

  py::tuple step_strategy() {
    const int before = trial_->episode().scans();
    trial_->step_strategy();
    const bool moved = trial_->episode().scans() > before;
    // Not moved: the strategy found no candidate, and the episode ended (info's end says so).
    return py::make_tuple(observation(), info(moved ? "chosen" : "", moved));
  }

  void end_without_candidate() {
    exploration::Episode& e = trial_->episode();
    exploration::Step step = e.begin_step();
    const std::vector<int> around = step.examine_neighbours(/*check_motion=*/true);
    for (std::size_t i = 0; i < around.size(); ++i) {
      if (step.candidate(around[i]).verdict == exploration::Verdict::kSafe) {
        throw std::invalid_argument("end_without_candidate: neighbour " + std::to_string(i) +
                                    " is safe; an episode ends for want of a candidate only "
                                    "when none is");
      }
    }
    e.end_without_candidate(step);
  }

  bool done() { return trial_->episode().done(); }
  py::object end() {
    const auto end = trial_->episode().end();
    if (!end) return py::none();
    return py::str(exploration::to_string(*end));
  }
  int scans() { return trial_->episode().scans(); }
  std::string steps_csv() const { return experiment::steps_csv(trial_->run()); }
  std::string candidates_csv() const { return experiment::candidates_csv(trial_->run()); }
  void write(const std::string& dir) const {
    experiment::write_trial(trial_->run(), *loaded_, dir);
  }

 private:
  static std::vector<ConfigOverride> overrides(const std::string& set_json) {
    if (set_json.empty()) return {};
    return read_overrides(ConfigNode::parse_string(set_json, "Episode(set=...)"));
  }

  void rebuild() {
    experiment::TrialRunOptions options;
    options.threads = threads_;
    options.spare_map = &spare_map_;
    trial_ = std::make_unique<experiment::SimulatedEpisode>(*loaded_, *workspace_, strategy_, seed_,
                                                            options);
  }

  robot::JointVector start_q(int start) {
    auto found = starts_.find(start);
    if (found == starts_.end()) {
      found =
          starts_.emplace(start, experiment::start_pose(*loaded_, start, &start_cache_).q).first;
    }
    return found->second;
  }

  robot::JointVector checked_q(const std::vector<double>& q_deg, const char* what) const {
    if (static_cast<int>(q_deg.size()) != dof()) {
      throw std::invalid_argument(std::string(what) + ": " + std::to_string(q_deg.size()) +
                                  " angles for a robot of " + std::to_string(dof()) + " joints");
    }
    const robot::JointVector q = robot::q_from_degrees(q_deg);
    const std::string limits = loaded_->model.check_q(q);
    if (!limits.empty()) throw std::invalid_argument(std::string(what) + ": " + limits);
    return q;
  }

  // `moved`: this step made a move and a scan, whose audit and times it reports.
  py::dict info(const std::string& verdict, bool moved) {
    const experiment::SimulatedWorld& world = trial_->world();
    exploration::Episode& e = trial_->episode();
    py::dict d;
    d["verdict"] = verdict;
    py::object move = py::none();
    const int scan = moved ? e.scans() - 1 : -1;
    int collisions = 0;
    for (const experiment::MoveAudit& m : world.moves()) {
      collisions += m.collision;
      if (m.to_scan != scan) continue;
      py::dict a;
      a["collision"] = m.collision;
      a["min_distance"] = m.min_distance;
      a["contact"] = m.contact;
      move = a;
    }
    d["move"] = move;  // the ground-truth audit of the move to this scan
    d["collisions"] = collisions;
    d["times"] = moved ? py::object(times_dict(e.observation().times)) : py::none();
    d["end"] = end();
    d["found"] = e.result().found;
    return d;
  }

  std::unique_ptr<LoadedScenario> loaded_;
  std::unique_ptr<experiment::TrialWorkspace> workspace_;
  std::string strategy_;
  int threads_;
  std::uint64_t seed_;
  experiment::StartCache start_cache_;
  std::map<int, robot::JointVector> starts_;
  std::unique_ptr<mapping::OccupancyMap> spare_map_;
  std::unique_ptr<experiment::SimulatedEpisode> trial_;
  std::unique_ptr<ObjectiveScores> scores_;
};

}  // namespace
}  // namespace sfnn::python

PYBIND11_MODULE(_core, m) {
  using sfnn::python::Episode;
  m.doc() = "sfnn-bench's exploration trial, stepped from Python";
  py::register_exception<sfnn::MissingInputError>(m, "MissingInputError", PyExc_FileNotFoundError);
  py::register_exception<sfnn::DataError>(m, "DataError", PyExc_ValueError);
  py::register_exception<sfnn::UsageError>(m, "UsageError", PyExc_ValueError);
  m.def("strategies", &sfnn::exploration::strategy_names, "The registered strategies' names");
  m.def("objectives", &sfnn::exploration::objective_names, "The registered objectives' names");
  py::class_<Episode>(m, "Episode")
      .def(py::init<const std::string&, std::optional<std::uint64_t>, const std::string&, int,
                    const std::string&>(),
           py::arg("scenario"), py::arg("seed") = py::none(), py::arg("strategy") = "sfnn",
           py::arg("threads") = 1, py::arg("set_json") = "")
      .def_property_readonly("seed", &Episode::seed)
      .def_property_readonly("start_count", &Episode::start_count)
      .def_property_readonly("dof", &Episode::dof)
      .def_property_readonly("c_max", &Episode::c_max)
      .def_property_readonly("strategy", &Episode::strategy)
      .def_property_readonly("scenario_name", &Episode::scenario_name)
      .def_property_readonly("image_shape", &Episode::image_shape)
      .def_property_readonly("done", &Episode::done)
      .def_property_readonly("end", &Episode::end)
      .def_property_readonly("scans", &Episode::scans)
      .def("start_q_deg", &Episode::start_q_deg, py::arg("start"))
      .def("reset", &Episode::reset, py::arg("start") = py::none(), py::arg("q_deg") = py::none(),
           py::arg("seed") = py::none())
      .def("observation", &Episode::observation)
      .def("candidates", &Episode::candidates)
      .def("step", &Episode::step, py::arg("index") = py::none(), py::arg("q_deg") = py::none())
      .def("step_strategy", &Episode::step_strategy)
      .def("end_without_candidate", &Episode::end_without_candidate)
      .def("steps_csv", &Episode::steps_csv)
      .def("candidates_csv", &Episode::candidates_csv)
      .def("write", &Episode::write, py::arg("out_dir"));
}
