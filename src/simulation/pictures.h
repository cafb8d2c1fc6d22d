#pragma once

// The pictures of a trial for people (render/snapshot.h): a third-person snapshot of the robot
// in the scene at a scan (the mesh, the robot's ellipsoids, the camera's frustum, the scan's
// points by plane, the detected tunnel or manhole outlined), and the trial's filmstrip.
// Simulator side: it places its camera by the ground truth's tunnel.

#include <string>
#include <vector>

#include "detection/detector.h"
#include "perception/plane.h"
#include "render/snapshot.h"
#include "sensor/ray_caster.h"
#include "sensor/scan.h"
#include "simulation/scenario.h"

namespace sfnn::experiment {

// The third-person camera: 640 x 480, 70 degrees across.
sensor::Intrinsics snapshot_intrinsics();

// Behind the robot (along the tunnel axis, away from where its camera looks), a little above and
// aside, inside the tunnel and before any surface `caster` finds on the way, looking at the
// middle of the robot.
Pose snapshot_camera(const LoadedScenario& loaded, const sensor::RayCaster& caster,
                     const robot::JointVector& q);

// What the snapshot of the robot at (executed) q shows after the scan `image` with its planes
// and detections.
render::SnapshotScene snapshot_scene(const LoadedScenario& loaded, const robot::JointVector& q,
                                     const sensor::DepthImage& image,
                                     const perception::PlaneFrame& frame,
                                     const detection::FrameDetection& found);

// Renders and writes the snapshot with a caption.
std::vector<std::uint8_t> render_trial_snapshot(const LoadedScenario& loaded,
                                                const sensor::RayCaster& caster,
                                                const robot::JointVector& q,
                                                const sensor::DepthImage& image,
                                                const perception::PlaneFrame& frame,
                                                const detection::FrameDetection& found);

}  // namespace sfnn::experiment
