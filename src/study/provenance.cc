#include "study/provenance.h"

#include <sys/resource.h>
#include <unistd.h>

#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>

#include "core/config.h"
#include "detection/manhole_detector.h"
#include "perception/normals.h"
#include "render/snapshot.h"
#include "robot/collision/collision_world.h"
#include "robot/robot_model.h"
#include "sensor/ray_caster.h"
#include "world/mesh_io.h"

namespace sfnn::experiment {

std::string host_name() {
  char name[256] = {0};
  return gethostname(name, sizeof name - 1) == 0 ? std::string(name) : "?";
}

std::string cpu_model() {
  std::ifstream in("/proc/cpuinfo");
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("model name", 0) == 0) return line.substr(line.find(':') + 2);
  }
  return "?";
}

std::string git_commit(const std::string& config_file) {
  const std::filesystem::path dir = std::filesystem::absolute(config_file).parent_path();
  const std::string command = "git -C '" + dir.string() + "' rev-parse HEAD 2>/dev/null";
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return "?";
  char text[64] = {0};
  const bool ok = std::fgets(text, sizeof text, pipe) != nullptr;
  pclose(pipe);
  std::string commit = ok ? text : "?";
  while (!commit.empty() && (commit.back() == '\n' || commit.back() == '\r')) commit.pop_back();
  return commit.empty() ? "?" : commit;
}

std::string utc_now() {
  const std::time_t now = std::time(nullptr);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
  return text;
}

std::vector<std::pair<std::string, std::string>> library_versions() {
  return {{"embree", sensor::embree_version()},
          {"bullet", robot::bullet_version()},
          {"pcl", perception::pcl_version()},
          {"opencv", detection::opencv_version()},
          {"urdfdom", robot::urdfdom_version()},
          {"yaml-cpp", yaml_cpp_version()},
          {"eigen", eigen_version()},
          {"assimp", world::assimp_version()},
          {"osmesa", render::osmesa_version()}};
}

double peak_memory_mib() {
  struct rusage usage {};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_maxrss) / 1024.0;  // ru_maxrss is in KiB on Linux
}

}  // namespace sfnn::experiment
