#pragma once
// What the commands read in the same way: the model and its clip, the parameters file and the
// fields. Each refuses what it cannot use with an InputError naming the option or file, and
// prints what it repaired as warnings on stderr.

#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "isoskin/base/params.h"
#include "isoskin/base/progress.h"
#include "isoskin/fields/bone_field.h"
#include "isoskin/io/frame_range.h"
#include "isoskin/rig/animation.h"
#include "isoskin/rig/import_sandbox.h"
#include "isoskin/rig/rig.h"

namespace isoskin::cli {

/// A model and a stretch of one of its clips (deform, compare).
struct ClipOptions {
  std::string model;
  std::vector<std::string> anims;
  std::string clip;
  std::string frames;  // "A:B[:STEP]"; empty: the whole clip
  double fps = 30.0;
};

/// MODEL, --anim, --clip, --frames (checked with parseFrameRange) and --fps.
void addClipOptions(CLI::App* cmd, ClipOptions& o);

/// One "warning: ..." line on stderr per entry.
void printWarnings(const std::vector<std::string>& warnings);

/// --import-memory MiB and --import-seconds S, options of the app itself (so every command takes
/// them, before or after its name): the limits of the import worker (import_sandbox.h).
void addImportLimitOptions(CLI::App& app);
const ImportLimits& importLimits();

/// loadRigIsolated under importLimits(), printing the import's warnings; Ctrl-C stops it.
Rig loadModel(const std::string& model, const std::vector<std::string>& anims,
              ImportReport* report = nullptr);

/// The clip `name` (--clip) of `rig`, or nullptr when `name` is empty.
const AnimationClip* findClipOption(const Rig& rig, const std::string& name);

/// The frames to play: --frames when given (a warning when they go past the clip's last frame,
/// where the clip holds its last pose), else the whole of `clip`; none without a clip.
FrameRange framesOption(const ClipOptions& o, const AnimationClip* clip);

/// The parameters in `path` (--params), or the defaults when it is empty.
ImplicitSkinningParams loadParamsOption(const std::string& path);

/// The fields in `path` (a .vdb from 'bake'), read by loadFieldsIsolated under importLimits();
/// checked against `rig` when it is given (refused when baked for another model).
BakedFields loadFieldsOption(const std::string& path, const Rig* rig);

/// The fields for `rig`: read from `fieldsPath` (--fields; loadFieldsOption) or, when it is
/// empty, baked with `params`, printing the sampling warnings.
BakedFields fieldsFor(const Rig& rig, const ImplicitSkinningParams& params,
                      const std::string& fieldsPath, Progress& progress);

}  // namespace isoskin::cli
