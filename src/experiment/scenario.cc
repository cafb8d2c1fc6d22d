#include "experiment/scenario.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <mutex>
#include <stdexcept>

#include "core/error.h"
#include "core/files.h"
#include "core/format.h"
#include "core/random.h"
#include "experiment/seeds.h"
#include "experiment/view_pipeline.h"
#include "robot/attachment.h"
#include "robot/collision/collision_world.h"
#include "robot/ellipsoids.h"
#include "robot/kinematics.h"
#include "world/free_space.h"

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

Eigen::AlignedBox3d read_box(const ConfigNode& node) {
  const MapReader map(node);
  const Vec3 lo = map.vec3("min", NumberRule::any("metres"));
  const Vec3 hi = map.vec3("max", NumberRule::any("metres"));
  if ((hi.array() <= lo.array()).any()) {
    map.get("max").fail_expected("a corner above 'min' on every axis");
  }
  map.finish();
  return Eigen::AlignedBox3d(lo, hi);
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

void read_prior_free(const ConfigNode& node, Scenario& s) {
  const MapReader p(node);
  s.start_margin = p.number_or("start_margin", NumberRule::between(0, 1, "metres"), s.start_margin);
  s.swept_from_default = p.boolean_or("swept_from_default_pose", s.swept_from_default);
  if (const auto boxes = p.find("boxes")) {
    for (const ConfigNode& box : boxes->elements()) s.free_boxes.push_back(read_box(box));
  }
  p.finish();
}

StartSampler read_start_sampler(const ConfigNode& node) {
  const MapReader m(node);
  StartSampler sp;
  sp.count = m.int_value("count", NumberRule::between(1, 10000, "poses"));
  sp.clearance = m.number_or("clearance", NumberRule::between(0, 0.5, "metres"), sp.clearance);
  sp.camera_inside =
      m.number_or("camera_inside", NumberRule::between(0, 2, "metres"), sp.camera_inside);
  sp.max_draws =
      m.int_value_or("max_draws", NumberRule::between(1, 10000000, "draws"), sp.max_draws);
  m.finish();
  return sp;
}

// `start_poses` (a list, in degrees) or `start_sampler`, exactly one.
void read_starts(const MapReader& map, Scenario& s) {
  const auto listed = map.find("start_poses");
  const auto sampler = map.find("start_sampler");
  if (listed && sampler) sampler->fail("give start_poses or start_sampler, not both");
  if (listed) {
    for (const ConfigNode& pose : listed->elements()) {
      s.start_poses_deg.push_back(read_numbers(pose, NumberRule::any("degrees"), 0));
    }
  } else if (sampler) {
    s.sampler = read_start_sampler(*sampler);
  } else {
    map.get("start_poses", "a list of start poses (degrees) or a start_sampler");
  }
}

}  // namespace

Scenario read_scenario(const ConfigNode& root) {
  const ConfigNode section = read_section(root, "scenario");
  const MapReader map(section);
  Scenario s;
  s.source = root.file();
  s.name = map.string("name");
  s.scene_file = map.file("scene", "scene file");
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
  if (const auto prior = map.find("prior_free")) read_prior_free(*prior, s);
  if (const auto exploration = map.find("exploration")) {
    s.exploration = exploration::read_exploration_params(*exploration);
  }
  read_starts(map, s);
  map.finish();
  return s;
}

Scenario load_scenario(const std::string& path) {
  require_readable_file(path, "scenario");
  return read_scenario(ConfigNode::parse_file(path));
}

