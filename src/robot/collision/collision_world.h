#pragma once

// The simulator's ground truth of contact (Bullet behind this header): the scene mesh as one
// static triangle-mesh body and every link as its bounding ellipsoid (robots/climber.yaml). It
// measures the robot against the scene and the robot's non-adjacent links against each other,
// at one pose or along a joint motion. The simulator audits every move with it; strategies never
// see it.

#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/name_table.h"
#include "core/types.h"
#include "robot/robot_model.h"
#include "world/ground_truth.h"
#include "world/mesh.h"

namespace sfnn::robot {

struct CollisionOptions {
  // Pairs farther apart than this are not measured, m.
  double distance_range = 0.10;
  // A pair this close or closer is a contact, m (0: touching or penetrating).
  double contact_distance = 0.0;
  // Along a motion, the largest step of any robot point between two samples where the robot is
  // nearer than this to something, m; farther away, steps are as long as the clearance allows.
  double sweep_step = 0.005;

  // "" when usable, else what is wrong.
  std::string check() const;
};

// How a link-to-scene distance was measured.
enum class Measure {
  kMesh,   // Bullet, link ellipsoid against the nearest scene triangle (links against links too)
  kPlane,  // exactly, against the plane of the planar part whose triangle Bullet found
  kWall,   // exactly, against the inner face of a tunnel wall plate (world::TunnelWalls): this
           // also finds a link that lies wholly beyond a wall, which touches no triangle
};
const NameTable<Measure>& measures();
const char* to_string(Measure measure);

// Two bodies near each other.
struct Proximity {
  static constexpr int kScene = -1;
  int link_a = 0;       // index into RobotModel::links()
  int link_b = kScene;  // another link (link_a < link_b), or kScene
  // Signed, m: the clearance, or < 0 the penetration depth. Against the scene, the depth past
  // the inner (tunnel-side) surface: the plane of a planar part, the wall plate's inner face.
  double distance = 0.0;
  Vec3 point_a = Vec3::Zero();  // nearest (deepest) point on a, world
  Vec3 point_b = Vec3::Zero();  // and on b
  int triangle = -1;            // the scene triangle, when Bullet measured it
  std::uint16_t part = 0;       // the scene part (world::GroundTruth::part), 0 for none
  Measure measure = Measure::kMesh;
};

struct CollisionReport {
  // The smallest signed distance over all pairs, +inf when every pair is beyond distance_range.
  double min_distance = std::numeric_limits<double>::infinity();
  std::vector<Proximity> near;      // every pair within distance_range, nearest first
  std::vector<Proximity> contacts;  // those within contact_distance, deepest first

  bool in_contact() const { return !contacts.empty(); }
  const Proximity* closest() const { return near.empty() ? nullptr : &near.front(); }
  // Every link in a contact (against the scene or another link), ascending, each once.
  std::vector<int> links_in_contact() const;
};

// A check of q + v dq for 0 <= v <= 1.
struct SweepReport {
  std::optional<double> first_contact_v;  // the first sampled v in contact, if any
  CollisionReport at_first_contact;       // the report there
  double min_distance = std::numeric_limits<double>::infinity();  // over every sample
  std::optional<Proximity> closest;                               // the pair that attained it
  double closest_v = 0.0;                                         // and where
  int samples = 0;

  bool collision_free() const { return !first_contact_v.has_value(); }
};

class CollisionWorld {
 public:
  // The robot alone (contacts between its own links only).
  explicit CollisionWorld(const RobotModel& model, const CollisionOptions& options = {});
  // The robot against a bare mesh: overlaps with its triangles only. The base footpad is
  // attached to the scene, so it is only checked against the robot's own links, never against
  // the scene.
  CollisionWorld(const RobotModel& model, const world::TriangleMesh& scene,
                 const CollisionOptions& options = {});
  // The robot in a scene with its ground truth: a link is in contact when it overlaps a triangle
  // or lies (partly or wholly) beyond the inner face of a wall plate (world::TunnelWalls), and
  // depths are measured from the planes of the parts, not from the triangles.
  CollisionWorld(const RobotModel& model, const world::TriangleMesh& scene,
                 const world::GroundTruth& truth, const CollisionOptions& options = {});
  ~CollisionWorld();
  CollisionWorld(CollisionWorld&&) noexcept;
  CollisionWorld& operator=(CollisionWorld&&) noexcept;

  const RobotModel& model() const;
  const CollisionOptions& options() const;
  // True when the scene's ground truth gave a free-space model (tunnel wall plates).
  bool has_free_space() const;
  // The pairs measured: (link, kScene) for every moving link, then every non-adjacent link pair.
  const std::vector<std::pair<int, int>>& pairs() const;

  // The robot with its base at X_WB and joints at q. Not thread-safe (the Bullet bodies move):
  // use one world per thread.
  CollisionReport check(const Pose& X_WB, const JointVector& q);
  // The motion q + v dq, 0 <= v <= 1, sampled from v = 0 until the first contact or v = 1. Between
  // samples no robot point moves farther than the clearance at the last sample (less
  // contact_distance) or, when that is smaller, than sweep_step: no contact deeper than
  // sweep_step is missed.
  SweepReport check_motion(const Pose& X_WB, const JointVector& q, const JointVector& dq);

  // Bound on how far any robot point moves per radian of each joint (m/rad), from the model's
  // link offsets and ellipsoids; the sweep's step size follows from it.
  const Eigen::VectorXd& reach_per_joint() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// "shank_b - scene part 'floor_plate_2' (triangle 41): -0.012 m" and the like; `part_name` maps a
// part id to its name ("" to leave it out).
std::string describe(const Proximity& proximity, const RobotModel& model,
                     const std::string& part_name = "");

// The version of Bullet, as the library reports it (e.g. "3.24"), for the provenance of results
// (run.yaml).
std::string bullet_version();

}  // namespace sfnn::robot
