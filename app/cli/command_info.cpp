#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli_inputs.h"
#include "commands.h"
#include "isoskin/rig/rig_info.h"

namespace isoskin::cli {

Command addInfoCommand(CLI::App& app) {
  struct Options {
    std::string model;
    std::vector<std::string> anims;
    bool json = false;
  };
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(
      "info", "Print vertices, triangles, joints and hierarchy, clips, influences and warnings");
  cmd->add_option("MODEL", o->model, "Model file (.gltf, .glb, .fbx, .dae) or 'default'")
      ->required();
  cmd->add_option("--anim", o->anims, "File whose clips bind to the model's joints by name");
  cmd->add_flag("--json", o->json, "Print JSON instead of text");
  return [o]() {
    ImportReport report;
    const Rig rig = loadModel(o->model, o->anims, &report);
    const std::string text =
        o->json ? rigInfoJson(rig, report).dump(2) + "\n" : rigInfoText(rig, report);
    std::fputs(text.c_str(), stdout);
    return kOk;
  };
}

}  // namespace isoskin::cli
