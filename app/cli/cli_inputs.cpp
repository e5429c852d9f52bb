#include "cli_inputs.h"

#include <cstdio>
#include <string>

#include "isoskin/base/error.h"
#include "isoskin/fields/field_io.h"
#include "isoskin/fields/fit_and_bake.h"
#include "isoskin/implicit/implicit_deformer.h"
#include "isoskin/io/frame_range.h"
#include "isoskin/rig/rig_import.h"
#include "progress_line.h"

namespace isoskin::cli {

void addClipOptions(CLI::App* cmd, ClipOptions& o) {
  cmd->add_option("MODEL", o.model, "Model file (.gltf, .glb, .fbx, .dae) or 'default'")
      ->required();
  cmd->add_option("--anim", o.anims, "File whose clips bind to the model's joints by name");
  cmd->add_option("--clip", o.clip, "Clip name or index (default: the first clip)");
  cmd->add_option("--frames", o.frames, "Frames A:B[:STEP], inclusive (default: the whole clip)")
      ->check(
          [](const std::string& text) {
            try {
              parseFrameRange(text);
              return std::string();
            } catch (const InputError& e) {
              return e.problem();
            }
          },
          "A:B[:STEP]");
  cmd->add_option("--fps", o.fps, "Frames per second: frame f is at f / fps seconds")
      ->check(CLI::Range(1.0, 1000.0))
      ->default_val(30.0);
}

void printWarnings(const std::vector<std::string>& warnings) {
  for (const std::string& w : warnings)
    std::fprintf(stderr, "warning: %s\n", w.c_str());
}

namespace {

ImportLimits gImportLimits;

// read(progress) under a ProgressLine named `name`; on Ctrl-C the line says it was interrupted.
template <class Read>
auto underProgressLine(const char* name, Read&& read) {
  ProgressLine progress;
  progress.start(name);
  try {
    auto result = read(progress);
    progress.end();
    return result;
  } catch (const Cancelled&) {
    progress.end();
    throw;
  }
}

}  // namespace

void addImportLimitOptions(CLI::App& app) {
  // Subcommands made after this pass options they do not know up to the app.
  app.fallthrough();
  app.add_option_function<double>(
         "--import-memory",
         [](double mib) { gImportLimits.memoryBytes = static_cast<uint64_t>(mib * 1048576.0); },
         "Memory a model import may take, MiB (default: 4096, or half the RAM when less)")
      ->check(CLI::Range(16.0, 1048576.0));
  app.add_option_function<double>(
         "--import-seconds", [](double s) { gImportLimits.setSeconds(s); },
         "CPU seconds a model import may take (wall clock: 1.5 times that; default 120)")
      ->check(CLI::Range(1.0, 86400.0));
}

const ImportLimits& importLimits() {
  return gImportLimits;
}

Rig loadModel(const std::string& model, const std::vector<std::string>& anims,
              ImportReport* report) {
  ImportReport local;
  ImportReport& r = report != nullptr ? *report : local;
  Rig rig = underProgressLine("import", [&](Progress& progress) {
    return loadRigIsolated(model, anims, r, gImportLimits, progress);
  });
  if (report == nullptr) printWarnings(r.warnings);
  return rig;
}

const AnimationClip* findClipOption(const Rig& rig, const std::string& name) {
  if (name.empty()) return nullptr;
  const int c = rig.findClip(name);
  if (c < 0) throw InputError("--clip", "the model has " + rig.missingClip(name));
  return &rig.clips[static_cast<size_t>(c)];
}

FrameRange framesOption(const ClipOptions& o, const AnimationClip* clip) {
  if (o.frames.empty()) return clip != nullptr ? clipFrames(clip->duration, o.fps) : FrameRange{};
  const FrameRange range = parseFrameRange(o.frames);
  if (clip != nullptr) {
    const int end = clipFrames(clip->duration, o.fps).last;
    if (range.last > end) {
      char fps[32];
      std::snprintf(fps, sizeof fps, "%g", o.fps);
      printWarnings({"--frames " + o.frames + ": clip '" + clip->name + "' ends at frame " +
                     std::to_string(end) + " at " + fps +
                     " fps; the frames after it hold its last pose"});
    }
  }
  return range;
}

ImplicitSkinningParams loadParamsOption(const std::string& path) {
  return path.empty() ? ImplicitSkinningParams{} : loadParams(path);
}

BakedFields loadFieldsOption(const std::string& path, const Rig* rig) {
  BakedFields fields = underProgressLine("read fields", [&](Progress& progress) {
    return loadFieldsIsolated(path, gImportLimits, progress);
  });
  if (rig != nullptr) checkFieldsFor(fields, *rig, path);
  return fields;
}

BakedFields fieldsFor(const Rig& rig, const ImplicitSkinningParams& params,
                      const std::string& fieldsPath, Progress& progress) {
  if (!fieldsPath.empty()) return loadFieldsOption(fieldsPath, &rig);
  std::vector<std::string> warnings;
  BakedFields fields = fitAndBakeFields(rig, params, progress, &warnings);
  printWarnings(warnings);
  return fields;
}

}  // namespace isoskin::cli
