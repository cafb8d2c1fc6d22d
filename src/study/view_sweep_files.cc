#include <cmath>
#include <limits>
#include <sstream>

#include "core/files.h"
#include "core/format.h"
#include "core/yaml_writer.h"
#include "study/statistics.h"
#include "study/view_sweep.h"

namespace sfnn::experiment {
namespace {

// A value for a CSV cell, or "" when `present` is false.
std::string cell(bool present, double value) { return present ? format_significant(value) : ""; }
std::string cell(bool present, std::int64_t value) { return present ? std::to_string(value) : ""; }

}  // namespace

std::string views_csv(const SweepResult& result) {
  std::ostringstream csv;
  csv << "view,eye_x,eye_y,eye_z,target_x,target_y,target_z,planes";
  for (int w = 0; w < detection::kWalls; ++w) csv << ",wall_area_" << detection::wall_name(w);
  csv << ",tunnel_visible,tunnel_found,tunnel_correct,tunnel_width,tunnel_height,"
         "tunnel_size_error,tunnel_axis_error_deg,tunnel_centre_error,manhole_visible,"
         "manhole_status,manhole_matched,manhole_correct,manhole_size_error,"
         "manhole_centre_error,manhole_axis_error_deg,manhole_normal_error_deg\n";
  for (std::size_t i = 0; i < result.views.size(); ++i) {
    const SweepView& v = result.views[i];
    const ViewScore& s = v.score;
    const auto& tf = v.found.tunnel;
    const auto& mf = v.found.manhole;
    const Vec3& e = v.view.eye;
    const Vec3& t = v.view.target;
    csv << i << ',' << format_significant(e.x()) << ',' << format_significant(e.y()) << ','
        << format_significant(e.z()) << ',' << format_significant(t.x()) << ','
        << format_significant(t.y()) << ',' << format_significant(t.z()) << ',' << v.planes;
    for (const double area : s.visibility.wall_area) csv << ',' << format_significant(area);
    csv << ',' << s.visibility.tunnel << ',' << tf.found() << ',' << s.tunnel_correct(v.found)
        << ',' << cell(tf.found(), tf.width) << ',' << cell(tf.found(), tf.height) << ','
        << cell(tf.found(), s.tunnel.size_error) << ','
        << cell(tf.found(), rad_to_deg(s.tunnel.axis_angle_error)) << ','
        << cell(tf.found(), s.tunnel.centre_error) << ','
        << cell(s.visibility.manhole >= 0, std::int64_t{s.visibility.manhole}) << ','
        << detection::to_string(mf.status) << ','
        << cell(s.manhole_scored, std::int64_t{s.manhole.manhole}) << ','
        << s.manhole_correct(v.found) << ',' << cell(s.manhole_scored, s.manhole.size_error) << ','
        << cell(s.manhole_scored, s.manhole.centre_error) << ','
        << cell(s.manhole_scored, rad_to_deg(s.manhole.axis_angle_error)) << ','
        << cell(s.manhole_scored, rad_to_deg(s.manhole.normal_angle_error)) << '\n';
  }
  return csv.str();
}

std::string precision_recall_csv(const SweepResult& result) {
  std::ostringstream csv;
  csv << "feature,views,visible,found,true_positives,false_positives,precision,recall\n";
  for (const auto& [name, tally] :
       {std::pair{"tunnel", result.tunnel}, std::pair{"manhole", result.manhole}}) {
    csv << name << ',' << tally.views << ',' << tally.visible << ',' << tally.found << ','
        << tally.true_positives << ',' << tally.false_positives << ','
        << format_significant(tally.precision()) << ',' << format_significant(tally.recall())
        << '\n';
  }
  return csv.str();
}

std::string errors_csv(const SweepResult& result) {
  std::vector<double> t_size, t_axis, t_centre, m_size, m_axis, m_normal, m_centre, candidate;
  for (const SweepView& v : result.views) {
    const ViewScore& s = v.score;
    if (v.found.tunnel.found()) {
      t_size.push_back(s.tunnel.size_error);
      t_axis.push_back(rad_to_deg(s.tunnel.axis_angle_error));
      t_centre.push_back(s.tunnel.centre_error);
    }
    if (!s.manhole_scored) continue;
    if (v.found.manhole.found()) {
      m_size.push_back(s.manhole.size_error);
      m_axis.push_back(rad_to_deg(s.manhole.axis_angle_error));
      m_normal.push_back(rad_to_deg(s.manhole.normal_angle_error));
      m_centre.push_back(s.manhole.centre_error);
    } else {
      candidate.push_back(s.manhole.centre_error);
    }
  }
  std::ostringstream csv;
  csv << "feature,metric,unit,count,mean,median,p95,max\n";
  const auto row = [&csv](const char* feature, const char* metric, const char* unit,
                          const std::vector<double>& values) {
    const Summary s = summarise(values);
    csv << feature << ',' << metric << ',' << unit << ',' << s.count << ','
        << format_significant(s.mean) << ',' << format_significant(s.median) << ','
        << format_significant(s.p95) << ',' << format_significant(s.max) << '\n';
  };
  row("tunnel", "size_error", "fraction", t_size);
  row("tunnel", "axis_angle_error", "deg", t_axis);
  row("tunnel", "centre_error", "m", t_centre);
  row("manhole", "size_error", "fraction", m_size);
  row("manhole", "axis_angle_error", "deg", m_axis);
  row("manhole", "normal_angle_error", "deg", m_normal);
  row("manhole", "centre_error", "m", m_centre);
  row("manhole_candidate", "centre_error", "m", candidate);
  return csv.str();
}

std::string timing_csv(const SweepResult& result) {
  std::vector<double> cloud, normals, planes, area, perception, tunnel, manhole, total;
  for (const SweepView& v : result.views) {
    cloud.push_back(v.times.cloud);
    normals.push_back(v.times.normals);
    planes.push_back(v.times.planes);
    area.push_back(v.times.area);
    perception.push_back(v.times.total);
    tunnel.push_back(v.found.times.tunnel);
    manhole.push_back(v.found.times.manhole);
    total.push_back(v.times.total + v.found.times.tunnel + v.found.times.manhole);
  }
  std::ostringstream csv;
  csv << "stage,mean_ms,median_ms,p95_ms,max_ms\n";
  const auto row = [&csv](const char* stage, const std::vector<double>& values) {
    const Summary s = summarise(values);
    csv << stage << ',' << format_significant(s.mean) << ',' << format_significant(s.median) << ','
        << format_significant(s.p95) << ',' << format_significant(s.max) << '\n';
  };
  row("cloud", cloud);
  row("normals", normals);
  row("planes", planes);
  row("area", area);
  row("perception", perception);
  row("tunnel_detector", tunnel);
  row("manhole_detector", manhole);
  row("total", total);
  return csv.str();
}

std::string sweep_yaml(const SweepSettings& settings, const SweepResult& result) {
  YamlWriter out;
  out.comment(
      "Settings of a detect-sweep run (`detect --sweep DIR --view K` replays view K) "
      "and its tallies");
  out.begin_map().key("detect_sweep").begin_map();
  out.key("scene").value(result.scene).key("scene_file").value(settings.scene_file);
  out.key("views").value(settings.views);
  out.key("seed").value(std::to_string(settings.seed));
  out.key("max_yaw_deg").value(settings.max_yaw_deg);
  out.key("max_pitch_deg").value(settings.max_pitch_deg);
  out.key("margin").value(settings.margin);
  out.key("camera_file").value(settings.pipeline.camera_file);
  out.key("noise").value(result.noise);
  out.key("noise_config").value(settings.pipeline.noise_config);
  out.key("perception_config").value(settings.pipeline.perception_config);
  out.key("detection_config").value(settings.pipeline.detection_config);
  for (const auto& [name, tally] :
       {std::pair{"tunnel", result.tunnel}, std::pair{"manhole", result.manhole}}) {
    out.key(name).begin_map();
    out.key("visible").value(static_cast<std::int64_t>(tally.visible));
    out.key("found").value(static_cast<std::int64_t>(tally.found));
    out.key("true_positives").value(static_cast<std::int64_t>(tally.true_positives));
    out.key("false_positives").value(static_cast<std::int64_t>(tally.false_positives));
    out.key("precision").value(tally.precision()).key("recall").value(tally.recall());
    out.end_map();
  }
  out.key("manhole_candidates").value(static_cast<std::int64_t>(result.manhole_candidates));
  out.end_map().end_map();
  return out.str();
}

void write_sweep(const SweepSettings& settings, const SweepResult& result, const std::string& dir) {
  prepare_output_folder(dir, {"sweep.yaml"},
                        {"views.csv", "precision_recall.csv", "errors.csv", "timing.csv"});
  write_text_file(path_in(dir, "views.csv"), views_csv(result));
  write_text_file(path_in(dir, "precision_recall.csv"), precision_recall_csv(result));
  write_text_file(path_in(dir, "errors.csv"), errors_csv(result));
  write_text_file(path_in(dir, "timing.csv"), timing_csv(result));
  write_text_file(path_in(dir, "sweep.yaml"),
                  sweep_yaml(settings, result));  // last: the run finished
}

}  // namespace sfnn::experiment
