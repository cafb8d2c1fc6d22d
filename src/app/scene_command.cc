#include <memory>

#include "app/commands.h"
#include "core/log.h"
#include "world/scene.h"

namespace sfnn::app {

void add_scene_command(CLI::App& app) {
  struct Args {
    std::string scene_file;
    std::string out_dir;
    std::string format = "ply";
  };
  auto args = std::make_shared<Args>();
  CLI::App* command = app.add_subcommand(
      "scene", "Export a scene as a mesh (PLY, OBJ or STL), its ground truth and a scene file");
  command->add_option("--scene", args->scene_file, "Scene YAML")->required();
  command->add_option("--out", args->out_dir, "Output folder")->required();
  command->add_option("--format", args->format, "Mesh format")
      ->check(CLI::IsMember({"ply", "obj", "stl"}));
  command->callback([args] {
    const world::Scene scene = world::load_scene(args->scene_file);
    const std::string path = world::export_scene(scene, args->out_dir, "." + args->format);
    log_info(scene.name + ": " + std::to_string(scene.mesh.triangle_count()) + " triangles, " +
             std::to_string(scene.truth.planes.size()) + " ground-truth planes -> " + path);
  });
}

}  // namespace sfnn::app
