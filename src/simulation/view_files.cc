#include "simulation/view_files.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <map>
#include <sstream>

#include "core/files.h"
#include "core/yaml_writer.h"
#include "perception/organized_cloud.h"
#include "render/image_io.h"
#include "world/ground_truth.h"

namespace sfnn::experiment {
namespace {

std::vector<double> vec(const Vec3& v) { return {v.x(), v.y(), v.z()}; }

}  // namespace

std::string planes_csv(const perception::PlaneFrame& frame) {
  std::ostringstream out;
  out << "id,point_x,point_y,point_z,normal_x,normal_y,normal_z,offset,area,area_footprint,"
         "area_mesh,inliers,rms\n";
  char line[512];
  for (const auto& p : frame.planes) {
    std::snprintf(line, sizeof line,
                  "%d,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%zu,%.6f\n", p.id,
                  p.point.x(), p.point.y(), p.point.z(), p.normal.x(), p.normal.y(), p.normal.z(),
                  p.offset, p.area, p.area_footprint, p.area_mesh, p.inliers, p.rms);
    out << line;
  }
  return out.str();
}

void write_planes_png(const sensor::DepthImage& image, const perception::PlaneFrame& frame,
                      const detection::FrameDetection& detection, const std::string& path) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::vector<Vec2> centres(frame.planes.size(), Vec2(nan, nan));
  std::vector<Vec2> sums(frame.planes.size(), Vec2::Zero());
  for (std::size_t i = 0; i < frame.labels.size(); ++i) {
    const auto id = frame.labels[i];
    if (id >= 0)
      sums[id] +=
          Vec2(static_cast<double>(i % frame.width()), static_cast<double>(i / frame.width()));
  }
  for (const auto& p : frame.planes) {
    // The inlier pixel nearest the mean pixel, so the label sits on the plane.
    const Vec2 mean = sums[p.id] / static_cast<double>(p.inliers);
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < frame.labels.size(); i += 7) {
      if (frame.labels[i] != p.id) continue;
      const Vec2 q(static_cast<double>(i % frame.width()), static_cast<double>(i / frame.width()));
      if ((q - mean).squaredNorm() < best) {
        best = (q - mean).squaredNorm();
        centres[p.id] = q;
      }
    }
  }
  std::vector<std::vector<Vec2>> polylines;
  if (detection.manhole.has_centre()) {
    std::vector<Vec2> line;
    for (const Vec3& p : detection.manhole.outline) {
      Vec2 q;
      if (frame.project(p, &q)) line.push_back(q);
    }
    polylines.push_back(line);
  }
  char text[256];
  std::vector<std::string> caption;
  const auto& t = detection.tunnel;
  if (t.found()) {
    std::snprintf(text, sizeof text, "tunnel: found, %.2f x %.2f m, confidence %.2f", t.width,
                  t.height, t.confidence);
  } else {
    std::snprintf(text, sizeof text, "tunnel: not found (%s)", t.reason.c_str());
  }
  caption.emplace_back(text);
  const auto& m = detection.manhole;
  if (m.has_centre()) {
    std::snprintf(text, sizeof text, "manhole: %s, %.2f x %.2f m%s%s",
                  detection::to_string(m.status), 2 * m.semi_major, 2 * m.semi_minor,
                  m.reason.empty() ? "" : ", ", m.reason.c_str());
  } else {
    std::snprintf(text, sizeof text, "manhole: none (%s)", m.reason.c_str());
  }
  caption.emplace_back(text);
  std::snprintf(text, sizeof text, "%zu planes", frame.planes.size());
  caption.emplace_back(text);
  render::write_planes_png(image, image.intrinsics.min_range, image.intrinsics.max_range,
                           frame.labels, centres, polylines, caption, path);
}

std::string timing_yaml(const ViewResult& view) {
  const perception::PlaneFrame& frame = view.frame;
  const detection::FrameDetection& d = view.found;
  YamlWriter out;
  out.comment("Wall-clock milliseconds of this run's stages (they vary from run to run)");
  out.begin_map().key("time_ms").begin_map();
  out.key("cloud").value(frame.times.cloud).key("normals").value(frame.times.normals);
  out.key("planes").value(frame.times.planes).key("area").value(frame.times.area);
  out.key("perception").value(frame.times.total);
  out.key("tunnel").value(d.times.tunnel).key("manhole").value(d.times.manhole);
  out.end_map().end_map();
  return out.str();
}

