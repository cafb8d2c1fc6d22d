#pragma once

// Parameters of the perception pipeline (depth image -> normals -> planes -> areas -> PlaneSet),
// read strictly from the `perception:` map of configs/perception.yaml. The defaults here are the
// values in that file (a test checks they agree). Each struct's keys and rules are listed once,
// in its fields() below, which the reader, the writer, check() and operator== all walk
// (core/params.h).

#include <string>

#include "core/config.h"
#include "core/params.h"

namespace sfnn::perception {

enum class AreaMethod {
  kFootprint,  // sum of each inlier pixel's footprint on the fitted plane (fast, the default)
  kMesh,       // sum of OrganizedFastMesh triangles whose three vertices are inliers (the paper's)
  kBoth,       // both computed; `area` is the footprint one
};
const NameTable<AreaMethod>& area_methods();
const char* to_string(AreaMethod method);

struct PerceptionParams {
  // PCL IntegralImageNormalEstimation, AVERAGE_3D_GRADIENT, in the camera frame.
  struct Normals {
    double smoothing_size = 20.0;           // window side, pixels
    double max_depth_change_factor = 0.02;  // PCL's depth-discontinuity factor
    // The image is cut into this many horizontal bands, each with its own estimator kept alive
    // across frames, run in parallel; results depend on `bands`, never on the thread count.
    int bands = 2;
    // Normals are estimated on every `decimation`-th pixel of every `decimation`-th row (the
    // window scaled to cover the same surface) and each pixel takes its sample's normal:
    // a quarter of the work at 2.
    int decimation = 2;
  } normals;

  // Speckle (dropouts on rust and at grazing incidence) filled before normals and planes, so that
  // regions grow across it; filled pixels count for a plane's mask and area, not for its fit.
  struct Dropouts {
    bool fill = true;
    int radius = 3;  // pixels
  } dropouts;

  // Region growing on the organised cloud (the paper's [6], after its refs [13], [14]).
  struct Planes {
    int min_inliers = 1500;             // pixels; smaller regions are dropped
    double angle_threshold_deg = 10.0;  // pixel normal vs the region's plane
    // Point-to-plane tolerance at depth z: distance_threshold + distance_threshold_quadratic z^2,
    // so it follows a structured-light sensor's noise, which grows with z^2.
    double distance_threshold = 0.008;            // m
    double distance_threshold_quadratic = 0.004;  // m per m^2
    double seed_angle_deg = 5.0;  // a seed's normal agrees this well with its neighbours' at 4 px
    // After growing, each region claims unassigned neighbours within the distance tolerance of
    // its plane for up to this many pixel steps (recovers the bands along depth edges and creases
    // where normals are undefined or blurred). 0 turns refinement off.
    int refine_steps = 16;
  } planes;

  struct Area {
    AreaMethod method = AreaMethod::kFootprint;
  } area;

  // How a PlaneSet combines scans: by default only the latest scan's planes (the paper's choice);
  // with `merge`, a plane matching an earlier one (normals within merge_angle_deg, offsets within
  // merge_offset) updates it instead of being added.
  struct PlaneSetParams {
    bool merge = false;
    double merge_angle_deg = 3.0;
    double merge_offset = 0.03;  // m
  } plane_set;

  // "" when every field is within the range the reader accepts; else the field and the range.
  // Perception's constructor calls it, so parameters built in code are checked too.
  std::string check() const;
};

bool operator==(const PerceptionParams& a, const PerceptionParams& b);
inline bool operator!=(const PerceptionParams& a, const PerceptionParams& b) { return !(a == b); }

template <typename Fields>
void fields(PerceptionParams::Normals& p, Fields& f) {
  f.number("smoothing_size", p.smoothing_size, NumberRule::between(3, 50, "pixels"));
  f.number("max_depth_change_factor", p.max_depth_change_factor, NumberRule::positive());
  f.integer("bands", p.bands, NumberRule::whole_between(1, 16, "bands"));
  f.integer("decimation", p.decimation, NumberRule::between(1, 4, "pixels"));
  f.require(p.smoothing_size / p.decimation >= 3, "decimation",
            "a decimation that leaves a window of 3 samples or more");
}

template <typename Fields>
void fields(PerceptionParams::Dropouts& p, Fields& f) {
  f.boolean("fill", p.fill);
  f.integer("radius", p.radius, NumberRule::whole_between(1, 10, "pixels"));
}

template <typename Fields>
void fields(PerceptionParams::Planes& p, Fields& f) {
  f.integer("min_inliers", p.min_inliers, NumberRule::positive_integer("pixels"));
  f.number("angle_threshold_deg", p.angle_threshold_deg, NumberRule::between(0.1, 45, "degrees"));
  f.number("distance_threshold", p.distance_threshold, NumberRule::positive("metres"));
  f.number("distance_threshold_quadratic", p.distance_threshold_quadratic,
           NumberRule::non_negative("metres per square metre"));
  f.number("seed_angle_deg", p.seed_angle_deg, NumberRule::between(0.1, 45, "degrees"));
  f.integer("refine_steps", p.refine_steps, NumberRule::non_negative_integer("pixel steps"));
}

template <typename Fields>
void fields(PerceptionParams::Area& p, Fields& f) {
  f.choice("method", p.method, area_methods());
}

template <typename Fields>
void fields(PerceptionParams::PlaneSetParams& p, Fields& f) {
  f.boolean("merge", p.merge);
  f.number("merge_angle_deg", p.merge_angle_deg, NumberRule::between(0, 90, "degrees"));
  f.number("merge_offset", p.merge_offset, NumberRule::non_negative("metres"));
}

template <typename Fields>
void fields(PerceptionParams& p, Fields& f) {
  f.section("normals", p.normals);
  f.section("dropouts", p.dropouts);
  f.section("planes", p.planes);
  f.section("area", p.area);
  f.section("plane_set", p.plane_set);
}

// Reads a `perception:` map; unknown keys and bad values are errors naming file, line and key.
PerceptionParams read_perception_params(const ConfigNode& node);
// Reads configs/perception.yaml-style files ({perception: ...}).
PerceptionParams load_perception_params(const std::string& path);
// The parameters as a `perception:` YAML document that read_perception_params reads back.
std::string perception_params_yaml(const PerceptionParams& params);

}  // namespace sfnn::perception
