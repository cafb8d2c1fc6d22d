#include "support/test_support.h"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>

namespace fs = std::filesystem;

namespace sfnn::test {

std::string source_path(const std::string& relative) {
  return (fs::path(SFNN_SOURCE_DIR) / relative).string();
}

std::string fresh_temp_dir() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  std::string name = info ? std::string(info->test_suite_name()) + "." + info->name() : "test";
  for (char& c : name) {
    if (c == '/') c = '_';
  }
  // One folder per build tree (named by its CLI's path), so that two builds' test runs on one
  // machine (Release and sanitizers, say) do not clear each other's files.
  char tree[17];
  std::snprintf(tree, sizeof tree, "%016zx", std::hash<std::string>{}(SFNN_CLI_PATH));
  const fs::path dir = fs::temp_directory_path() / "sfnn-bench-tests" / tree / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir.string();
}

int spawn_cli(const std::vector<std::string>& arguments) {
  std::vector<char*> argv{const_cast<char*>(SFNN_CLI_PATH)};
  for (const std::string& a : arguments) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  const pid_t child = fork();
  if (child == 0) {
    const int null = open("/dev/null", O_WRONLY);
    dup2(null, 1);
    dup2(null, 2);
    execv(SFNN_CLI_PATH, argv.data());
    _exit(127);
  }
  return child;
}

CommandResult run_cli(const std::string& arguments) {
  return run_cli_with_file_size_limit(arguments, 0);
}

CommandResult run_cli_with_file_size_limit(const std::string& arguments, int file_size_kib) {
  const std::string limit =
      file_size_kib > 0 ? "ulimit -f " + std::to_string(file_size_kib) + "; trap '' XFSZ; " : "";
  const std::string command = limit + "'" + SFNN_CLI_PATH + "' " + arguments + " 2>&1";
  CommandResult result;
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return result;
  std::array<char, 4096> buffer{};
  std::size_t n = 0;
  while ((n = fread(buffer.data(), 1, buffer.size(), pipe)) > 0)
    result.output.append(buffer.data(), n);
  const int status = pclose(pipe);
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return result;
}

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

void write_file(const std::string& path, const std::string& content) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << content;
}

}  // namespace sfnn::test