namespace {

// The tunnel found, and against the ground truth when the scene has a tunnel.
void write_tunnel(YamlWriter& out, const detection::TunnelDetection& t, const ViewScore& s) {
  out.key("tunnel").begin_map();
  out.key("found").value(t.found());
  if (t.found()) {
    out.key("confidence").value(t.confidence);
    out.key("axis").numbers(vec(t.axis)).key("centre").numbers(vec(t.centre));
    out.key("width_axis").numbers(vec(t.width_axis)).key("height_axis").numbers(vec(t.height_axis));
    out.key("width").value(t.width).key("height").value(t.height);
    out.key("wall_planes").begin_list();
    for (const auto& wall : t.wall_planes) {
      out.numbers(std::vector<double>(wall.begin(), wall.end()));
    }
    out.end_list();
  } else {
    out.key("reason").value(t.reason);
  }
  if (s.has_tunnel) {
    out.key("truth").begin_map();
    out.key("visible").value(s.visibility.tunnel);
    out.key("wall_area_m2").begin_map();  // in view on the ideal render
    for (int w = 0; w < detection::kWalls; ++w) {
      out.key(detection::wall_name(w)).value(s.visibility.wall_area[static_cast<std::size_t>(w)]);
    }
    out.end_map();
    if (t.found()) {
      out.key("width_error")
          .value(s.tunnel.width_error)
          .key("height_error")
          .value(s.tunnel.height_error);
      out.key("size_error").value(s.tunnel.size_error);
      out.key("axis_angle_error_deg").value(rad_to_deg(s.tunnel.axis_angle_error));
      out.key("centre_error").value(s.tunnel.centre_error);
      out.key("correct").value(s.tunnel.correct);
    }
    out.end_map();
  }
  out.end_map();
}

// The manhole found (or its candidate), and against the ground truth when the scene has one.
void write_manhole(YamlWriter& out, const detection::ManholeDetection& m, const ViewScore& s,
                   bool scene_has_manholes) {
  out.key("manhole").begin_map();
  out.key("status").value(detection::to_string(m.status));
  if (m.has_centre()) {
    out.key("plate").value(m.plate);
    out.key("centre").numbers(vec(m.centre)).key("normal").numbers(vec(m.normal));
    out.key("major_axis").numbers(vec(m.major_axis));
    out.key("semi_major").value(m.semi_major).key("semi_minor").value(m.semi_minor);
    out.key("residual").value(m.residual).key("coverage").value(m.coverage);
    out.key("confidence").value(m.confidence).key("edge_points").value(m.edge_points);
    out.key("test").begin_map();
    out.key("size_ok").value(m.size_ok).key("inside_image").value(m.inside_image);
    out.key("residual_ok").value(m.residual_ok);
    out.end_map();
  }
  if (!m.reason.empty()) out.key("reason").value(m.reason);
  if (scene_has_manholes) {
    out.key("truth").begin_map();
    out.key("visible").value(s.visibility.manhole >= 0);
    if (s.visibility.manhole >= 0) out.key("visible_manhole").value(s.visibility.manhole);
    if (s.manhole_scored) {
      out.key("manhole").value(s.manhole.manhole);
      out.key("size_error").value(s.manhole.size_error);
      out.key("centre_error").value(s.manhole.centre_error);
      out.key("axis_angle_error_deg").value(rad_to_deg(s.manhole.axis_angle_error));
      out.key("normal_angle_error_deg").value(rad_to_deg(s.manhole.normal_angle_error));
      out.key("correct").value(s.manhole.correct);
    }
    out.end_map();
  }
  out.end_map();
}

}  // namespace

