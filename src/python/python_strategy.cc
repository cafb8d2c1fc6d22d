#include "python/python_strategy.h"

#include <pybind11/embed.h>
#include <pybind11/numpy.h>

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <map>
#include <mutex>
#include <set>
#include <stdexcept>
#include <string>
#include <thread>

#include "core/error.h"
#include "core/format.h"
#include "exploration/strategy.h"
#include "python/observation.h"

namespace py = pybind11;

namespace sfnn::python {
namespace {

// Started once, by the first thread that needs it, and left running to the program's end (its
// objects outlive the trials; finalising under worker threads is not worth the risk).
// What the embedded interpreter is, for messages: the executable it takes its prefix from.
std::string interpreter_text() {
  return std::string("the embedded Python ") + PY_VERSION + " (" SFNN_PYTHON_EXECUTABLE ")";
}

void start_interpreter() {
  PyConfig config;
  PyConfig_InitIsolatedConfig(&config);  // pybind11's own settings, less two:
  config.isolated = 0;
  config.use_environment = 1;  // PYTHONPATH still reaches a policy's imports
  // Ctrl-C stops the run as it does without Python: a policy's KeyboardInterrupt would only
  // fail one trial and let the run go on.
  config.install_signal_handlers = 0;
  // The interpreter the build found, not the first python3 on PATH: an activated virtual
  // environment would become the prefix, and its packages (without numpy) the policy's.
  const PyStatus status =
      PyConfig_SetBytesString(&config, &config.program_name, SFNN_PYTHON_EXECUTABLE);
  if (PyStatus_Exception(status) != 0) {
    PyConfig_Clear(&config);
    throw std::runtime_error(status.err_msg != nullptr ? status.err_msg : "no program name");
  }
  py::initialize_interpreter(&config);
}

void ensure_interpreter() {
  static std::once_flag once;
  std::call_once(once, [] {
    if (Py_IsInitialized()) return;
    const char* home = std::getenv("PYTHONHOME");
    const std::string environment =
        home != nullptr ? std::string(" (PYTHONHOME is '") + home + "')" : std::string();
    try {
      start_interpreter();
    } catch (const std::exception& e) {
      throw ConfigError("python strategies: " + interpreter_text() + " did not start: " + e.what() +
                        environment);
    }
    // pybind11 looks numpy's C API up in a function-local static on its first array. Done here,
    // before any other thread can call a policy: two trials' first observations deadlock
    // otherwise (one waits in the static's guard holding the GIL, the other inside it for the GIL).
    try {
      py::module_::import("numpy");
      (void)py::array_t<std::uint16_t>(1);
      (void)py::array_t<float>(1);
      (void)py::array_t<double>(1);
    } catch (const py::error_already_set& e) {
      throw ConfigError("python strategies: " + interpreter_text() + " has no numpy: " + e.what() +
                        environment + "; install Debian's python3-numpy (scripts/setup.sh does)");
    }
    PyEval_SaveThread();  // every call below takes the GIL itself
  });
}

// Stops a policy that runs past its time: at the deadline it raises TimeoutError in the policy's
// thread. Python checks for it between bytecodes, so a policy blocked inside one C call
// (time.sleep) stops when that call returns. A policy that catches it and runs on (a retry loop
// under `except Exception`) gets, every second after, a PolicyTimeout, which derives from
// BaseException as KeyboardInterrupt does, so that only a bare `except:` can hold it.
class Watchdog {
 public:
  // Never destroyed: its thread waits to the program's end.
  static Watchdog& instance() {
    static Watchdog* watchdog = new Watchdog();
    return *watchdog;
  }

  // Watches the calling thread (which holds the GIL) for `seconds`.
  class Guard {
   public:
    explicit Guard(double seconds) : id_(PyThread_get_thread_ident()) {
      instance().watch(id_, std::chrono::steady_clock::now() +
                                std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                    std::chrono::duration<double>(seconds)));
    }
    ~Guard() {
      // A deadline that passed as the call returned leaves the exception pending: clear it.
      if (instance().unwatch(id_)) PyThreadState_SetAsyncExc(id_, nullptr);
    }
    bool fired() const { return instance().fired(id_); }

