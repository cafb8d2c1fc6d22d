#pragma once

// What the robot knows after a scan and the candidates of a step, as Python objects: the one
// form both the module's Episode and a Python strategy in the runner hand to Python code.
// Call with the GIL held.

#include <pybind11/pybind11.h>

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "detection/detector.h"
#include "exploration/objective.h"
#include "exploration/step.h"
#include "mapping/occupancy_map.h"
#include "perception/plane.h"
#include "sensor/scan.h"

namespace sfnn::python {

struct RobotView {
  const sensor::DepthImage& image;
  const std::vector<perception::Plane>& planes;  // the plane set Pi
  const mapping::OccupancyMap& map;
  const detection::FrameDetection& found;  // the last scan's detections
  std::optional<Vec3> manhole_centre;      // p_mc
  robot::JointVector q;
  Pose X_WC;
  int scans;
};
// The view of a strategy's step (its knowledge must hold the scan: a trial's steps do).
RobotView view_of(const exploration::Knowledge& knowledge);

// {"depth": uint16 H x W mm, "depth_m": float32 H x W, "planes": N x 7 (point, normal, area),
//  "camera_pose": 4 x 4, "q_deg", "detection": {...}, "map": {unknown, free, occupied},
//  "scans"}. The arrays are copies: the robot replaces its image at every scan.
pybind11::dict observation_dict(const RobotView& view);

// Every registered objective, to score candidates by each.
class ObjectiveScores {
 public:
  explicit ObjectiveScores(const exploration::ObjectiveParams& params);
  pybind11::dict of(const robot::CameraRay& camera, const exploration::ObjectiveInput& input) const;

 private:
  std::map<std::string, std::unique_ptr<exploration::Objective>> objectives_;
};

// One dict per candidate: index, joint (1-based), sign, q_deg, verdict, reason, safe, the
// scenario's objective, every objective's score and NN's gain (for the safe ones).
pybind11::list candidate_list(const std::vector<exploration::Candidate>& candidates,
                              const robot::RobotModel& model, const Pose& X_WB,
                              const exploration::ObjectiveInput& input,
                              const ObjectiveScores& scores);

// A candidate's index as Python code gives it: whatever operator.index takes (an int, numpy's
// integer scalars, a 0-d integer array), but not a bool; nothing for anything else (3.0, "3").
// An int past long long's range comes back clamped to it, so that it fails any range test.
std::optional<long long> index_value(pybind11::handle value);

}  // namespace sfnn::python
