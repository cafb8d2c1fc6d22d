#include "study/provenance.h"

#include <sys/resource.h>
#include <unistd.h>

#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>

#include <set>
#include <thread>

#include "core/config.h"
#include "core/files.h"
#include "core/yaml_writer.h"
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

std::string run_yaml(const RunConfig& config, const RunCounts& counts) {
  YamlWriter out;
  out.comment("How this run was made; written last: a folder with run.yaml holds a finished run");
  out.begin_map().key("run").begin_map();
  out.key("name").value(config.name).key("config").value(config.source);
  out.key("seed").value(std::to_string(config.seed));
  out.key("shard").value(std::to_string(counts.shard) + "/" + std::to_string(counts.shards));
  out.key("trials_in_shard").value(counts.trials_in_shard);
  out.key("trials_run_now").value(counts.trials_run_now);
  out.key("threads").value(counts.threads);
  out.key("commit").value(git_commit(config.source));
  out.key("host").value(host_name()).key("cpu").value(cpu_model());
  out.key("cores").value(static_cast<int>(std::thread::hardware_concurrency()));
  out.key("libraries").begin_map();
  for (const auto& [name, version] : library_versions()) out.key(name).value(version);
  out.end_map();
  // The inputs as read, so the run can be read without the tree at its commit.
  out.key("config_as_run").literal(config.text);
  out.key("scenarios_as_run").begin_map();
  std::set<std::string> written;
  for (const MapEntry& map : config.maps) {
    if (!written.insert(map.scenario_file).second) continue;
    out.key(map.scenario_file).literal(read_text_file(map.scenario_file, "scenario"));
  }
  out.end_map();
  out.key("started_utc").value(counts.started_utc);
  out.key("wall_time_s").value(counts.wall_s);
  out.key("peak_memory_mib").value(peak_memory_mib());
  out.end_map().end_map();
  return out.str();
}

std::string merged_run_yaml(const RunConfig& config, const std::vector<std::string>& dirs,
                            int trials) {
  YamlWriter out;
  out.begin_map().key("run").begin_map();
  out.key("name").value(config.name).key("merged_from").begin_list();
  for (const std::string& d : dirs) out.value(d);
  out.end_list();
  out.key("trials").value(trials);
  out.end_map().end_map();
  return out.str();
}

}  // namespace sfnn::experiment