std::string detection_yaml(const ViewProvenance& provenance, const world::Scene& scene,
                           const ViewResult& view) {
  const Pose& X_WC = view.ideal.image.X_WC;
  YamlWriter out;
  out.begin_map().key("detection").begin_map();
  out.key("scene").value(scene.name).key("scene_file").value(provenance.scene_file);
  if (!provenance.sweep.empty()) {
    out.key("sweep").value(provenance.sweep).key("view").value(provenance.view);
  }
  if (!provenance.robot.empty()) {
    out.key("robot").value(provenance.robot).key("q_deg").value(provenance.q_deg);
  }
  out.key("camera_position").numbers(vec(X_WC.translation()));
  out.key("camera_forward").numbers(vec(X_WC.linear().col(2)));
  out.key("noise").value(provenance.noise);
  out.key("seed").value(static_cast<std::int64_t>(provenance.seed));
  out.key("planes").value(static_cast<std::int64_t>(view.frame.planes.size()));
  write_tunnel(out, view.found.tunnel, view.score);
  write_manhole(out, view.found.manhole, view.score, !scene.truth.manholes.empty());
  out.end_map().end_map();
  return out.str();
}

void write_view_report(const ViewProvenance& provenance, const world::Scene& scene,
                       const ViewResult& view, const std::string& dir) {
  prepare_output_folder(dir, {"detection.yaml"}, {"planes.csv", "planes.png", "timing.yaml"});
  write_text_file(path_in(dir, "planes.csv"), planes_csv(view.frame));
  write_planes_png(view.measured.image, view.frame, view.found, path_in(dir, "planes.png"));
  write_text_file(path_in(dir, "timing.yaml"), timing_yaml(view));
  write_text_file(path_in(dir, "detection.yaml"), detection_yaml(provenance, scene, view));  // last
}

void write_depth_pictures(const sensor::DepthImage& image, const std::string& prefix) {
  const auto& k = image.intrinsics;
  render::write_depth_png(image, prefix + "depth.png");
  render::write_depth_preview_png(image, k.min_range, k.max_range, prefix + "depth_preview.png");
}

void write_scan_files(const sensor::Scan& scan, const world::Scene& scene,
                      const ScanProvenance& provenance, const std::string& dir) {
  prepare_output_folder(dir, {"scan.yaml"},
                        {"depth.png", "depth_preview.png", "labels.png", "labels_preview.png",
                         "cloud.pcd", "camera.yaml"});
  const sensor::DepthImage& image = scan.image;
  const auto& k = image.intrinsics;

  write_depth_pictures(image, path_in(dir, ""));
  render::write_label_png(scan.labels, k.width, k.height, path_in(dir, "labels.png"));
  render::write_label_preview_png(scan.labels, k.width, k.height,
                                  path_in(dir, "labels_preview.png"));
  perception::write_pcd(perception::depth_to_cloud(image), path_in(dir, "cloud.pcd"));
  write_text_file(path_in(dir, "camera.yaml"), sensor::camera_yaml(k, image.X_WC));

  std::map<std::uint16_t, std::size_t> pixels_per_part;
  for (const auto id : scan.labels) {
    if (id != world::kNoPart) ++pixels_per_part[id];
  }
  YamlWriter out;
  out.begin_map().key("scan").begin_map();
  out.key("scene").value(provenance.scene_name).key("scene_file").value(provenance.scene_file);
  out.key("noise").value(provenance.noise);
  out.key("seed").value(static_cast<std::int64_t>(provenance.seed));
  out.key("pixels").value(static_cast<std::int64_t>(image.depth.size()));
  out.key("pixels_with_depth").value(static_cast<std::int64_t>(image.valid_count()));
  out.key("parts_seen").begin_list();
  for (const auto& [id, count] : pixels_per_part) {
    const world::Part* part = scene.truth.part(id);
    out.begin_map().key("id").value(static_cast<int>(id));
    out.key("name").value(part ? part->name : std::string("?"));
    out.key("kind").value(part ? world::to_string(part->kind) : "other");
    out.key("pixels").value(static_cast<std::int64_t>(count));
    out.end_map();
  }
  out.end_list();
  out.end_map().end_map();
  write_text_file(path_in(dir, "scan.yaml"), out.str());
}

}  // namespace sfnn::experiment
