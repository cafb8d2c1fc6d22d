// The ground-truth audit in scenes: links wholly beyond a wall are found, and every depth is the
// depth past the inner face of the plate, worked out here from the plate planes by sampling each
// link's ellipsoid, independently of the audit's closed form.

#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <map>

#include "../robot_test_util.h"
#include "core/random.h"
#include "robot/attachment.h"
#include "robot/collision/collision_world.h"
#include "robot/kinematics.h"
#include "world/box_girder.h"
#include "world/scene.h"

namespace sfnn::robot {
namespace {

// A wall plate's plane and the stretch of the tunnel axis (x) its rectangle covers.
struct WallStretch {
  world::GtPlane plane;
  double x_min = 0.0;
  double x_max = 0.0;
};

std::vector<WallStretch> wall_stretches(const world::GroundTruth& truth) {
  std::vector<WallStretch> walls;
  for (const world::Part& part : truth.parts) {
    const world::GtPlane* plane = truth.plane(part.plane_id);
    if (part.kind != world::PartKind::kWallPlate || !plane) continue;
    const double reach = std::abs(plane->u_axis.x()) * plane->half_size.x() +
                         std::abs(plane->v_axis.x()) * plane->half_size.y();
    walls.push_back({*plane, plane->centre.x() - reach, plane->centre.x() + reach});
  }
  return walls;
}

// Depth of a point past the walls: the smallest signed distance to the plates covering its x.
double depth_past_walls(const std::vector<WallStretch>& walls, const Vec3& p) {
  double depth = std::numeric_limits<double>::infinity();
  for (const WallStretch& w : walls) {
    if (p.x() >= w.x_min && p.x() <= w.x_max) depth = std::min(depth, w.plane.signed_distance(p));
  }
  return depth;
}

// Over points sampled on a link's ellipsoid: the deepest (most negative) and the shallowest.
struct SampledDepth {
  double deepest = std::numeric_limits<double>::infinity();
  double shallowest = -std::numeric_limits<double>::infinity();
  bool wholly_beyond() const { return shallowest < 0.0; }
};

std::map<int, SampledDepth> sampled_link_depths(const RobotModel& model,
                                                const std::vector<WallStretch>& walls,
                                                const Pose& X_WB, const JointVector& q) {
  const std::vector<Pose> X_WL = link_poses(model, X_WB, q);
  Rng rng(11);
  std::map<int, SampledDepth> depths;
  for (int link = 1; link < static_cast<int>(model.links().size()); ++link) {
    const Ellipsoid& e = model.ellipsoids()[static_cast<std::size_t>(link)];
    SampledDepth& d = depths[link];
    for (int k = 0; k < 60000; ++k) {
      const Vec3 u = Vec3(rng.normal(), rng.normal(), rng.normal()).normalized();
      const Vec3 p =
          X_WL[static_cast<std::size_t>(link)] * (e.centre + e.semi_axes.cwiseProduct(u));
      const double depth = depth_past_walls(walls, p);
      d.deepest = std::min(d.deepest, depth);
      d.shallowest = std::max(d.shallowest, depth);
    }
  }
  return depths;
}

const Proximity* scene_contact(const CollisionReport& report, int link) {
  for (const Proximity& p : report.contacts) {
    if (p.link_a == link && p.link_b == Proximity::kScene) return &p;
  }
  return nullptr;
}

// The climber folded down from a base site: leaning over (j2 90) and bending on (j3 90) puts
// its outer links beyond the surface the base stands on.
const JointVector& folded_through() {
  static const JointVector q = q_from_degrees({0, 90, 90, 0, 0, 0, 0});
  return q;
}

// Every link the samples put more than 2 mm beyond a wall is listed, with the depth past the
// inner face within 2 mm; at least `wholly` links lie wholly beyond (touching no triangle).
void expect_audit_matches_planes(const world::Scene& scene, const world::BaseSite& site,
                                 const JointVector& q, int wholly) {
  const RobotModel model = test::climber();
  CollisionWorld world(model, scene.mesh, scene.truth);
  ASSERT_TRUE(world.has_free_space());
  const Pose X_WB = attach_base(site);
  const CollisionReport report = world.check(X_WB, q);
  const auto expected = sampled_link_depths(model, wall_stretches(scene.truth), X_WB, q);
  int wholly_beyond = 0;
  for (const auto& [link, depth] : expected) {
    const Proximity* contact = scene_contact(report, link);
    const std::string where = scene.name + " base " + site.name + " link " +
                              model.links()[static_cast<std::size_t>(link)].name;
    if (depth.deepest < -0.002) {
      ASSERT_NE(contact, nullptr) << where << " is " << depth.deepest << " m beyond a wall";
      EXPECT_NEAR(contact->distance, depth.deepest, 0.002) << where;
      EXPECT_EQ(contact->measure, Measure::kWall) << where;
      const world::Part* part = scene.truth.part(contact->part);
      ASSERT_NE(part, nullptr) << where;
      EXPECT_EQ(part->kind, world::PartKind::kWallPlate) << where;
    }
    if (depth.wholly_beyond()) {
      ++wholly_beyond;
      EXPECT_NE(contact, nullptr) << where << " lies wholly beyond a wall";
    }
  }
  EXPECT_GE(wholly_beyond, wholly) << scene.name << " base " << site.name;
  // links_in_contact names each of them once.
  const std::vector<int> links = report.links_in_contact();
  for (const Proximity& p : report.contacts) {
    EXPECT_TRUE(std::binary_search(links.begin(), links.end(), p.link_a));
  }
}

world::BaseSite site(const std::string& name, const Vec3& point, const Vec3& normal) {
  world::BaseSite s;
  s.name = name;
  s.point = point;
  s.normal = normal;
  return s;
}

// The three surfaces of each scene: the scene's floor base, a roof base and a side-wall base.
void expect_every_surface(const std::string& scene_name) {
  const world::Scene scene =
      world::load_scene(sfnn::test::source_path("scenes/" + scene_name + ".yaml"));
  const auto& t = *scene.truth.tunnel;
  expect_audit_matches_planes(scene, scene.bases.front(), folded_through(), 3);
  expect_audit_matches_planes(scene, site("roof", Vec3(2.0, 0.1, t.height), -Vec3::UnitZ()),
                              folded_through(), 3);
  expect_audit_matches_planes(scene, site("left_wall", Vec3(2.5, t.width / 2, 0.7), -Vec3::UnitY()),
                              folded_through(), 3);
}

TEST(CollisionAudit, LinksBeyondThePlainTunnelsWallsAreFoundAndMeasured) {
  expect_every_surface("tunnel_a");
}

TEST(CollisionAudit, LinksBeyondGirderBsTiltedPlatesAreFoundAndMeasured) {
  expect_every_surface("girder_b");
}

// The case first reported: on girder_b's floor the folded climber has four links wholly under
// the floor and one straddling it, which is 0.100 m past the plate's face (not the backing's
// 0.069 m).
TEST(CollisionAudit, FoldedThroughGirderBsFloorListsEveryLink) {
  const world::Scene scene = world::load_scene("scenes/girder_b.yaml");
  const RobotModel model = test::climber();
  CollisionWorld world(model, scene.mesh, scene.truth);
  const CollisionReport report = world.check(attach_base(scene.bases.front()), folded_through());
  EXPECT_EQ(report.links_in_contact(), (std::vector<int>{3, 4, 5, 6, 7}));
  const Proximity* thigh_a = scene_contact(report, 3);
  ASSERT_NE(thigh_a, nullptr);
  EXPECT_NEAR(thigh_a->distance, -0.100, 0.003);
  EXPECT_EQ(scene.truth.part(thigh_a->part)->name, "floor.plate1");
  // The mesh alone sees only the link that crosses a triangle.
  CollisionWorld mesh_only(model, scene.mesh);
  EXPECT_LT(mesh_only.check(attach_base(scene.bases.front()), folded_through()).contacts.size(),
            report.contacts.size());
}

// A user's mesh is audited the same way from its sidecar: the open PLY of map c gives what the
// generated map c gives.
TEST(CollisionAudit, AnOpenUserMeshIsAuditedFromItsSidecar) {
  const world::Scene generated = world::load_scene("scenes/lab_c.yaml");
  const world::Scene user = world::load_scene("scenes/lab_c_mesh.yaml");
  const RobotModel model = test::climber();
  CollisionWorld a(model, generated.mesh, generated.truth);
  CollisionWorld b(model, user.mesh, user.truth);
  ASSERT_TRUE(b.has_free_space());
  const Pose X_WB = attach_base(user.bases.front());
  const CollisionReport ra = a.check(X_WB, folded_through());
  const CollisionReport rb = b.check(X_WB, folded_through());
  ASSERT_FALSE(rb.contacts.empty());
  ASSERT_EQ(ra.links_in_contact(), rb.links_in_contact());
  for (std::size_t i = 0; i < ra.contacts.size(); ++i) {
    EXPECT_NEAR(ra.contacts[i].distance, rb.contacts[i].distance, 1e-6);
  }
}

// A closed user mesh: each wall a 0.3 m thick solid slab (closed boxes), the sidecar naming the
// slabs' inner faces as the wall plates. A link wholly inside the floor slab touches no triangle;
// the wall model still finds it, as deep as the plane says.
TEST(CollisionAudit, AClosedUserMeshWithSolidWallsIsAuditedFromItsSidecar) {
  const double width = 1.8, height = 1.5, length = 6.0, thick = 0.3;
  world::TriangleMesh mesh;
  world::MeshBuilder build(mesh);
  world::GroundTruth truth;
  struct Slab {
    const char* name;
    Vec3 normal;
    Vec3 lo, hi;
    double offset;
  };
  const double w = width / 2, o = thick;
  const Slab slabs[4] = {
      {"floor", Vec3::UnitZ(), Vec3(0, -w - o, -o), Vec3(length, w + o, 0), 0.0},
      {"roof", -Vec3::UnitZ(), Vec3(0, -w - o, height), Vec3(length, w + o, height + o), -height},
      {"left_wall", -Vec3::UnitY(), Vec3(0, w, 0), Vec3(length, w + o, height), -w},
      {"right_wall", Vec3::UnitY(), Vec3(0, -w - o, 0), Vec3(length, -w, height), -w},
  };
  for (const Slab& s : slabs) {
    world::GtPlane face;
    face.normal = s.normal;
    face.offset = s.offset;
    face.centre = 0.5 * (s.lo + s.hi) - 0.5 * thick * s.normal;  // on the inner face
    face.centre += (s.offset - s.normal.dot(face.centre)) * s.normal;
    face.u_axis = Vec3::UnitX();
    face.v_axis = s.normal.cross(Vec3::UnitX());
    face.half_size = Vec2(length / 2, 1.2);
    const int id = truth.add_part(s.name, world::PartKind::kWallPlate, face);
    test::add_box(build, s.lo, s.hi, static_cast<std::uint16_t>(id));
  }
  world::GtTunnel tunnel;
  tunnel.centre = Vec3(length / 2, 0, height / 2);
  tunnel.width = width;
  tunnel.height = height;
  tunnel.length = length;
  truth.tunnel = tunnel;

  const RobotModel model = test::climber();
  CollisionWorld world(model, mesh, truth);
  ASSERT_TRUE(world.has_free_space());
  // Stretched out flat (j2 at 90) and lowered by 0.25 m below the floor's face: the body lies in
  // the slab, its centre line 0.15 - 0.25 = -0.10 m, the 0.07 m semi-axes within the 0.3 m steel.
  Pose X_WB = attach_base(Vec3(1.0, 0.0, -0.25), Vec3::UnitZ(), 0.0);
  const JointVector q = q_from_degrees({0, 90, 0, 0, 0, 0, 0});
  const CollisionReport report = world.check(X_WB, q);
  const Proximity* shank = scene_contact(report, 2);
  ASSERT_NE(shank, nullptr);
  EXPECT_EQ(shank->measure, Measure::kWall);
  EXPECT_NEAR(shank->distance, -0.10 - 0.07, 1e-6);  // its top is 0.03 m under the face
  CollisionWorld mesh_only(model, mesh);
  EXPECT_EQ(scene_contact(mesh_only.check(X_WB, q), 2), nullptr);  // no triangle is touched
}

// girder_b's diaphragm: the hand stretched against its face beside the manhole is measured from
// the face's plane (x = 4.494 m, facing -x), not from the thin triangles around the hole.
TEST(CollisionAudit, DepthPastAManholePlateIsMeasuredFromItsFace) {
  const world::Scene scene = world::load_scene("scenes/girder_b.yaml");
  const RobotModel model = test::climber();
  CollisionWorld world(model, scene.mesh, scene.truth);
  // Leaning flat along +x (j2 at 90) from a base held 0.3 m up and 0.5 m to the side, the body
  // runs 0.45 m above the floor, clear of the floor, the wall and the hole (|y| < 0.13 there).
  const JointVector q = q_from_degrees({0, 90, 0, 0, 0, 0, 0});
  const double front = 4.5 - 0.006;
  for (const double depth : {0.01, 0.03}) {
    // The hand frame is 1.14 m along the body from j2; its ellipsoid ends 0.025 + 0.055 beyond.
    const double x_base = front + depth - (1.14 + 0.025 + 0.055);
    const CollisionReport report =
        world.check(attach_base(Vec3(x_base, 0.5, 0.3), Vec3::UnitZ(), 0), q);
    EXPECT_EQ(report.links_in_contact(), std::vector<int>{7}) << depth;
    const Proximity* hand = scene_contact(report, 7);
    ASSERT_NE(hand, nullptr) << depth;
    EXPECT_EQ(hand->measure, Measure::kPlane) << depth;
    EXPECT_NEAR(hand->distance, -depth, 1e-4) << depth;
    EXPECT_EQ(scene.truth.part(hand->part)->kind, world::PartKind::kManholePlate);
  }
}

// Through the manhole the hand is clear: the face's plane is crossed over the hole, not the steel.
TEST(CollisionAudit, AHandThroughTheManholeIsFree) {
  const world::Scene scene = world::load_scene("scenes/girder_b.yaml");
  const RobotModel model = test::climber();
  CollisionWorld world(model, scene.mesh, scene.truth);
  const JointVector q = q_from_degrees({0, 90, 0, 0, 0, 0, 0});
  // The body on the hole's axis (z = 0.75); the hand's 0.14 x 0.16 m section passes the
  // 0.25 x 0.35 m hole with its far end 0.1 m beyond the plate.
  const double x_base = 4.5 + 0.1 - (1.14 + 0.025 + 0.055);
  const CollisionReport report =
      world.check(attach_base(Vec3(x_base, 0.0, 0.6), Vec3::UnitZ(), 0), q);
  EXPECT_FALSE(report.in_contact()) << describe(report.contacts.front(), model);
  ASSERT_NE(report.closest(), nullptr);
  EXPECT_GT(report.min_distance, 0.02);  // to the hole's rim
}

// The swept check sees the wall model too: folding down from the default pose passes through the
// floor, though the start pose is free.
TEST(CollisionAudit, SweptMotionIntoTheFloorIsCaughtWithTheWallModel) {
  const world::Scene scene = world::load_scene("scenes/girder_b.yaml");
  const RobotModel model = test::climber();
  CollisionWorld world(model, scene.mesh, scene.truth);
  const Pose X_WB = attach_base(scene.bases.front());
  EXPECT_FALSE(world.check(X_WB, model.default_q()).in_contact());
  const SweepReport sweep =
      world.check_motion(X_WB, model.default_q(), folded_through() - model.default_q());
  ASSERT_FALSE(sweep.collision_free());
  EXPECT_GT(*sweep.first_contact_v, 0.0);
  EXPECT_LT(*sweep.first_contact_v, 1.0);
  EXPECT_GT(sweep.at_first_contact.contacts.front().distance, -2.0 * world.options().sweep_step);
}

}  // namespace
}  // namespace sfnn::robot
