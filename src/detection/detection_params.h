#pragma once

// Parameters of the key-feature detectors, read strictly from the `detection:` map of
// configs/detection.yaml. The defaults here are that file's values (a test checks they agree).
// The detectors know nothing of a scene but these plausible bounds: the tunnel's dimensions are
// unknown to them a priori (the paper, Section III). Each struct's keys and rules are listed once,
// in its fields() below, which the reader, the writer, check() and operator== all walk
// (core/params.h).

#include <string>

#include "core/config.h"
#include "core/params.h"

namespace sfnn::detection {

// A closed interval [min, max].
struct Range {
  double min = 0.0;
  double max = 0.0;
  bool contains(double x) const { return x >= min && x <= max; }
};

struct TunnelParams {
  double min_wall_area = 0.15;               // m^2; smaller planes are ignored
  double wall_merge_angle_deg = 3.0;         // planes this parallel and this close are one wall
  double wall_merge_offset = 0.03;           // m
  double opposite_tolerance_deg = 5.0;       // opposite walls: normals anti-parallel within this
  double perpendicular_tolerance_deg = 5.0;  // the two pairs: perpendicular within this
  Range width{0.8, 3.0};                     // expected wall-to-wall width (the horizontal pair), m
  Range height{0.8, 3.0};                    // expected floor-to-roof height, m
};

struct ManholeParams {
  double min_plate_area = 0.1;  // m^2
  // Planes this parallel and this close to the plate are pieces of it (the region growing may
  // split a plate under noise); the same rule as the tunnel's walls (perception::coplanar).
  double plate_merge_angle_deg = 3.0;
  double plate_merge_offset = 0.03;  // m
  // The plate must lie across the tunnel: its normal within this of the tunnel axis (or of the
  // viewing direction while no tunnel is known).
  double across_tolerance_deg = 45.0;
  int min_hole_pixels = 200;           // holes in the plate's mask smaller than this are noise
  int min_edge_points = 40;            // hole-edge points needed to fit an ellipse (>= 5)
  double max_ams_disagreement = 0.15;  // fitEllipse vs fitEllipseAMS: centre and axes, relative
  // Confidence test.
  Range semi_major{0.2, 0.6};    // expected, m
  Range semi_minor{0.15, 0.45};  // expected, m
  double max_residual = 0.012;   // rms distance of the edge points from the ellipse, m
};

struct DetectionParams {
  TunnelParams tunnel;
  ManholeParams manhole;

  // "" when every field is within the range the reader accepts; else the field and the range.
  // detect_tunnel() and detect_manhole() check their parts, so parameters built in code are
  // checked too.
  std::string check() const;
};

bool operator==(const DetectionParams& a, const DetectionParams& b);
inline bool operator!=(const DetectionParams& a, const DetectionParams& b) { return !(a == b); }

template <typename Fields>
void fields(TunnelParams& p, Fields& f) {
  f.number("min_wall_area", p.min_wall_area, NumberRule::positive("square metres"));
  f.number("wall_merge_angle_deg", p.wall_merge_angle_deg, NumberRule::between(0, 45, "degrees"));
  f.number("wall_merge_offset", p.wall_merge_offset, NumberRule::non_negative("metres"));
  f.number("opposite_tolerance_deg", p.opposite_tolerance_deg,
           NumberRule::between(0, 45, "degrees"));
  f.number("perpendicular_tolerance_deg", p.perpendicular_tolerance_deg,
           NumberRule::between(0, 45, "degrees"));
  f.interval("width", p.width.min, p.width.max, NumberRule::positive("metres"));
  f.interval("height", p.height.min, p.height.max, NumberRule::positive("metres"));
}

template <typename Fields>
void fields(ManholeParams& p, Fields& f) {
  f.number("min_plate_area", p.min_plate_area, NumberRule::positive("square metres"));
  f.number("plate_merge_angle_deg", p.plate_merge_angle_deg, NumberRule::between(0, 45, "degrees"));
  f.number("plate_merge_offset", p.plate_merge_offset, NumberRule::non_negative("metres"));
  f.number("across_tolerance_deg", p.across_tolerance_deg, NumberRule::between(0, 90, "degrees"));
  f.integer("min_hole_pixels", p.min_hole_pixels, NumberRule::positive_integer("pixels"));
  f.integer("min_edge_points", p.min_edge_points, NumberRule::positive_integer("points"));
  f.require(p.min_edge_points >= 5, "min_edge_points",
            "at least 5 points (an ellipse has 5 parameters)");
  f.number("max_ams_disagreement", p.max_ams_disagreement, NumberRule::positive("(a fraction)"));
  f.interval("semi_major", p.semi_major.min, p.semi_major.max, NumberRule::positive("metres"));
  f.interval("semi_minor", p.semi_minor.min, p.semi_minor.max, NumberRule::positive("metres"));
  f.number("max_residual", p.max_residual, NumberRule::positive("metres"));
}

template <typename Fields>
void fields(DetectionParams& p, Fields& f) {
  f.section("tunnel", p.tunnel);
  f.section("manhole", p.manhole);
}

// Reads a `detection:` map; unknown keys and bad values are errors naming file, line and key.
DetectionParams read_detection_params(const ConfigNode& node);
// Reads configs/detection.yaml-style files ({detection: ...}).
DetectionParams load_detection_params(const std::string& path);
// The parameters as a `detection:` YAML document that read_detection_params reads back.
std::string detection_params_yaml(const DetectionParams& params);

}  // namespace sfnn::detection
