#include "detection/manhole_detector.h"

#include <algorithm>
#include <cmath>
#include <opencv2/core/utility.hpp>
#include <opencv2/imgproc.hpp>
#include <optional>
#include <string>
#include <tuple>
#include <vector>

namespace sfnn::detection {

const NameTable<ManholeStatus>& manhole_statuses() {
  static const NameTable<ManholeStatus> kNames = {{"none", ManholeStatus::kNone},
                                                  {"candidate", ManholeStatus::kCandidate},
                                                  {"found", ManholeStatus::kFound}};
  return kNames;
}

const char* to_string(ManholeStatus status) { return name_of(manhole_statuses(), status).c_str(); }

namespace {

// Orthonormal coordinates in a plate's plane, metres; `v` as close to world up as possible.
struct PlateFrame {
  Vec3 origin;
  Vec3 u;
  Vec3 v;

  PlateFrame(const perception::Plane& plane, const Vec3& fallback_up) : origin(plane.point) {
    Vec3 up = Vec3::UnitZ() - plane.normal.dot(Vec3::UnitZ()) * plane.normal;
    if (up.norm() < 0.3) up = fallback_up - plane.normal.dot(fallback_up) * plane.normal;
    v = up.normalized();
    u = v.cross(plane.normal).normalized();
  }
  Vec2 to_2d(const Vec3& p) const { return Vec2(u.dot(p - origin), v.dot(p - origin)); }
  Vec3 to_3d(const Vec2& q) const { return origin + q.x() * u + q.y() * v; }
};

struct Ellipse {
  Vec2 centre = Vec2::Zero();
  double a = 0.0;              // semi-major
  double b = 0.0;              // semi-minor
  Vec2 major = Vec2::UnitX();  // unit
  Vec2 minor() const { return Vec2(-major.y(), major.x()); }
  // Distance of q from the ellipse along the ray from the centre (close to the normal distance
  // for the near-circular holes of interest).
  double distance(const Vec2& q) const {
    const Vec2 d = q - centre;
    const double x = d.dot(major) / a, y = d.dot(minor()) / b;
    const double k = std::sqrt(x * x + y * y);
    return k > 0 ? d.norm() * std::abs(1.0 - 1.0 / k) : a;
  }
  double rms(const std::vector<Vec2>& points) const {
    double sum = 0.0;
    for (const Vec2& q : points) sum += distance(q) * distance(q);
    return std::sqrt(sum / static_cast<double>(std::max<std::size_t>(points.size(), 1)));
  }
};

constexpr double kMillimetres = 1000.0;  // OpenCV fits in mm, to keep its numbers well scaled

// An OpenCV box as an ellipse with a >= b, its major axis whichever of the box's two axes fits
// the points better (fitEllipse may report width and height swapped).
bool normalise(const cv::RotatedRect& box, const std::vector<Vec2>& points, Ellipse* out) {
  const double w = box.size.width / kMillimetres, h = box.size.height / kMillimetres;
  if (!std::isfinite(w) || !std::isfinite(h) || !std::isfinite(box.angle) || w <= 0 || h <= 0 ||
      !std::isfinite(box.center.x) || !std::isfinite(box.center.y)) {
    return false;
  }
  Ellipse e;
  e.centre = Vec2(box.center.x, box.center.y) / kMillimetres;
  e.a = 0.5 * std::max(w, h);
  e.b = 0.5 * std::min(w, h);
  const double theta = deg_to_rad(box.angle);
  Ellipse other = e;
  e.major = Vec2(std::cos(theta), std::sin(theta));
  other.major = Vec2(-std::sin(theta), std::cos(theta));
  *out = e.rms(points) <= other.rms(points) ? e : other;
  return true;
}

// The plate and the pieces of it the region growing split off under noise.
std::vector<std::int32_t> merged_plate_ids(const perception::PlaneFrame& frame,
                                           const perception::Plane& plate,
                                           const ManholeParams& params) {
  std::vector<std::int32_t> ids;
  for (const auto& p : frame.planes) {
    if (perception::coplanar(plate, p, params.plate_merge_angle_deg, params.plate_merge_offset)) {
      ids.push_back(p.id);
    }
  }
  return ids;
}

// The one order of candidates, for the holes of a plate and for the plates: a confident
// manhole first, then the one whose edge covers more of its ellipse, then the one with more edge
// points; on a tie the earlier stays.
bool better(const ManholeDetection& a, const ManholeDetection& b) {
  return std::make_tuple(a.found(), a.coverage, a.edge_points) >
         std::make_tuple(b.found(), b.coverage, b.edge_points);
}

// What the search of one plate found.
struct Fit {
  ManholeDetection detection;
  bool valid = false;
};

// The plate's pixels inside its pixel box grown by one pixel (so the hull, and every hole, is
// inside), and the holes: connected regions of the plate's convex hull that are not plate.
struct PlateMask {
  // A hole of min_hole_pixels or more: its label and its pixel box [x0, x1) x [y0, y1) in the
  // plate's box.
  struct Hole {
    int label = 0;
    int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
    int first_x = 0;  // its first pixel in raster order is (first_x, y0)
  };
  int ox = 0, oy = 0, rw = 0, rh = 0;  // the box in the image
  cv::Mat1b mask;                      // 255 on the plate
  // The holes' bounding box and one pixel round it, inside the plate's box: each neighbour of
  // a hole pixel is in it, or outside the plate's box.
  cv::Rect labelled;
  cv::Mat1i components;     // of the holes inside `labelled`, 0 elsewhere
  std::vector<Hole> holes;  // in raster order of their first pixel

