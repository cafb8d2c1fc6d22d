#include "simulation/scenario.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <mutex>
#include <stdexcept>

#include "core/error.h"
#include "core/files.h"
#include "core/format.h"
#include "core/plain_name.h"
#include "core/random.h"
#include "robot/attachment.h"
#include "robot/collision/collision_world.h"
#include "robot/ellipsoids.h"
#include "robot/kinematics.h"
#include "simulation/seeds.h"
#include "simulation/view_pipeline.h"
#include "world/free_space.h"
#include "world/scene_family.h"

namespace sfnn::experiment {
namespace {

// A registered model's name, a noise file (relative to the scenario), or an inline `noise:` map.
std::unique_ptr<sensor::NoiseModel> read_noise(const ConfigNode& node) {
  if (node.kind() != ConfigNode::Kind::kScalar) return sensor::read_noise_model(node);
  const std::string text = node.to_string();
  for (const std::string& name : sensor::noise_model_names()) {
    if (text == name) return sensor::make_noise_model(name);
  }
  if (text.size() < 5 || text.substr(text.size() - 5) != ".yaml") {
    node.to_choice(sensor::noise_model_names());  // fails naming the known models
  }
  return sensor::load_noise_model(node.to_existing_file("noise config"));
}

}  // namespace

struct PriorTruth {
  std::once_flag once;
  mapping::GridGeometry grid;
  std::unique_ptr<world::MeshCells> steel;
  std::unique_ptr<world::TunnelWalls> walls;
};

namespace {

void read_stop_on(const ConfigNode& stop, Scenario& s) {
  s.stop_on.tunnel = s.stop_on.manhole = false;
  for (const ConfigNode& feature : stop.elements()) {
    const std::string name = feature.to_choice({"tunnel", "manhole"});
    (name == "tunnel" ? s.stop_on.tunnel : s.stop_on.manhole) = true;
  }
  if (!s.stop_on.tunnel && !s.stop_on.manhole) stop.fail_expected("at least one feature");
}

void read_sensor(const ConfigNode& node, Scenario& s) {
  const MapReader sensor(node);
  s.camera_file = sensor.file_or("camera", "camera config");
  if (const auto noise = sensor.find("noise")) s.noise = read_noise(*noise);
  s.encoder_error_deg =
      sensor.number_or("encoder_error_deg", NumberRule::between(0, 10, "degrees"), 0.0);
  sensor.finish();
}

}  // namespace

Scenario read_scenario(const ConfigNode& root) {
  const ConfigNode section = read_section(root, "scenario");
  const MapReader map(section);
  Scenario s;
  s.source = root.file();
  s.name = plain_name(map, "name");  // a map label by default
  s.scene_file = world::scene_reference(
      map.get("scene", "a scene file, or FAMILY.yaml#I for scene I of a family"));
  s.urdf = map.file("robot", "URDF");
  s.robot_config = map.file_or("robot_config", "robot config");
  s.base = map.string_or("base", "");
  s.c_max = map.int_value_or("c_max", NumberRule::between(1, 1000, "scans"), 20);
  if (const auto stop = map.find("stop_on")) read_stop_on(*stop, s);
  s.seed = static_cast<std::uint64_t>(
      map.integer_or("seed", NumberRule::non_negative_integer("a seed"), 1));
  s.noise = sensor::make_noise_model("none");
  if (const auto sensor_node = map.find("sensor")) read_sensor(*sensor_node, s);
  s.perception_file = map.file_or("perception", "perception config");
  s.detection_file = map.file_or("detection", "detection config");
  if (const auto map_node = map.find("map")) s.map = mapping::read_map_params(*map_node);
  if (const auto prior = map.find("prior_free")) s.prior_free = read_params<PriorFree>(*prior);
  if (const auto exploration = map.find("exploration")) {
    s.exploration = exploration::read_exploration_params(*exploration);
  }
  s.starts = read_start_protocol(map.get("starts", "a map with the start protocol"));
  map.finish();
  return s;
}

Scenario load_scenario(const std::string& path, const std::vector<ConfigOverride>& overrides) {
  require_readable_file(path, "scenario");
  return read_scenario(ConfigNode::parse_file(path).with_overrides(overrides, "scenario"));
}

Scenario on_scene(Scenario scenario, const std::string& scene_reference) {
  scenario.scene_file = scene_reference;
  if (const auto drawn = world::family_scene(scene_reference)) {
    scenario.name = world::scene_name(world::load_scene_family(drawn->family_file), drawn->index);
  }
  return scenario;
}

namespace {

void check_loadable(const Scenario& scenario, const world::Scene& scene,
                    const robot::RobotModel& model) {
  try {  // checked before any trial allocates it
    mapping::grid_geometry(scene.mesh.bounds(), scenario.map);
  } catch (const std::invalid_argument& e) {
    throw DataError(scenario.source + ": key 'scenario.map.resolution': " + e.what());
  }
  for (std::size_t i = 0; i < scenario.starts.poses_deg.size(); ++i) {
    const robot::JointVector q = robot::q_from_degrees(scenario.starts.poses_deg[i]);
    const std::string problem = model.check_q(q);
    if (!problem.empty()) {
      throw DataError(scenario.source + ": starts.poses[" + std::to_string(i) + "]: " + problem);
    }
  }
}

// The scenario with its scene and robot; the rest is taken from `like` where the scenario names
// the same files, else loaded.
LoadedScenario assemble(const Scenario& scenario, std::shared_ptr<const world::Scene> scene,
                        robot::RobotModel model, const LoadedScenario* like) {
  check_loadable(scenario, *scene, model);
  if (scenario.base.empty() && scene->bases.empty()) {
    throw DataError(scenario.source + ": the scene has no base site");
  }
  const world::BaseSite& site = [&]() -> const world::BaseSite& {
    if (scenario.base.empty()) return scene->bases.front();
    try {
      return scene->base(scenario.base);
    } catch (const UsageError& e) {  // the scenario's key, not a command line's
      throw DataError(scenario.source + ": key 'scenario.base': " + e.what());
    }
  }();
  const Pose X_WB = robot::attach_base(site);
  const Scenario* was = like ? &like->scenario : nullptr;
  const bool same_grid =
      was && like->shared_scene == scene && was->map.resolution == scenario.map.resolution;
  LoadedScenario loaded{
      scenario,
      scene,
      *scene,
      std::move(model),
      was && was->camera_file == scenario.camera_file ? like->intrinsics
      : scenario.camera_file.empty()                  ? sensor::Intrinsics::structure_sensor()
                                     : sensor::load_intrinsics(scenario.camera_file),
      was && was->perception_file == scenario.perception_file ? like->perception
      : scenario.perception_file.empty()
          ? perception::PerceptionParams{}
          : perception::load_perception_params(scenario.perception_file),
      was && was->detection_file == scenario.detection_file ? like->detection
      : scenario.detection_file.empty()                     ? detection::DetectionParams{}
                                        : detection::load_detection_params(scenario.detection_file),
      X_WB,
      same_grid ? like->prior_truth : std::make_shared<PriorTruth>()};
  loaded.scenario.base = site.name;
  return loaded;
}

}  // namespace

LoadedScenario load_all(const Scenario& scenario) {
  auto scene = std::make_shared<const world::Scene>(world::load_scene(scenario.scene_file));
  return assemble(scenario, std::move(scene),
                  robot::load_robot(scenario.urdf, scenario.robot_config), nullptr);
}

LoadedScenario load_like(const Scenario& scenario, const LoadedScenario& like) {
  const Scenario& was = like.scenario;
  auto scene = scenario.scene_file == was.scene_file
                   ? like.shared_scene
                   : std::make_shared<const world::Scene>(world::load_scene(scenario.scene_file));
  robot::RobotModel model = scenario.urdf == was.urdf && scenario.robot_config == was.robot_config
                                ? like.model
                                : robot::load_robot(scenario.urdf, scenario.robot_config);
  return assemble(scenario, std::move(scene), std::move(model), &like);
}

namespace {

// The seed of a trial's strategy draws (RAND's choices, the sampler's poses); `label` is the
// strategy's or variant's name. Keyed here only, for trial_setup.
std::uint64_t strategy_seed(const LoadedScenario& loaded, const std::string& label, int start_index,
                            std::uint64_t run_seed) {
  return stream_seed(run_seed, Stream::kStrategy,
                     StreamKey(loaded.scene.name).trial(loaded.scenario.base, start_index, label));
}

// The truth's tunnel seen from the base: its up axis, and where along its axis (from its centre)
// the open start and the base lie; none without a tunnel or with the base before the start.
struct TunnelAtBase {
  const world::GtTunnel& tunnel;
  Vec3 up;
  double start = 0.0, base = 0.0;
};
std::optional<TunnelAtBase> tunnel_at_base(const LoadedScenario& loaded) {
  const auto& tunnel = loaded.scene.truth.tunnel;
  if (!tunnel) return std::nullopt;
  const Vec3 up = tunnel->axis.cross(tunnel->width_axis).normalized();
  const double start = -0.5 * tunnel->length;
  const double base = tunnel->axis.dot(loaded.X_WB.translation() - tunnel->centre);
  if (!(base > start)) return std::nullopt;
  return TunnelAtBase{*tunnel, up, start, base};
}

// The box around the tunnel's cross-section from its open start to the base's place along the
// axis. (Its corners from the centre, as it has always been computed: a box built from the floor
// instead can differ in the last bit, and move a cell on its face.)
std::optional<Eigen::AlignedBox3d> walked_corridor(const LoadedScenario& loaded) {
  const auto at = tunnel_at_base(loaded);
  if (!at) return std::nullopt;
  const world::GtTunnel& t = at->tunnel;
  Eigen::AlignedBox3d box;
  for (const double along : {at->start, at->base}) {
    for (const double across : {-0.5, 0.5}) {
      for (const double high : {-0.5, 0.5}) {
        box.extend(t.centre + along * t.axis + across * t.width * t.width_axis +
                   high * t.height * at->up);
      }
    }
  }
  return box;
}

// The walked path's box (PriorFree::WalkedPath), from the floor.
std::optional<Eigen::AlignedBox3d> walked_path(const LoadedScenario& loaded,
                                               const PriorFree::WalkedPath& w) {
  const auto at = tunnel_at_base(loaded);
  if (!at) return std::nullopt;
  const world::GtTunnel& t = at->tunnel;
  const Vec3 floor = t.centre - 0.5 * t.height * at->up;
  Eigen::AlignedBox3d box;
  for (const double along : {at->start, at->base + w.past_base}) {
    for (const double across : {-0.5 * w.width, 0.5 * w.width}) {
      for (const double high : {w.bottom, w.top}) {
        box.extend(floor + along * t.axis + across * t.width_axis + high * at->up);
      }
    }
  }
  return box;
}

}  // namespace

exploration::TrialSetup trial_setup(const LoadedScenario& loaded, const std::string& strategy,
                                    int start_index, const robot::JointVector& q_start,
                                    std::uint64_t run_seed, int threads, const std::string& label) {
  const Scenario& s = loaded.scenario;
  exploration::TrialSetup t;
  t.model = &loaded.model;
  t.X_WB = loaded.X_WB;
  t.base = s.base;
  t.start = q_start;
  t.strategy = strategy;
  t.exploration = s.exploration;
  t.perception = loaded.perception;
  t.detection = loaded.detection;
  t.intrinsics = loaded.intrinsics;
  t.map = s.map;
  t.map_bounds = loaded.scene.mesh.bounds();
  t.start_margin = s.prior_free.start_margin;
  if (s.prior_free.swept_from_default) t.swept_from = loaded.model.default_q();
  for (const PriorFree::Box& box : s.prior_free.boxes) t.free_boxes.emplace_back(box.min, box.max);
  if (s.prior_free.walked_corridor) {
    const auto corridor = walked_corridor(loaded);
    if (!corridor) {
      throw DataError(s.source +
                      ": key 'scenario.prior_free.walked_corridor': the scene's truth "
                      "has no tunnel, or the base lies before its open start");
    }
    t.free_boxes.push_back(*corridor);
  }
  if (s.prior_free.walked_path.width > 0.0) {
    const auto path = walked_path(loaded, s.prior_free.walked_path);
    if (!path) {
      throw DataError(s.source +
                      ": key 'scenario.prior_free.walked_path': the scene's truth "
                      "has no tunnel, or the base lies before its open start");
    }
    t.free_boxes.push_back(*path);
  }
  // The prior is the scenario's statement; the simulator keeps it true: no prior free cell holds
  // steel or lies beyond a wall (those are left unknown, as they would be to a robot that swept
  // the rest of the region without touching anything).
  std::shared_ptr<PriorTruth> truth = loaded.prior_truth;
  const LoadedScenario* scene = &loaded;
  const mapping::GridGeometry grid = mapping::grid_geometry(t.map_bounds, t.map);
  t.prior_is_free = [truth, scene, grid](const mapping::OccupancyMap& map,
                                         const mapping::CellIndex& c) {
    std::call_once(truth->once, [&] {
      truth->grid = grid;
      truth->steel =
          std::make_unique<world::MeshCells>(scene->scene.mesh, grid.origin, grid.cell, grid.dims);
      truth->walls = std::make_unique<world::TunnelWalls>(scene->scene.truth);
    });
    if (truth->grid.cell != map.resolution() || truth->grid.dims != map.dims()) {
      throw std::logic_error("prior truth built for another grid: give each map a LoadedScenario");
    }
    if (truth->steel->touched(c)) return false;
    return truth->walls->empty() || truth->walls->at(map.centre_of(c)).depth > 0.0;
  };
  t.c_max = s.c_max;
  t.stop_on = s.stop_on;
  t.strategy_seed = strategy_seed(loaded, label.empty() ? strategy : label, start_index, run_seed);
  t.threads = threads;
  return t;
}

}  // namespace sfnn::experiment
