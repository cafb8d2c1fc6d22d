#include "app/scan_output.h"

#include <filesystem>
#include <map>

#include "core/files.h"
#include "core/yaml_writer.h"
#include "perception/organized_cloud.h"
#include "render/image_io.h"
#include "world/ground_truth.h"

namespace sfnn::app {

void write_scan_outputs(const sensor::Scan& scan, const world::Scene& scene,
                        const ScanProvenance& provenance, const std::string& dir) {
  prepare_output_folder(dir, {"scan.yaml"},
                        {"depth.png", "depth_preview.png", "labels.png", "labels_preview.png",
                         "cloud.pcd", "camera.yaml"});
  const auto path = [&dir](const char* name) {
    return (std::filesystem::path(dir) / name).string();
  };
  const sensor::DepthImage& image = scan.image;
  const auto& k = image.intrinsics;

  render::write_depth_png(image, path("depth.png"));
  render::write_depth_preview_png(image, k.min_range, k.max_range, path("depth_preview.png"));
  render::write_label_png(scan.labels, k.width, k.height, path("labels.png"));
  render::write_label_preview_png(scan.labels, k.width, k.height, path("labels_preview.png"));
  perception::write_pcd(perception::depth_to_cloud(image), path("cloud.pcd"));
  write_text_file(path("camera.yaml"), sensor::camera_yaml(k, image.X_WC));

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
  write_text_file(path("scan.yaml"), out.str());
}

}  // namespace sfnn::app
