#include <memory>

#include "app/commands.h"
#include "core/error.h"
#include "core/files.h"
#include "core/log.h"
#include "world/scene.h"
#include "world/scene_family.h"

namespace sfnn::app {

void add_scene_command(CLI::App& app) {
  struct Args {
    std::string scene_file;
    std::string family_file;
    int index = -1;
    std::string out_dir;
    std::string format = "ply";
  };
  auto args = std::make_shared<Args>();
  CLI::App* command = app.add_subcommand(
      "scene",
      "Export a scene, or scene I of a family, as a mesh (PLY, OBJ or STL), its ground truth and "
      "a scene file (and a family's draw as the box_girder scene file that makes it)");
  auto* scene = command->add_option("--scene", args->scene_file, "Scene YAML");
  auto* family = command->add_option("--family", args->family_file, "Scene family YAML");
  scene->excludes(family);
  command->add_option("--index", args->index, "The family's scene to draw (0, 1, ...)")
      ->needs(family);
  command->add_option("--out", args->out_dir, "Output folder")->required();
  command->add_option("--format", args->format, "Mesh format")
      ->check(CLI::IsMember({"ply", "obj", "stl"}));
  command->callback([args] {
    if (args->scene_file.empty() == args->family_file.empty()) {
      throw UsageError("give --scene FILE, or --family FILE --index I");
    }
    if (!args->family_file.empty() && args->index < 0) {
      throw UsageError("--family needs --index I (0 or more): the scene of the family to draw");
    }
    std::string note;
    world::Scene loaded;
    if (args->family_file.empty()) {
      loaded = world::load_scene(args->scene_file);
    } else {
      world::DrawnScene drawn =
          world::draw_scene(world::load_scene_family(args->family_file), args->index);
      ensure_directory(args->out_dir);
      write_text_file(path_in(args->out_dir, drawn.scene.name + ".girder.yaml"), drawn.yaml);
      note = ", " + std::to_string(drawn.redrawn.size()) + " redraws";
      for (const std::string& rule : drawn.redrawn) log_debug("redrawn: " + rule);
      loaded = std::move(drawn.scene);
    }
    const std::string path = world::export_scene(loaded, args->out_dir, "." + args->format);
    log_info(loaded.name + ": " + std::to_string(loaded.mesh.triangle_count()) + " triangles, " +
             std::to_string(loaded.truth.planes.size()) + " ground-truth planes" + note + " -> " +
             path);
  });
}

}  // namespace sfnn::app