  // The hole label at (x, y) of `labelled`, in the plate's box.
  int label_at(int x, int y) const { return components(y - labelled.y, x - labelled.x); }
  // The same anywhere in the plate's box, 0 where no hole is.
  int component(int x, int y) const {
    return labelled.contains(cv::Point(x, y)) ? label_at(x, y) : 0;
  }
};

bool mask_plate(const perception::PlaneFrame& frame, const perception::Plane& plate,
                const ManholeParams& params, PlateMask* out) {
  const int w = frame.width(), h = frame.height();
  const std::vector<std::int32_t> ids = merged_plate_ids(frame, plate, params);
  // 255 for the plate's planes, by label + 1, so that kNoPlane (-1) reads entry 0: the mask is
  // then one lookup a pixel, without a branch the labels' mix of planes would mispredict.
  static_assert(perception::kNoPlane == -1);
  std::vector<std::uint8_t> plate_value(frame.planes.size() + 1, 0);
  perception::PixelBox box = perception::PixelBox::none(w, h);
  for (const std::int32_t id : ids) {
    plate_value[static_cast<std::size_t>(id) + 1] = 255;
    box.add(frame.planes[id].box);
  }
  if (box.empty()) return false;
  PlateMask& m = *out;
  m.ox = std::max(0, box.u_min - 1);
  m.oy = std::max(0, box.v_min - 1);
  m.rw = std::min(w - 1, box.u_max + 1) - m.ox + 1;
  m.rh = std::min(h - 1, box.v_max + 1) - m.oy + 1;
  m.mask = cv::Mat1b(m.rh, m.rw);
  const std::uint8_t* const value_of = plate_value.data() + 1;
  for (int y = 0; y < m.rh; ++y) {
    auto* row = m.mask.ptr<std::uint8_t>(y);
    const std::int32_t* labels = &frame.labels[static_cast<std::size_t>(y + m.oy) * w + m.ox];
    for (int x = 0; x < m.rw; ++x) row[x] = value_of[labels[x]];
  }
  std::vector<std::vector<cv::Point>> contours;
  cv::findContours(m.mask, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_SIMPLE);
  std::vector<cv::Point> outline;
  for (const auto& c : contours) outline.insert(outline.end(), c.begin(), c.end());
  if (outline.size() < 3) return false;
  std::vector<cv::Point> hull;
  cv::convexHull(outline, hull);
  cv::Mat1b holes(m.rh, m.rw, static_cast<std::uint8_t>(0));
  cv::fillConvexPoly(holes, hull, cv::Scalar(255));
  holes.setTo(0, m.mask);
  // No hole reaches min_hole_pixels when all of them together do not (a third of the plates of
  // bench/frame's trial, most of them filling their hull), and then the labelling, most of the
  // detector's time, is not needed.
  if (cv::countNonZero(holes) < params.min_hole_pixels) return true;
  // The labelling's cost follows its input's area, and the holes' bounding box is on average
  // some three quarters of the plate's.
  const cv::Rect tight = cv::boundingRect(holes);
  m.labelled = cv::Rect(tight.x - 1, tight.y - 1, tight.width + 2, tight.height + 2) &
               cv::Rect(0, 0, m.rw, m.rh);
  cv::Mat stats, centroids;
  const int count = cv::connectedComponentsWithStats(holes(m.labelled), m.components, stats,
                                                     centroids, 4, CV_32S);
  for (int c = 1; c < count; ++c) {
    if (stats.at<int>(c, cv::CC_STAT_AREA) < params.min_hole_pixels) continue;
    PlateMask::Hole hole;
    hole.label = c;
    hole.x0 = stats.at<int>(c, cv::CC_STAT_LEFT) + m.labelled.x;
    hole.y0 = stats.at<int>(c, cv::CC_STAT_TOP) + m.labelled.y;
    hole.x1 = hole.x0 + stats.at<int>(c, cv::CC_STAT_WIDTH);
    hole.y1 = hole.y0 + stats.at<int>(c, cv::CC_STAT_HEIGHT);
    m.holes.push_back(hole);
  }
  // Raster order of each hole's first pixel (the leftmost of its top row), whatever order OpenCV
  // numbers them in (it promises none): which of two equal fits wins depends on it.
  for (PlateMask::Hole& h : m.holes) {
    h.first_x = h.x0;
    while (m.label_at(h.first_x, h.y0) != h.label) ++h.first_x;
  }
  std::sort(m.holes.begin(), m.holes.end(), [](const PlateMask::Hole& a, const PlateMask::Hole& b) {
    return std::make_pair(a.y0, a.first_x) < std::make_pair(b.y0, b.first_x);
  });
  return true;
}

// The edge points of hole `c` on the plate's plane (mid-way between a hole pixel and its plate
// neighbour), or none when anything but plate borders it: a bay of the outline, not a hole.
std::optional<std::vector<Vec2>> hole_edge(const perception::PlaneFrame& frame,
                                           const perception::Plane& plate,
                                           const PlateFrame& plane2d, const PlateMask& m,
                                           const PlateMask::Hole& hole) {
  const int c = hole.label;
  std::vector<Vec2> edge;
  for (int y = hole.y0; y < hole.y1; ++y) {
    for (int x = hole.x0; x < hole.x1; ++x) {
      if (m.label_at(x, y) != c) continue;
      const int dx[4] = {-1, 1, 0, 0}, dy[4] = {0, 0, -1, 1};
      for (int k = 0; k < 4; ++k) {
        const int xx = x + dx[k], yy = y + dy[k];
        if (xx < 0 || yy < 0 || xx >= m.rw || yy >= m.rh || m.label_at(xx, yy) == c) continue;
        if (!m.mask(yy, xx)) return std::nullopt;
        Vec3 p;
        if (frame.ray_on_plane(0.5 * (x + xx) + m.ox, 0.5 * (y + yy) + m.oy, plate, &p)) {
          edge.push_back(plane2d.to_2d(p));
        }
      }
    }
  }
  return edge;
}

// fitEllipse on the edge, checked against fitEllipseAMS; "" and `e` set, or why not.
std::string fit_ellipse(const std::vector<Vec2>& edge, const ManholeParams& params, Ellipse* e) {
  std::vector<cv::Point2f> points;
  points.reserve(edge.size());
  for (const Vec2& q : edge) {
    points.emplace_back(static_cast<float>(q.x() * kMillimetres),
                        static_cast<float>(q.y() * kMillimetres));
  }
  Ellipse ams;
  if (!normalise(cv::fitEllipse(points), edge, e) ||
      !normalise(cv::fitEllipseAMS(points), edge, &ams)) {
    return "ellipse fit failed";
  }
  const double tol = params.max_ams_disagreement;
  if ((e->centre - ams.centre).norm() > tol * e->a || std::abs(e->a - ams.a) > tol * e->a ||
      std::abs(e->b - ams.b) > tol * e->b) {
    return "fitEllipse and fitEllipseAMS disagree";
  }
  return "";
}

// The confidence test on a fitted hole: size, image border, residual; coverage of the edge
// around the ellipse in 36 bins.
void judge(const Ellipse& e, const std::vector<Vec2>& edge, const PlateFrame& plane2d,
           bool touches_border, const ManholeParams& params, ManholeDetection& d) {
  d.semi_major = e.a;
  d.semi_minor = e.b;
  d.major_axis = (e.major.x() * plane2d.u + e.major.y() * plane2d.v).normalized();
  d.residual = e.rms(edge);
  constexpr int kBins = 36;
  bool bins[kBins] = {};
  for (const Vec2& q : edge) {
    const Vec2 r = q - e.centre;
    const double t = std::atan2(r.dot(e.minor()) / e.b, r.dot(e.major) / e.a);
    bins[std::clamp(static_cast<int>((t + kPi) / (2 * kPi) * kBins), 0, kBins - 1)] = true;
  }
  d.coverage = static_cast<double>(std::count(bins, bins + kBins, true)) / kBins;
  d.size_ok = params.semi_major.contains(d.semi_major) && params.semi_minor.contains(d.semi_minor);
  d.inside_image = !touches_border;
  d.residual_ok = d.residual <= params.max_residual;
  d.confidence = std::clamp(d.coverage * (1.0 - d.residual / params.max_residual), 0.0, 1.0);
  d.status = d.size_ok && d.inside_image && d.residual_ok ? ManholeStatus::kFound
                                                          : ManholeStatus::kCandidate;
  d.reason.clear();
  if (!d.size_ok) d.reason += "size outside the expected range; ";
  if (!d.inside_image) d.reason += "hole cut by the image border; ";
  if (!d.residual_ok) d.reason += "residual above the limit; ";
  if (!d.reason.empty()) d.reason.resize(d.reason.size() - 2);
  for (int k = 0; k < 64; ++k) {
    const double t = 2 * kPi * k / 64;
    d.outline.push_back(
        plane2d.to_3d(e.centre + e.a * std::cos(t) * e.major + e.b * std::sin(t) * e.minor()));
  }
}

Fit fit_plate(const perception::PlaneFrame& frame, const perception::Plane& plate,
              const ManholeParams& params) {
  Fit best;
  best.detection.reason = "no hole in the plate";
  PlateMask m;
  if (!mask_plate(frame, plate, params, &m)) return best;
  const int w = frame.width(), h = frame.height();
  const PlateFrame plane2d(plate, -(frame.X_WC.linear().col(1)));
  const auto note = [&best](const std::string& reason) {
    if (!best.valid) best.detection.reason = reason;
  };
  for (const PlateMask::Hole& hole : m.holes) {
    const bool touches_border =
        hole.x0 + m.ox == 0 || hole.y0 + m.oy == 0 || hole.x1 + m.ox == w || hole.y1 + m.oy == h;
    const std::optional<std::vector<Vec2>> edge = hole_edge(frame, plate, plane2d, m, hole);
    if (!edge) continue;
    Fit fit;
    ManholeDetection& d = fit.detection;
    d.plate = plate.id;
    d.normal = plate.normal;
    d.edge_points = static_cast<int>(edge->size());
    if (d.edge_points < params.min_edge_points) {
      d.reason = "hole edge of " + std::to_string(d.edge_points) + " points, fewer than " +
                 std::to_string(params.min_edge_points);
      note(d.reason);
      continue;
    }
    Ellipse e;
    if (const std::string problem = fit_ellipse(*edge, params, &e); !problem.empty()) {
      note(problem);
      continue;
    }
    d.centre = plane2d.to_3d(e.centre);
    Vec2 centre_px;
    if (!frame.project(d.centre, &centre_px)) continue;
    const int cx = static_cast<int>(std::lround(centre_px.x())) - m.ox;
    const int cy = static_cast<int>(std::lround(centre_px.y())) - m.oy;
    if (m.component(cx, cy) != hole.label) {
      note("ellipse centre outside the hole");
      continue;
    }
    // Far outside the expected sizes it is no manhole at all, not even a candidate.
    if (e.b < 0.5 * params.semi_minor.min || e.a > 2.0 * params.semi_major.max) {
      note("hole too small or too large for a manhole");
      continue;
    }
    judge(e, *edge, plane2d, touches_border, params, d);
    fit.valid = true;
    if (!best.valid || better(d, best.detection)) best = std::move(fit);
  }
  return best;
}

}  // namespace

ManholeDetection detect_manhole(const perception::PlaneFrame& frame,
                                const std::optional<Vec3>& tunnel_axis,
                                const ManholeParams& params) {
  require_valid_params(params, "ManholeParams");
  const Vec3 across = tunnel_axis ? tunnel_axis->normalized() : Vec3(frame.X_WC.linear().col(2));
  const double cos_tol = std::cos(deg_to_rad(params.across_tolerance_deg));
  ManholeDetection best;
  best.reason = "no plate across the " + std::string(tunnel_axis ? "tunnel" : "view");
  bool any = false;
  for (const auto& plane : frame.planes) {
    if (plane.area < params.min_plate_area || std::abs(plane.normal.dot(across)) < cos_tol)
      continue;
    Fit fit = fit_plate(frame, plane, params);
    if (!fit.valid) {
      if (!any) best.reason = fit.detection.reason;
      continue;
    }
    if (!any || better(fit.detection, best)) best = std::move(fit.detection);
    any = true;
  }
  return best;
}

std::string opencv_version() { return cv::getVersionString(); }

}  // namespace sfnn::detection