LoadedScenario load_all(const Scenario& scenario) {
  world::Scene scene = world::load_scene(scenario.scene_file);
  robot::RobotModel model = robot::load_robot(scenario.urdf, scenario.robot_config);
  const world::BaseSite& site =
      scenario.base.empty()
          ? (scene.bases.empty() ? throw DataError(scenario.source + ": the scene has no base site")
                                 : scene.bases.front())
          : scene.base(scenario.base);
  const Pose X_WB = robot::attach_base(site);
  try {  // checked before any trial allocates it
    mapping::grid_geometry(scene.mesh.bounds(), scenario.map);
  } catch (const std::invalid_argument& e) {
    throw DataError(scenario.source + ": key 'scenario.map.resolution': " + e.what());
  }
  for (std::size_t i = 0; i < scenario.start_poses_deg.size(); ++i) {
    const robot::JointVector q = robot::q_from_degrees(scenario.start_poses_deg[i]);
    const std::string problem = model.check_q(q);
    if (!problem.empty()) {
      throw DataError(scenario.source + ": start_poses[" + std::to_string(i) + "]: " + problem);
    }
  }
  LoadedScenario loaded{
      scenario,
      std::move(scene),
      std::move(model),
      scenario.camera_file.empty() ? sensor::Intrinsics::structure_sensor()
                                   : sensor::load_intrinsics(scenario.camera_file),
      scenario.perception_file.empty()
          ? perception::PerceptionParams{}
          : perception::load_perception_params(scenario.perception_file),
      scenario.detection_file.empty() ? detection::DetectionParams{}
                                      : detection::load_detection_params(scenario.detection_file),
      X_WB,
      std::make_shared<PriorTruth>()};
  loaded.scenario.base = site.name;
  return loaded;
}

namespace {

std::string part_name(const world::GroundTruth& truth, int id) {
  const world::Part* part = truth.part(id);
  return part ? part->name : "#" + std::to_string(id);
}

// A link no joint moves touches the steel in every pose: the base is in the wrong place.
void check_stationary_links_clear(const LoadedScenario& loaded, robot::CollisionWorld& audit,
                                  const std::vector<bool>& stationary) {
  const robot::RobotModel& model = loaded.model;
  const robot::CollisionReport at_default = audit.check(loaded.X_WB, model.default_q());
  for (const robot::Proximity& p : at_default.contacts) {
    if (p.link_b == robot::Proximity::kScene && stationary[static_cast<std::size_t>(p.link_a)]) {
      throw DataError(loaded.scenario.source + ": base '" + loaded.scenario.base + "': link '" +
                      model.links()[static_cast<std::size_t>(p.link_a)].name +
                      "' (which no joint moves) touches scene part '" +
                      part_name(loaded.scene.truth, p.part) + "' in every pose (" +
                      format_double(p.distance) + " m): move the base");
    }
  }
}

// Uniform draws in the joint limits, in whole degrees, kept when the moving links keep the
// clearance, the camera is inside the tunnel, and the start scan does not already show the
// feature the scenario stops on.
class StartDraws {
 public:
  StartDraws(const LoadedScenario& loaded, robot::CollisionWorld& audit,
             const std::vector<bool>& stationary)
      : loaded_(loaded),
        sampler_(*loaded.scenario.sampler),
        audit_(audit),
        stationary_(stationary),
        walls_(loaded.scene.truth),
        view_(loaded.scene, loaded.intrinsics, ideal_, loaded.perception, loaded.detection, 1),
        lower_(loaded.model.lower_limits()),
        upper_(loaded.model.upper_limits()) {}

  std::optional<robot::JointVector> try_one(Rng& rng) {
    const robot::RobotModel& model = loaded_.model;
    robot::JointVector q(model.dof());
    for (int j = 0; j < model.dof(); ++j) q[j] = rng.uniform(lower_[j], upper_[j]);
    // Whole degrees, as the visited database stores poses.
    for (int j = 0; j < model.dof(); ++j) q[j] = deg_to_rad(std::round(rad_to_deg(q[j])));
    if (!model.within_limits(q)) return std::nullopt;
    if (moving_clearance(audit_.check(loaded_.X_WB, q)) < sampler_.clearance) {
      ++refused_audit_;
      return std::nullopt;
    }
    const Pose X_WC = robot::camera_pose(model, loaded_.X_WB, q);
    if (!walls_.empty() && walls_.at(X_WC.translation()).depth < sampler_.camera_inside) {
      ++refused_outside_;
      return std::nullopt;
    }
    const ViewResult& r = view_.run(X_WC, 0);
    const Scenario& s = loaded_.scenario;
    if ((s.stop_on.tunnel && r.found.tunnel.found()) ||
        (s.stop_on.manhole && r.found.manhole.found())) {
      ++refused_found_;
      return std::nullopt;
    }
    return q;
  }