   private:
    unsigned long id_;
  };

 private:
  Watchdog() {
    std::thread([this] { run(); }).detach();
  }

  void watch(unsigned long id, std::chrono::steady_clock::time_point deadline) {
    std::lock_guard<std::mutex> lock(mutex_);
    deadlines_[id] = deadline;
    ++serial_[id];
    fired_.erase(id);
    wake_.notify_one();
  }
  bool unwatch(unsigned long id) {
    std::lock_guard<std::mutex> lock(mutex_);
    deadlines_.erase(id);
    return fired_.count(id) > 0;
  }
  bool fired(unsigned long id) {
    std::lock_guard<std::mutex> lock(mutex_);
    return fired_.count(id) > 0;
  }

  void run() {
    std::unique_lock<std::mutex> lock(mutex_);
    for (;;) {
      if (deadlines_.empty()) {
        wake_.wait(lock);
        continue;
      }
      auto first = deadlines_.begin();
      for (auto it = deadlines_.begin(); it != deadlines_.end(); ++it) {
        if (it->second < first->second) first = it;
      }
      if (wake_.wait_until(lock, first->second) == std::cv_status::no_timeout) continue;
      const unsigned long id = first->first;
      if (deadlines_.count(id) == 0 || deadlines_[id] > std::chrono::steady_clock::now()) continue;
      const bool again = fired_.count(id) > 0;
      const std::uint64_t serial = serial_[id];
      deadlines_[id] = std::chrono::steady_clock::now() + std::chrono::seconds(1);
      fired_.insert(id);
      lock.unlock();
      {
        py::gil_scoped_acquire gil;
        // The policy's thread ends a watch, or starts the next, only under the GIL: a watch
        // still the same now is still running, and the exception cannot land in a later call.
        bool running = false;
        {
          std::lock_guard<std::mutex> check(mutex_);
          running = deadlines_.count(id) > 0 && serial_[id] == serial;
        }
        // Made once, under the GIL; never freed (see ensure_interpreter()).
        static PyObject* const policy_timeout =
            PyErr_NewException("sfnn_bench.PolicyTimeout", PyExc_BaseException, nullptr);
        if (running) PyThreadState_SetAsyncExc(id, again ? policy_timeout : PyExc_TimeoutError);
      }
      lock.lock();
    }
  }

  std::mutex mutex_;
  std::condition_variable wake_;
  std::map<unsigned long, std::chrono::steady_clock::time_point> deadlines_;
  std::set<unsigned long> fired_;
  std::map<unsigned long, std::uint64_t> serial_;  // watches begun, per thread
};

// FUNCTION of FILE, each file executed once (call with the GIL).
py::object load_function(const std::string& spec, const std::string& base_dir) {
  const std::size_t colon = spec.rfind(':');
  if (colon == std::string::npos || colon == 0 || colon + 1 == spec.size()) {
    throw DataError("strategy 'python:" + spec + "': expected python:FILE.py:FUNCTION");
  }
  const std::filesystem::path file =
      std::filesystem::path(base_dir) / std::filesystem::path(spec.substr(0, colon));
  const std::string function = spec.substr(colon + 1);
  if (!std::filesystem::is_regular_file(file)) {
    throw MissingInputError("strategy 'python:" + spec + "': no file " + file.string());
  }
  static auto* modules = new std::map<std::string, py::object>();  // never freed: see above
  const std::string key = std::filesystem::absolute(file).lexically_normal().string();
  auto found = modules->find(key);
  if (found == modules->end()) {
    try {
      py::module_::import("sys").attr("path").attr("insert")(
          0, std::filesystem::path(key).parent_path().string());
      const py::module_ util = py::module_::import("importlib.util");
      const py::object spec_object = util.attr("spec_from_file_location")(
          "sfnn_policy_" + std::to_string(modules->size()), key);
      if (spec_object.is_none()) {  // importlib knows no loader for the file's suffix
        throw DataError(file.string() + ": not a Python file (expected python:FILE.py:FUNCTION)");
      }
      py::object module = util.attr("module_from_spec")(spec_object);
      spec_object.attr("loader").attr("exec_module")(module);
      found = modules->emplace(key, module).first;
    } catch (const py::error_already_set& e) {
      throw DataError(file.string() + ": " + e.what());
    }
  }
  if (!py::hasattr(found->second, function.c_str()) ||
      !PyCallable_Check(found->second.attr(function.c_str()).ptr())) {
    throw DataError(file.string() + ": no function '" + function + "'");
  }
  return found->second.attr(function.c_str());
}

class PythonStrategy final : public exploration::Strategy {
 public:
  PythonStrategy(std::string spec, py::object function, const exploration::ExplorationParams& p)
      : spec_(std::move(spec)),
        function_(std::move(function)),
        scores_(p.objectives),
        timeout_s_(p.external_strategy.step_timeout_s) {}
  ~PythonStrategy() override {
    py::gil_scoped_acquire gil;
    function_ = py::object();
  }

