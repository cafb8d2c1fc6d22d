#pragma once

#include <string>
#include <vector>

#include "world/scene.h"

namespace sfnn::test {

// Absolute path of a file in the source tree, e.g. source_path("scenes/girder_b.yaml").
std::string source_path(const std::string& relative);
// A fresh, empty folder under the build's temporary folder, unique to the calling test.
std::string fresh_temp_dir();

struct CommandResult {
  int exit_code = -1;
  std::string output;  // stdout and stderr together
};
// Runs the built sfnn-bench with `arguments` (a shell-quoted string).
CommandResult run_cli(const std::string& arguments);
// The same with no file allowed past `file_size_kib` KiB (ulimit -f, SIGXFSZ ignored): each write
// past it fails with EFBIG, as on a full disk.
CommandResult run_cli_with_file_size_limit(const std::string& arguments, int file_size_kib);

// Starts the built sfnn-bench with `arguments` in a child process, its output discarded, and
// returns the child's pid at once (for tests that kill a run part-way).
int spawn_cli(const std::vector<std::string>& arguments);

std::string read_file(const std::string& path);
void write_file(const std::string& path, const std::string& content);

}  // namespace sfnn::test
