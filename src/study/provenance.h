#pragma once

// How a run was made, for its run.yaml: the machine, the libraries that computed its results,
// the commit of the tree that holds its config, the inputs as read, the time and the memory it
// took.

#include <string>
#include <utility>
#include <vector>

#include "study/run_config.h"

namespace sfnn::experiment {

std::string host_name();
std::string cpu_model();
// The commit of the git tree holding `config_file`, "?" outside one.
std::string git_commit(const std::string& config_file);
std::string utc_now();  // "2026-12-17T16:37:42Z"
// Every library whose code computes a result, with its version (the module that wraps it says it).
std::vector<std::pair<std::string, std::string>> library_versions();
double peak_memory_mib();  // of this process so far

// What a run (or this shard of it) did, beside its config.
struct RunCounts {
  int shard = 0;
  int shards = 1;
  int trials_in_shard = 0;
  int trials_run_now = 0;  // less those a resumed run had finished
  int threads = 0;
  std::string started_utc;
  double wall_s = 0.0;
};

// The run's manifest: a folder with run.yaml holds a finished run.
std::string run_yaml(const RunConfig& config, const RunCounts& counts);
// The manifest of a merge: the folders merged and the trials they hold.
std::string merged_run_yaml(const RunConfig& config, const std::vector<std::string>& dirs,
                            int trials);

}  // namespace sfnn::experiment
