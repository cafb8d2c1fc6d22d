// The one output mechanism: whole files or none, nothing left behind, folders cleared of an
// earlier run's files; and the input rules (regular files, size limit).

#include "core/files.h"

#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/stat.h>

#include <algorithm>
#include <csignal>
#include <filesystem>
#include <string>

#include "core/error.h"
#include "support/error_matchers.h"
#include "support/test_support.h"

namespace sfnn {
namespace {

namespace fs = std::filesystem;
using test::error_of;

std::vector<std::string> files_in(const std::string& dir) {
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(dir)) names.push_back(entry.path().filename());
  std::sort(names.begin(), names.end());
  return names;
}

TEST(Files, AFailedWriteKeepsTheOldFileAndLeavesNoTemporary) {
  const std::string dir = test::fresh_temp_dir();
  write_text_file(dir + "/a.txt", "old");
  EXPECT_EQ(error_of([&] {
              write_file_atomically(dir + "/a.txt", [](const std::string& temporary) {
                test::write_file(temporary, "half");
                throw IoError("disk full");
              });
            }),
            "disk full");
  EXPECT_EQ(test::read_file(dir + "/a.txt"), "old");
  EXPECT_EQ(files_in(dir), std::vector<std::string>{"a.txt"});
  // A writer that reports success but wrote nothing is a failed write too.
  EXPECT_EQ(error_of([&] { write_file_atomically(dir + "/b.png", [](const std::string&) {}); }),
            dir + "/b.png: cannot write: nothing was written");
  EXPECT_EQ(files_in(dir), std::vector<std::string>{"a.txt"});
}

TEST(Files, TheTemporaryKeepsTheExtensionForLibrariesThatChooseTheFormatByIt) {
  const std::string dir = test::fresh_temp_dir();
  std::string seen;
  write_file_atomically(dir + "/depth.png", [&](const std::string& temporary) {
    seen = temporary;
    test::write_file(temporary, "x");
  });
  EXPECT_EQ(fs::path(seen).parent_path(), fs::path(dir));
  EXPECT_EQ(fs::path(seen).extension(), ".png");
  EXPECT_EQ(fs::path(seen).filename().string().rfind(".tmp-", 0), 0u) << seen;
}

TEST(Files, AWriteOverTheFileSizeLimitIsAnIoErrorNamingTheFile) {
  // What a full disk does to write(2), without filling one: EFBIG past RLIMIT_FSIZE.
  const std::string dir = test::fresh_temp_dir();
  struct rlimit old_limit {};
  getrlimit(RLIMIT_FSIZE, &old_limit);
  const auto old_handler = std::signal(SIGXFSZ, SIG_IGN);
  struct rlimit limit = old_limit;
  limit.rlim_cur = 4096;
  setrlimit(RLIMIT_FSIZE, &limit);
  const std::string message =
      error_of([&] { write_text_file(dir + "/big.csv", std::string(1 << 20, 'x')); });
  setrlimit(RLIMIT_FSIZE, &old_limit);
  std::signal(SIGXFSZ, old_handler);
  EXPECT_EQ(message, dir + "/big.csv: write failed: File too large");
  EXPECT_TRUE(files_in(dir).empty());
}

TEST(Files, PrepareOutputFolderRemovesTheEarlierRunsFilesManifestFirst) {
  const std::string dir = test::fresh_temp_dir();
  for (const char* name : {"scan.yaml", "depth.png", "scan_03_depth.png", "scan_12_planes.png",
                           ".tmp-1-2-cloud.pcd", "notes.txt"}) {
    test::write_file(dir + "/" + name, "earlier");
  }
  fs::create_directory(dir + "/scan_sub");  // a folder is not an output file: kept
  prepare_output_folder(dir, {"scan.yaml"}, {"depth.png", "cloud.pcd", "scan_*"});
  EXPECT_EQ(files_in(dir), (std::vector<std::string>{"notes.txt", "scan_sub"}));
  // It creates the folder when there is none.
  prepare_output_folder(dir + "/new/deeper", {"m.yaml"}, {});
  EXPECT_TRUE(fs::is_directory(dir + "/new/deeper"));
}

TEST(Files, OnlyRegularFilesWithinTheSizeLimitAreRead) {
  const std::string dir = test::fresh_temp_dir();
  EXPECT_EQ(error_of([] { read_text_file("/dev/zero", "config file"); }),
            "config file '/dev/zero' is not a regular file (a device, FIFO or socket)");
  ASSERT_EQ(mkfifo((dir + "/fifo").c_str(), 0600), 0);
  EXPECT_EQ(error_of([&] { read_text_file(dir + "/fifo", "URDF"); }),
            "URDF '" + dir + "/fifo' is not a regular file (a device, FIFO or socket)");
  EXPECT_EQ(error_of([&] { read_text_file(dir, "scene"); }),
            "scene '" + dir + "' is a folder, not a file");
  test::write_file(dir + "/big.yaml", std::string(101, '#'));
  EXPECT_EQ(error_of([&] { read_text_file(dir + "/big.yaml", "config file", 100); }),
            "config file '" + dir + "/big.yaml' has 101 bytes; the limit is 100");
  EXPECT_EQ(read_text_file(dir + "/big.yaml", "config file", 101).size(), 101u);
}

}  // namespace
}  // namespace sfnn
