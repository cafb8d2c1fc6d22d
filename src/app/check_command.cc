// `sfnn-bench check` (regression thresholds on a run) and `export` (a run as OMPL benchmark logs).

#include <algorithm>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "app/commands.h"
#include "core/error.h"
#include "core/log.h"
#include "study/ompl_export.h"
#include "study/thresholds.h"

namespace sfnn::app {

// Raised when a threshold fails: exit 1, the results already printed.
class ThresholdsFailed : public Error {
 public:
  explicit ThresholdsFailed(const std::string& message)
      : Error(static_cast<ExitCode>(1), message) {}
};

void add_check_command(CLI::App& app) {
  auto run_dir = std::make_shared<std::string>();
  auto file = std::make_shared<std::string>();
  CLI::App* check = app.add_subcommand(
      "check", "Check a run folder against regression thresholds; exit 1 when one fails");
  check->add_option("run_dir", *run_dir, "Run folder (of sfnn-bench run)")->required();
  check->add_option("--thresholds", *file, "Thresholds YAML (configs/thresholds.yaml)")->required();
  auto skipped = std::make_shared<std::vector<std::string>>();
  check
      ->add_option("--skip-metric", *skipped,
                   "Leave out the thresholds on this metric (e.g. step_ms under the sanitizers, "
                   "where timings mean nothing); repeatable")
      ->check(CLI::IsMember(experiment::threshold_metrics()));
  check->callback([run_dir, file, skipped] {
    std::vector<experiment::Threshold> thresholds;
    for (const experiment::Threshold& t : experiment::load_thresholds(*file)) {
      if (std::find(skipped->begin(), skipped->end(), t.metric) == skipped->end()) {
        thresholds.push_back(t);
      } else {
        std::printf("SKIP %s (metric %s left out)\n", t.name.c_str(), t.metric.c_str());
      }
    }
    const auto results = experiment::check_thresholds(thresholds, *run_dir);
    int failed = 0;
    for (const auto& r : results) {
      std::printf("%s\n", r.text.c_str());
      failed += !r.passed;
    }
    std::fflush(stdout);
    if (failed > 0) {
      throw ThresholdsFailed(std::to_string(failed) + " of " + std::to_string(results.size()) +
                             " thresholds failed for " + *run_dir);
    }
    log_info("all " + std::to_string(results.size()) + " thresholds hold for " + *run_dir);
  });

  auto format = std::make_shared<std::string>();
  auto export_dir = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>();
  CLI::App* exporter = app.add_subcommand(
      "export", "Write a run's trials as OMPL benchmark logs (one per map) for Planner Arena");
  exporter->add_option("--format", *format, "Format: ompl")
      ->required()
      ->check(CLI::IsMember({"ompl"}));
  exporter->add_option("run_dir", *export_dir, "Run folder")->required();
  exporter->add_option("--out", *out, "FILE.log: writes FILE_<map>.log for each map")->required();
  exporter->callback([format, export_dir, out] {
    for (const std::string& f : experiment::export_ompl(*export_dir, *out)) log_info("wrote " + f);
  });
}

}  // namespace sfnn::app
