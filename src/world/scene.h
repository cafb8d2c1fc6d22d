#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/config.h"
#include "core/types.h"
#include "world/ground_truth.h"
#include "world/mesh.h"

namespace sfnn::world {

// A camera placement by eye point and look-at target, in world coordinates.
struct View {
  Vec3 eye = Vec3::Zero();
  Vec3 target = Vec3::UnitX();
};

// Where a robot's base footpad can be attached: a point on a surface, the surface's unit normal
// (pointing away from the steel, into the free space), and a heading: the angle, about the
// normal, from the reference direction to the robot's forward axis. The reference direction is
// world +x projected into the surface plane (world +z when the normal is along x).
struct BaseSite {
  std::string name;
  Vec3 point = Vec3::Zero();
  Vec3 normal = Vec3::UnitZ();
  double heading = 0.0;  // rad

  // Unit forward axis of the base in the surface plane.
  Vec3 forward() const;
};

// Everything the simulator knows about one environment. Only the simulator (rendering, collision
// audit) and scoring may look at `truth`.
struct Scene {
  std::string name;
  std::string source;  // the scene file it was read from
  std::string description;
  TriangleMesh mesh;
  GroundTruth truth;
  View default_view;
  std::vector<BaseSite> bases;  // the first one is the default

  // The base named `name`; throws UsageError listing the known names.
  const BaseSite& base(const std::string& name) const;
  // Where a camera, base or target may be: the mesh's bounds grown by kReachMargin. Far outside
  // the steel a view sees nothing, and Embree refuses rays from beyond about 1e18 m.
  Eigen::AlignedBox3d reach_bounds() const;
  // "" when `point` is finite and inside reach_bounds(); otherwise what was expected.
  std::string reach_problem(const Vec3& point) const;
};

// Metres around a scene's mesh in which points are accepted (README "Limits").
constexpr double kReachMargin = 5.0;

// Reads a scene file: either a procedural `box_girder` or a user `mesh` (PLY, OBJ or STL) with
// a ground-truth sidecar; or, for "FAMILY.yaml#I", scene I drawn from a family file
// (world/scene_family.h). Throws MissingInputError or DataError naming file, line and key.
Scene load_scene(const std::string& path);

// "FAMILY.yaml#I" as the family file and I; nullopt for anything else (a scene file's path).
struct FamilyScene {
  std::string family_file;
  int index = 0;
};
std::optional<FamilyScene> family_scene(const std::string& reference);
// A config's scene value (a scene file or FAMILY.yaml#I), its file resolved against the config's
// folder and required to exist, as ConfigNode::to_existing_file.
std::string scene_reference(const ConfigNode& node);
Scene read_scene(const ConfigNode& root);

// Reads a `{eye: [x, y, z], target: [x, y, z]}` map.
View read_view(const ConfigNode& node);
// Reads a `{name: ..., point: [x, y, z], normal: [x, y, z], heading_deg: h}` map.
BaseSite read_base_site(const ConfigNode& node);

// The scene as a mesh-type scene file, its mesh and its ground-truth sidecar in `dir`, so that the
// export can be loaded back; returns the scene file's path.
std::string export_scene(const Scene& scene, const std::string& dir,
                         const std::string& mesh_extension = ".ply");

}  // namespace sfnn::world
