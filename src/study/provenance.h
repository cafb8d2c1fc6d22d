#pragma once

// How a run was made, for its run.yaml: the machine, the libraries that computed its results,
// the commit of the tree that holds its config, the time and the memory it took.

#include <string>
#include <utility>
#include <vector>

namespace sfnn::experiment {

std::string host_name();
std::string cpu_model();
// The commit of the git tree holding `config_file`, "?" outside one.
std::string git_commit(const std::string& config_file);
std::string utc_now();  // "2026-12-17T16:37:42Z"
// Every library whose code computes a result, with its version (the module that wraps it says it).
std::vector<std::pair<std::string, std::string>> library_versions();
double peak_memory_mib();  // of this process so far

}  // namespace sfnn::experiment
