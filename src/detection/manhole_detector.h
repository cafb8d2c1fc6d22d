#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/name_table.h"
#include "core/types.h"
#include "detection/detection_params.h"
#include "perception/plane.h"

namespace sfnn::detection {

enum class ManholeStatus {
  kNone,       // no plate across the tunnel with an elliptical hole
  kCandidate,  // an ellipse was fitted but failed the confidence test: `centre` is p_mc (eq. 10)
  kFound,      // fitted and passed the confidence test
};
const NameTable<ManholeStatus>& manhole_statuses();
const char* to_string(ManholeStatus status);

// The manhole found in one frame, world frame.
struct ManholeDetection {
  ManholeStatus status = ManholeStatus::kNone;
  int plate = -1;                   // plane id of the plate
  Vec3 centre = Vec3::Zero();       // p_mc: centre of the fitted ellipse, on the plate's plane
  Vec3 normal = Vec3::UnitX();      // the plate's normal
  Vec3 major_axis = Vec3::UnitZ();  // unit, in the plate
  double semi_major = 0.0;          // m
  double semi_minor = 0.0;          // m
  double residual = 0.0;            // rms distance of the hole's edge points from the ellipse, m
  double coverage = 0.0;            // fraction of the ellipse's perimeter with edge points
  double confidence = 0.0;          // coverage * (1 - residual / max_residual), clamped to [0, 1]
  int edge_points = 0;
  // The confidence test, each part.
  bool size_ok = false;
  bool inside_image = false;  // the hole does not touch the image border
  bool residual_ok = false;
  std::vector<Vec3> outline;  // points on the fitted ellipse, for drawing
  std::string reason;         // why none, or which part of the test failed

  bool found() const { return status == ManholeStatus::kFound; }
  bool has_centre() const { return status != ManholeStatus::kNone; }
};

// Finds a plate across the tunnel (normal within across_tolerance of `tunnel_axis`, or of the
// camera's viewing direction when no tunnel is known) whose inlier mask holds a hole: a
// connected set of non-plate pixels inside the mask's convex hull that only plate pixels or the
// image border surround. The hole's edge (mid-way between each plate pixel and its hole
// neighbour) is cast onto the plate's plane and fitted in metric plate coordinates with OpenCV,
// guarded: at least min_edge_points points, axes normalised (fitEllipse may swap width and
// height), fitEllipse and fitEllipseAMS agreeing, the centre inside the hole, the semi-axes no
// smaller than half the expected minimum nor larger than twice the maximum. The confidence
// test: semi-axes within the expected ranges, the hole wholly inside the image, a small residual.
ManholeDetection detect_manhole(const perception::PlaneFrame& frame,
                                const std::optional<Vec3>& tunnel_axis,
                                const ManholeParams& params);

// The version of OpenCV, as the library reports it, for the provenance of results (run.yaml).
std::string opencv_version();

}  // namespace sfnn::detection
