// Perception and detection may see only the DepthImage (DESIGN.md): no source of theirs, scoring
// aside, names the ground truth, the scan's simulator channels or the scene.

#include <gtest/gtest.h>

#include <filesystem>

#include "support/test_support.h"

namespace sfnn {
namespace {

TEST(NoGroundTruth, PerceptionAndDetectionSourcesNeverReachForIt) {
  namespace fs = std::filesystem;
  int files = 0;
  for (const char* module : {"src/perception", "src/detection"}) {
    for (const auto& entry : fs::directory_iterator(test::source_path(module))) {
      const std::string name = entry.path().filename().string();
      if (name.rfind("scoring.", 0) == 0 || name == "CMakeLists.txt") continue;
      ++files;
      const std::string text = test::read_file(entry.path().string());
      for (const char* forbidden : {"world/", "GroundTruth", "Gt", "sensor::Scan", "scan.labels",
                                    ".incidence", ".material", "detection/scoring.h"}) {
        EXPECT_EQ(text.find(forbidden), std::string::npos) << name << " mentions " << forbidden;
      }
    }
  }
  EXPECT_GE(files, 20);
}

}  // namespace
}  // namespace sfnn
