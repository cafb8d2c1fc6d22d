// The simulator's world of a trial: the start scan is every strategy's, later scans and executed
// moves are each strategy's own streams, a reset starts the records over, and a shared start scan
// gives back its renders for the same camera pose only.

#include "simulation/simulated_world.h"

#include <gtest/gtest.h>

#include "robot/kinematics.h"
#include "simulation/scenario.h"
#include "simulation/start_protocol.h"
#include "support/test_support.h"

namespace sfnn::experiment {
namespace {

struct World {
  explicit World(const std::string& name)
      : loaded(load_all(load_scenario(test::source_path("configs/scenarios/" + name + ".yaml")))),
        caster(loaded.scene.mesh),
        audit(loaded.model, loaded.scene.mesh, loaded.scene.truth),
        start(start_pose(loaded, 0).q) {}
  SimulatedWorld make(const std::string& strategy) {
    return SimulatedWorld(loaded, caster, audit, start, strategy, 0, 5, 1);
  }
  // A neighbour of the start, 10 degrees on the last joint (a roll of the camera).
  robot::JointVector neighbour() const {
    robot::JointVector q = start;
    q[q.size() - 1] += deg_to_rad(10.0);
    return q;
  }
  LoadedScenario loaded;
  sensor::RayCaster caster;
  robot::CollisionWorld audit;
  robot::JointVector start;
};

TEST(SimulatedWorld, TheStartScanIsEveryStrategysAndLaterScansAndMovesAreEachOnesOwn) {
  World w("lab_c");  // structured-light noise and 0.5 degree encoder error
  SimulatedWorld sfnn = w.make("sfnn"), rand = w.make("rand");
  EXPECT_EQ(sfnn.scan(w.start, 0).depth, rand.scan(w.start, 0).depth);
  sfnn.move(w.start, w.neighbour());
  rand.move(w.start, w.neighbour());
  // The same command, reached within each strategy's own encoder error.
  EXPECT_NE(sfnn.executed(), rand.executed());
  EXPECT_LT((sfnn.executed() - w.neighbour()).cwiseAbs().maxCoeff(), deg_to_rad(5 * 0.5));
  EXPECT_NE(sfnn.scan(w.neighbour(), 1).depth, rand.scan(w.neighbour(), 1).depth);
  // The same strategy again: the same streams.
  SimulatedWorld again = w.make("sfnn");
  again.scan(w.start, 0);
  again.move(w.start, w.neighbour());
  EXPECT_EQ(again.executed(), sfnn.executed());
  EXPECT_EQ(again.scan(w.neighbour(), 1).depth, sfnn.last_measured().image.depth);
}

TEST(SimulatedWorld, APlaceStartsTheRecordsOverAtThePose) {
  World w("tunnel_a");
  SimulatedWorld world = w.make("sfnn");
  world.scan(w.start, 0);
  world.move(w.start, w.neighbour());
  ASSERT_EQ(world.moves().size(), 1u);
  world.place(w.neighbour());
  EXPECT_TRUE(world.moves().empty());
  EXPECT_TRUE(world.truths().empty());
  EXPECT_EQ(world.executed(), w.neighbour());
  const robot::CollisionReport here = w.audit.check(w.loaded.X_WB, w.neighbour());
  EXPECT_EQ(world.start_audit().contacts.size(), here.contacts.size());
}

TEST(SimulatedWorld, ASharedStartScanIsGivenBackForTheSameCameraPoseOnly) {
  World w("lab_c");
  SharedStartRender share;
  SimulatedWorld first = w.make("sfnn"), second = w.make("nn");
  first.share_start(&share);
  second.share_start(&share);
  const std::vector<float> rendered = first.scan(w.start, 0).depth;
  EXPECT_EQ(share.taken(), 0);
  EXPECT_EQ(second.scan(w.start, 0).depth, rendered);
  EXPECT_EQ(share.taken(), 1);
  EXPECT_EQ(second.last_ideal().labels, first.last_ideal().labels);
  // Elsewhere (another start), the world renders its own.
  const robot::JointVector elsewhere = start_pose(w.loaded, 1).q;
  SimulatedWorld third(w.loaded, w.caster, w.audit, elsewhere, "rand", 1, 5, 1);
  third.share_start(&share);
  EXPECT_NE(third.scan(elsewhere, 0).depth, rendered);
  EXPECT_EQ(share.taken(), 1);
}

}  // namespace
}  // namespace sfnn::experiment
