#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "cli_inputs.h"
#include "commands.h"
#include "isoskin/base/error.h"
#include "isoskin/fields/field_io.h"
#include "isoskin/fields/iso_surface.h"

namespace isoskin::cli {

Command addIsosurfaceCommand(CLI::App& app) {
  struct Options {
    std::string fields;
    std::vector<std::string> bones;
    double iso = 0.5;
    std::string output;
  };
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(
      "isosurface", "Mesh the f = 1/2 surface of baked fields (model rest frame) into one OBJ");
  cmd->add_option("FIELDS", o->fields, "A .vdb written by 'bake'")->required();
  cmd->add_option("--bone", o->bones, "Only this bone (repeatable; default: every bone)");
  cmd->add_option("--iso", o->iso, "Iso value of f")
      ->check(CLI::Range(0.01, 0.99))
      ->default_val(0.5);
  cmd->add_option("-o,--output", o->output, "OUT.obj, one object per bone")->required();
  return [o]() {
    const BakedFields fields = loadFieldsOption(o->fields, nullptr);
    std::vector<const BoneField*> chosen;
    for (const std::string& name : o->bones) {
      const BoneField* f = fields.findBone(name);
      if (f == nullptr) {
        std::string known;
        for (const BoneField& b : fields.bones)
          known += (known.empty() ? "" : ", ") + b.info().bone;
        throw InputError(o->fields, "no field for bone '" + name + "' (it has: " + known + ")");
      }
      chosen.push_back(f);
    }
    if (o->bones.empty())
      for (const BoneField& f : fields.bones)
        chosen.push_back(&f);
    std::vector<std::string> names;
    std::vector<TriangleMesh> meshes;
    for (const BoneField* f : chosen) {
      names.push_back(f->info().bone);
      meshes.push_back(isoSurface(*f, o->iso));
      std::printf("%-24s %8zu vertices %8zu triangles\n", names.back().c_str(),
                  meshes.back().positions.size(), meshes.back().triangles.size());
    }
    writeObj(o->output, names, meshes);
    std::printf("wrote %zu surfaces (f = %g) to %s\n", meshes.size(), o->iso, o->output.c_str());
    return kOk;
  };
}

}  // namespace isoskin::cli
