// The robot's side (perception, detection, mapping, exploration) may see only the DepthImage and
// what it makes of it (DESIGN.md): no source of theirs, scoring aside, names the ground truth, the
// scan's simulator channels, the scene, the Bullet audit or the experiment harness.

#include <gtest/gtest.h>

#include <filesystem>

#include "support/test_support.h"

namespace sfnn {
namespace {

TEST(NoGroundTruth, TheRobotsSideNeverReachesForIt) {
  namespace fs = std::filesystem;
  int files = 0;
  for (const char* module : {"src/perception", "src/detection", "src/mapping", "src/exploration"}) {
    for (const auto& entry : fs::directory_iterator(test::source_path(module))) {
      const std::string name = entry.path().filename().string();
      if (name.rfind("scoring.", 0) == 0 || name == "CMakeLists.txt") continue;
      ++files;
      const std::string text = test::read_file(entry.path().string());
      for (const char* forbidden :
           {"world/", "GroundTruth", "Gt", "sensor::Scan", "scan.labels", ".incidence", ".material",
            "detection/scoring.h", "robot/collision", "CollisionWorld", "simulation/", "study/"}) {
        EXPECT_EQ(text.find(forbidden), std::string::npos) << name << " mentions " << forbidden;
      }
    }
  }
  EXPECT_GE(files, 50);
}

}  // namespace
}  // namespace sfnn
