// A trial's snapshot shows the robot where its kinematics put it.

#include "simulation/pictures.h"

#include <gtest/gtest.h>

#include "robot/kinematics.h"
#include "support/test_support.h"

namespace sfnn::experiment {
namespace {

TEST(Pictures, TheRobotAppearsWhereItsLinksAre) {
  const LoadedScenario l =
      load_all(load_scenario(test::source_path("configs/scenarios/girder_b.yaml")));
  const sensor::RayCaster caster(l.scene.mesh);
  const robot::JointVector q = l.model.default_q();
  const sensor::Intrinsics k = snapshot_intrinsics();
  const Pose X_WC = snapshot_camera(l, caster, q);
  // The camera is inside the tunnel and sees the robot in front of it, with nothing between.
  const auto X_WL = robot::link_poses(l.model, l.X_WB, q);
  sensor::DepthImage blank;
  blank.intrinsics = l.intrinsics;
  blank.X_WC = robot::camera_pose(l.model, l.X_WB, q);
  blank.depth.assign(l.intrinsics.pixel_count(), 0.0f);
  const auto rgb = render_trial_snapshot(l, caster, q, blank, perception::PlaneFrame{},
                                         detection::FrameDetection{});
  int orange_links = 0;
  for (std::size_t link = 1; link < X_WL.size(); ++link) {
    const Vec3 centre = X_WL[link] * l.model.ellipsoids()[link].centre;
    const Vec3 c = X_WC.inverse() * centre;
    ASSERT_GT(c.z(), 0.3);
    const int u = static_cast<int>(std::lround(k.fx * c.x() / c.z() + k.cx));
    const int v = static_cast<int>(std::lround(k.fy * c.y() / c.z() + k.cy));
    ASSERT_TRUE(u >= 0 && v >= 0 && u < k.width && v < k.height) << link;
    const std::size_t i = (static_cast<std::size_t>(v) * k.width + u) * 3;
    orange_links += rgb[i] > 100 && rgb[i] > rgb[i + 1] + 40 && rgb[i + 1] > rgb[i + 2] + 20;
  }
  EXPECT_GE(orange_links, 6);  // of 7: one link may sit behind another from this side
}

}  // namespace
}  // namespace sfnn::experiment
