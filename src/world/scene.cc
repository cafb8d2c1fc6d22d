#include "world/scene.h"

#include "world/scene_family.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>

#include "core/error.h"
#include "core/files.h"
#include "core/format.h"
#include "core/plain_name.h"
#include "core/yaml_writer.h"
#include "world/box_girder.h"
#include "world/mesh_io.h"
#include "world/scene_family.h"

namespace sfnn::world {

View read_view(const ConfigNode& node) {
  const MapReader map(node);
  View view;
  view.eye = map.vec3("eye", NumberRule::any("metres"));
  view.target = map.vec3("target", NumberRule::any("metres"));
  if ((view.target - view.eye).norm() < 1e-6) {
    map.get("target").fail("expected a target away from 'eye'");
  }
  map.finish();
  return view;
}

Vec3 BaseSite::forward() const {
  const Vec3 n = normal.normalized();
  Vec3 reference = Vec3::UnitX() - n * n.x();
  if (reference.norm() < 1e-6) reference = Vec3::UnitZ() - n * n.z();
  reference.normalize();
  return Eigen::AngleAxisd(heading, n) * reference;
}

const BaseSite& Scene::base(const std::string& base_name) const {
  std::string known;
  for (const BaseSite& site : bases) {
    if (site.name == base_name) return site;
    known += (known.empty() ? "" : ", ") + site.name;
  }
  throw UsageError("scene '" + name + "' has no base '" + base_name +
                   "' (known: " + (known.empty() ? "none" : known) + ")");
}

Eigen::AlignedBox3d Scene::reach_bounds() const {
  Eigen::AlignedBox3d box = mesh.bounds();
  box.min().array() -= kReachMargin;
  box.max().array() += kReachMargin;
  return box;
}

std::string Scene::reach_problem(const Vec3& point) const {
  const Eigen::AlignedBox3d box = reach_bounds();
  if (point.allFinite() && box.contains(point)) return "";
  auto range = [&](int axis) {
    return format_number(box.min()[axis]) + " to " + format_number(box.max()[axis]);
  };
  return "expected a point within " + format_number(kReachMargin) + " m of scene '" + name +
         "' (x " + range(0) + ", y " + range(1) + ", z " + range(2) + ")";
}

BaseSite read_base_site(const ConfigNode& node) {
  const MapReader map(node);
  BaseSite site;
  site.name = map.string("name");
  site.point = map.vec3("point", NumberRule::any("metres"));
  site.normal = map.unit_vec3("normal");
  site.heading =
      deg_to_rad(map.number_or("heading_deg", NumberRule::between(-360, 360, "degrees"), 0.0));
  map.finish();
  return site;
}

namespace {

// The name becomes file names (`scene` writes <name>.ply): one plain component, no path.
std::string read_scene_name(const MapReader& map) { return plain_name(map, "name"); }

std::vector<BaseSite> read_base_sites(const ConfigNode& list) {
  std::vector<BaseSite> bases;
  for (const ConfigNode& node : list.elements()) {
    bases.push_back(read_base_site(node));
    for (std::size_t i = 0; i + 1 < bases.size(); ++i) {
      if (bases[i].name == bases.back().name) {
        node.fail("expected a base name not used before, got \"" + bases.back().name + "\"");
      }
    }
  }
  return bases;
}

// A user's mesh file, labelled by the planes of its ground-truth sidecar.
void read_mesh_scene(const ConfigNode& node, Scene& scene) {
  const MapReader m(node);
  const std::string file = m.file("file", "mesh file");
  const double scale = m.number_or("scale", NumberRule::positive("metres per mesh unit"), 1.0);
  const std::string truth_file = m.file("ground_truth", "ground truth");
  const double tolerance =
      m.number_or("label_tolerance", NumberRule::between(1e-5, 0.1, "metres"), 0.005);
  m.finish();
  scene.mesh = read_mesh_file(file, scale);
  scene.truth = read_ground_truth(ConfigNode::parse_file(truth_file));
  label_mesh_by_planes(scene.mesh, scene.truth, tolerance);
}

// Points are checked against the mesh they refer to, so only once it is read.
void check_points_in_reach(const Scene& scene, const MapReader& map) {
  const MapReader view(map.get("default_view"));
  for (const char* key : {"eye", "target"}) {
    const Vec3 point = key[0] == 'e' ? scene.default_view.eye : scene.default_view.target;
    if (const std::string problem = scene.reach_problem(point); !problem.empty()) {
      view.get(key).fail(problem);
    }
  }
  if (const auto bases = map.find("bases")) {
    for (std::size_t i = 0; i < scene.bases.size(); ++i) {
      if (const std::string problem = scene.reach_problem(scene.bases[i].point); !problem.empty()) {
        MapReader((*bases)[i]).get("point").fail(problem);
      }
    }
  }
}

}  // namespace

Scene read_scene(const ConfigNode& root) {
  const ConfigNode scene_node = read_section(root, "scene");
  const MapReader map(scene_node);
  Scene scene;
  scene.source = root.file();
  scene.name = read_scene_name(map);
  scene.description = map.string_or("description", "");
  scene.default_view = read_view(map.get("default_view", "a map with eye and target"));
  if (const auto bases = map.find("bases")) scene.bases = read_base_sites(*bases);

  const auto girder = map.find("box_girder");
  const auto mesh = map.find("mesh");
  if (girder.has_value() == mesh.has_value()) {
    scene_node.fail(
        "expected exactly one of 'box_girder' (a generated scene) or 'mesh' "
        "(a mesh file with ground truth)");
  }
  if (girder) {
    GeneratedScene generated = generate_box_girder(read_box_girder_params(*girder));
    scene.mesh = std::move(generated.mesh);
    scene.truth = std::move(generated.truth);
  } else {
    read_mesh_scene(*mesh, scene);
  }
  map.finish();
  validate_mesh(scene.mesh, scene.source);
  check_points_in_reach(scene, map);
  return scene;
}

std::optional<FamilyScene> family_scene(const std::string& reference) {
  const std::size_t hash = reference.rfind('#');
  if (hash == std::string::npos || hash + 1 == reference.size() || hash == 0) return std::nullopt;
  const std::string digits = reference.substr(hash + 1);
  if (digits.size() > 9 ||
      !std::all_of(digits.begin(), digits.end(), [](char c) { return c >= '0' && c <= '9'; })) {
    return std::nullopt;
  }
  return FamilyScene{reference.substr(0, hash), std::stoi(digits)};
}

std::string scene_reference(const ConfigNode& node) {
  const auto drawn = family_scene(node.to_string());
  if (!drawn) return node.to_existing_file("scene file");
  return node.existing_file(drawn->family_file, "scene family") + "#" +
         std::to_string(drawn->index);
}

Scene load_scene(const std::string& path) {
  if (const auto drawn = family_scene(path)) {
    return draw_scene(load_scene_family(drawn->family_file), drawn->index).scene;
  }
  return read_scene(ConfigNode::parse_file(path));
}

std::string export_scene(const Scene& scene, const std::string& dir,
                         const std::string& mesh_extension) {
  const std::string mesh_name = scene.name + mesh_extension;
  const std::string truth_name = scene.name + ".gt.yaml";
  prepare_output_folder(dir, {scene.name + ".yaml"}, {mesh_name, truth_name});
  write_mesh_file(scene.mesh, (std::filesystem::path(dir) / mesh_name).string());
  write_text_file((std::filesystem::path(dir) / truth_name).string(),
                  ground_truth_to_yaml(scene.truth));

  YamlWriter out;
  out.comment("Exported by sfnn-bench from " + scene.source);
  out.begin_map().key("scene").begin_map();
  out.key("name").value(scene.name);
  if (!scene.description.empty()) out.key("description").value(scene.description);
  out.key("default_view").begin_map();
  const Vec3& e = scene.default_view.eye;
  const Vec3& t = scene.default_view.target;
  out.key("eye").numbers({e.x(), e.y(), e.z()}).key("target").numbers({t.x(), t.y(), t.z()});
  out.end_map();
  if (!scene.bases.empty()) {
    out.key("bases").begin_list();
    for (const BaseSite& site : scene.bases) {
      out.begin_map().key("name").value(site.name);
      out.key("point").numbers({site.point.x(), site.point.y(), site.point.z()});
      out.key("normal").numbers({site.normal.x(), site.normal.y(), site.normal.z()});
      out.key("heading_deg").value(rad_to_deg(site.heading));
      out.end_map();
    }
    out.end_list();
  }
  out.key("mesh").begin_map().key("file").value(mesh_name).key("ground_truth").value(truth_name);
  out.end_map();
  out.end_map().end_map();
  const std::string scene_path = (std::filesystem::path(dir) / (scene.name + ".yaml")).string();
  write_text_file(scene_path, out.str());
  return scene_path;
}

}  // namespace sfnn::world