  std::string name() const override { return "python:" + spec_; }

  std::optional<exploration::Decision> choose(exploration::Step& step) override {
    const std::vector<int> around = step.examine_neighbours(/*check_motion=*/true);
    const exploration::Knowledge& k = step.knowledge();
    const std::uint64_t seed = step.rng().next_u64();
    py::gil_scoped_acquire gil;
    py::dict obs = observation_dict(view_of(k));
    obs["rng_seed"] = seed;
    const py::list candidates =
        candidate_list(step.candidates(), k.model, k.X_WB, {k.planes, k.manhole_centre}, scores_);
    const std::string at = name() + " at scan " + std::to_string(k.scans) + ": ";
    const std::string timed_out =
        at + "took longer than step_timeout_s " + format_double(timeout_s_) + " s";
    py::object answer;
    {
      const Watchdog::Guard watch(timeout_s_);
      try {
        answer = function_(obs, candidates);
      } catch (const py::error_already_set& e) {
        throw exploration::StrategyFailure(watch.fired() ? timed_out : at + e.what());
      }
      if (watch.fired()) throw exploration::StrategyFailure(timed_out);  // it caught the timeout
    }
    if (answer.is_none()) return std::nullopt;
    py::object index = answer;
    double score = std::numeric_limits<double>::quiet_NaN();
    if (py::isinstance<py::tuple>(answer) && py::len(answer) == 2) {
      index = answer[py::int_(0)];
      try {
        score = answer[py::int_(1)].cast<double>();
      } catch (const py::cast_error&) {
        throw exploration::StrategyFailure(at + "returned " + std::string(py::repr(answer)) +
                                           ", whose score is not a number");
      }
    }
    const std::optional<long long> i = index_value(index);
    if (!i) {
      throw exploration::StrategyFailure(
          at + "returned " + std::string(py::repr(answer)) + " (" +
          std::string(py::str(py::type::of(index).attr("__name__"))) +
          "); expected a candidate's index (an integer), (index, score) or None");
    }
    if (*i < 0 || *i >= static_cast<long long>(around.size())) {
      throw exploration::StrategyFailure(at + "returned index " + std::string(py::repr(index)) +
                                         " of " + std::to_string(around.size()) + " candidates");
    }
    const exploration::Candidate& c = step.candidate(around[static_cast<std::size_t>(*i)]);
    if (c.verdict != exploration::Verdict::kSafe) {
      throw exploration::StrategyFailure(at + "returned candidate " + std::to_string(*i) +
                                         ", which is " + exploration::to_string(c.verdict) + " (" +
                                         exploration::reason(c.verdict) + ")");
    }
    return exploration::Decision{around[static_cast<std::size_t>(*i)], score, -1};
  }

 private:
  std::string spec_;
  py::object function_;
  ObjectiveScores scores_;
  double timeout_s_;
};

}  // namespace

void register_python_strategies() {
  exploration::register_strategy_scheme(
      "python", "python:FILE.py:FUNCTION",
      [](const std::string& spec, const exploration::ExplorationParams& params,
         const std::string& base_dir) -> std::unique_ptr<exploration::Strategy> {
        ensure_interpreter();
        py::gil_scoped_acquire gil;
        py::object function = load_function(spec, base_dir);
        return std::make_unique<PythonStrategy>(spec, std::move(function), params);
      });
}

}  // namespace sfnn::python