  // Why draws were refused, for the message when none is kept.
  std::string refusals() const {
    return std::to_string(refused_audit_) + " nearer the steel than clearance " +
           format_double(sampler_.clearance) + " m, " + std::to_string(refused_outside_) +
           " with the camera outside the tunnel, " + std::to_string(refused_found_) +
           " with the feature already in view";
  }

 private:
  double moving_clearance(const robot::CollisionReport& r) const {
    for (const robot::Proximity& p : r.near) {  // nearest first
      if (p.link_b == robot::Proximity::kScene && stationary_[static_cast<std::size_t>(p.link_a)])
        continue;
      return p.distance;
    }
    return std::numeric_limits<double>::infinity();
  }

  const LoadedScenario& loaded_;
  const StartSampler& sampler_;
  robot::CollisionWorld& audit_;
  const std::vector<bool>& stationary_;
  const world::TunnelWalls walls_;
  const sensor::NoNoise ideal_;
  ViewPipeline view_;
  const robot::JointVector lower_, upper_;
  int refused_audit_ = 0, refused_outside_ = 0, refused_found_ = 0;
};

}  // namespace

robot::JointVector start_pose(const LoadedScenario& loaded, int index) {
  const Scenario& s = loaded.scenario;
  if (index < 0 || index >= s.start_count()) {
    throw UsageError("start " + std::to_string(index) + ": scenario '" + s.name +
                     "' has starts 0 to " + std::to_string(s.start_count() - 1));
  }
  if (!s.sampler) return robot::q_from_degrees(s.start_poses_deg[static_cast<std::size_t>(index)]);

  const StartSampler& sampler = *s.sampler;
  robot::CollisionOptions options;
  options.distance_range = std::max(options.distance_range, 2 * sampler.clearance);
  robot::CollisionWorld audit(loaded.model, loaded.scene.mesh, loaded.scene.truth, options);
  // A stationary link (the base turret, round about its yaw axis) is as near the steel in every
  // pose, where the base stands decides it: it must not touch, but the clearance is asked of the
  // links a pose moves.
  const std::vector<bool> stationary = robot::stationary_ellipsoids(loaded.model);
  check_stationary_links_clear(loaded, audit, stationary);
  StartDraws draws(loaded, audit, stationary);
  Rng rng(stream_seed(s.seed, Stream::kStartPose,
                      StreamKey(loaded.scene.name).trial(s.base, index, "")));
  for (int draw = 0; draw < sampler.max_draws; ++draw) {
    const std::optional<robot::JointVector> q = draws.try_one(rng);
    if (q) return *q;
  }
  throw DataError(s.source + ": start_sampler found no start pose " + std::to_string(index) +
                  " in " + std::to_string(sampler.max_draws) + " draws (" + draws.refusals() +
                  "; the rest outside the joint limits)");
}

std::uint64_t strategy_seed(const LoadedScenario& loaded, const std::string& label, int start_index,
                            std::uint64_t run_seed) {
  return stream_seed(run_seed, Stream::kStrategy,
                     StreamKey(loaded.scene.name).trial(loaded.scenario.base, start_index, label));
}

exploration::TrialSetup trial_setup(const LoadedScenario& loaded, const std::string& strategy,
                                    int start_index, const robot::JointVector& q_start,
                                    std::uint64_t run_seed, int threads) {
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
  t.start_margin = s.start_margin;
  if (s.swept_from_default) t.swept_from = loaded.model.default_q();
  t.free_boxes = s.free_boxes;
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
  t.strategy_seed = strategy_seed(loaded, strategy, start_index, run_seed);
  t.threads = threads;
  return t;
}

}  // namespace sfnn::experiment
