#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "cli_inputs.h"
#include "commands.h"
#include "isoskin/base/error.h"
#include "isoskin/base/params.h"
#include "isoskin/implicit/implicit_deformer.h"
#include "isoskin/io/cache_axes.h"
#include "isoskin/io/frame_range.h"
#include "isoskin/io/frame_sink.h"
#include "isoskin/rig/rig_import.h"
#include "isoskin/skinning/deform_sequence.h"
#include "progress_line.h"

namespace isoskin::cli {

Command addDeformCommand(CLI::App& app) {
  struct Options {
    ClipOptions in;
    std::string method;
    std::string paramsFile;
    std::vector<std::string> rotations;
    std::string output;
    std::string gltf = "baked";
    std::string cacheAxes = "model";
  };
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("deform", "Skin a clip frame by frame and write the frames");
  addClipOptions(cmd, o->in);
  cmd->add_option("--method", o->method,
                  "Skinning method (implicit: fields baked first, then corrected from DQS or LBS)")
      ->required()
      ->check(CLI::IsMember({"lbs", "dqs", "deltamush", "implicit"}));
  cmd->add_option("--params", o->paramsFile,
                  "Implicit-skinning parameters JSON (sampling, field, composition, correction)");
  cmd->add_option("--rotate", o->rotations,
                  "Extra local rotation NAME=RX,RY,RZ (degrees, x then y then z), repeatable");
  cmd->add_option("-o,--output", o->output,
                  "OUT.glb or OUT.gltf (glTF 2.0), OUT.pc2 or OUT.mdd (point cache), or a name "
                  "with {frame} (one OBJ per frame)")
      ->required()
      ->check(
          [](const std::string& path) {
            return isKnownOutput(path)
                       ? std::string()
                       : "'" + path + "' is not an output format: use " + kOutputFormats;
          },
          "OUT");
  cmd->add_option("--gltf", o->gltf,
                  "glTF content: baked (the frames as morph targets, no skin) or skinned (the "
                  "skin and joint animation, the correction as corrective morph targets)")
      ->check(CLI::IsMember({"baked", "skinned"}))
      ->default_val("baked");
  cmd->add_option("--cache-axes", o->cacheAxes,
                  "Axes of PC2/MDD positions: model (the file's) or blender (x, -z, y: Blender's "
                  "Mesh Cache defaults fit a glTF import)")
      ->check(CLI::IsMember({"model", "blender"}))
      ->default_val("model");
  return [o]() {
    const Rig rig = loadModel(o->in.model, o->in.anims);
    const AnimationClip* clip = findClipOption(rig, o->in.clip);
    if (clip == nullptr && !rig.clips.empty() && o->rotations.empty()) clip = &rig.clips.front();
    const JointRotations rotations = parseJointRotations(rig, o->rotations);
    const FrameRange range = framesOption(o->in, clip);
    const double fps = o->in.fps;
    const PoseAtFrame poseAt = [&](int frame) {
      Pose pose =
          clip != nullptr ? clipPose(rig, *clip, static_cast<float>(frame / fps)) : restPose(rig);
      applyRotations(rig, rotations, pose);
      return pose;
    };
    // The parameters are read (and refused, naming the key) before any work.
    const ImplicitSkinningParams params = loadParamsOption(o->paramsFile);
    ProgressLine progress;
    std::unique_ptr<Deformer> deformer;
    if (o->method == "implicit") {
      deformer =
          std::make_unique<ImplicitDeformer>(rig, fieldsFor(rig, params, "", progress), params);
    } else {
      deformer = makeBaseDeformer(rig, o->method);
    }
    ExportOptions options;
    options.gltf = o->gltf == "skinned" ? GltfMode::Skinned : GltfMode::Baked;
    options.cacheAxes = parseCacheAxes(o->cacheAxes);
    options.poseAt = poseAt;
    if (clip != nullptr) options.clipName = clip->name;
    std::unique_ptr<FrameSink> sink = makeFrameSink(o->output, rig, options);
    deformSequence(range.frames(), fps, poseAt, *deformer, *sink, progress);
    printWarnings(sink->warnings());
    std::printf("wrote %zu frames of %zu vertices (%s, clip %s) to %s\n", range.frames().size(),
                rig.vertexCount(), o->method.c_str(),
                clip ? clip->name.c_str() : "none (rest pose)", sink->describe().c_str());
    for (const std::string& note : sink->notes())
      std::printf("%s\n", note.c_str());
    return kOk;
  };
}

}  // namespace isoskin::cli
