#include "render_common.h"

#include <cmath>
#include <cstdio>
#include <fstream>

#include "cli_inputs.h"
#include "commands.h"
#include "isoskin/base/error.h"
#include "isoskin/io/frame_range.h"
#include "isoskin/rig/rig_import.h"
#include "isoskin/ui/offscreen.h"

namespace isoskin::cli {

void addPoseOptions(CLI::App* cmd, PoseOptions& o) {
  cmd->add_option("MODEL", o.model, "Model file (.gltf, .glb, .fbx, .dae) or 'default'")
      ->required();
  cmd->add_option("--anim", o.anims, "File whose clips bind to the model's joints by name");
  cmd->add_option("--clip", o.clip, "Clip name or index (default: the first, with --frame)");
  cmd->add_option("--frame", o.frame, "Frame N of the clip, or 'last' (default: the rest pose)");
  cmd->add_option("--fps", o.fps, "Frames per second: frame f is at f / fps seconds")
      ->check(CLI::Range(1.0, 1000.0))
      ->default_val(30.0);
  cmd->add_option("--rotate", o.rotations,
                  "Extra local rotation NAME=RX,RY,RZ (degrees, x then y then z), repeatable");
}

void addImageOptions(CLI::App* cmd, ImageOptions& o) {
  cmd->add_option("--size", o.size, "Image size WIDTHxHEIGHT")->default_val("800x600");
  cmd->add_option("-o,--output", o.output, "OUT.png")->required();
  cmd->add_option("--reference", o.reference,
                  "BASE.png to compare with: exit 1 when they differ beyond --threshold, and "
                  "write OUT.diff.png beside OUT.png");
  cmd->add_option("--threshold", o.threshold,
                  "Largest fraction of pixels allowed to differ (a pixel differs when a channel "
                  "changes by more than --tolerance levels of 255)")
      ->check(CLI::Range(0.0, 1.0))
      ->default_val(0.002);
  cmd->add_option("--tolerance", o.tolerance,
                  "Channel difference (0..255) that makes a pixel differ")
      ->check(CLI::Range(0, 255))
      ->default_val(10);
  cmd->add_option("--rendering-backend", o.backend,
                  "OpenGL context: auto, x (needs a display; Xvfb will do), osmesa or egl (when "
                  "this VTK build has them)")
      ->check(CLI::IsMember({"auto", "x", "osmesa", "egl"}))
      ->default_val("auto");
}

PosedRig loadPosedRig(const PoseOptions& o) {
  PosedRig out;
  out.rig = loadModel(o.model, o.anims);
  const Rig& rig = out.rig;
  const AnimationClip* clip = findClipOption(rig, o.clip);
  if (clip == nullptr && !o.frame.empty()) {
    if (rig.clips.empty()) throw InputError("--frame", "the model has no clip");
    clip = &rig.clips.front();
  }
  if (clip != nullptr) {
    const int last = static_cast<int>(std::lround(clip->duration * o.fps));
    const int frame = o.frame.empty() ? 0 : parseFrame(o.frame, last);
    out.pose = clipPose(rig, *clip, static_cast<float>(frame / o.fps));
    out.description = "clip " + clip->name + " frame " + std::to_string(frame);
    out.clip = static_cast<int>(clip - rig.clips.data());
    out.frame = frame;
    out.fps = o.fps;
  } else {
    out.pose = restPose(rig);
    out.description = "rest pose";
  }
  out.rotations = parseJointRotations(rig, o.rotations);
  applyRotations(rig, out.rotations, out.pose);
  if (!o.rotations.empty()) out.description += " + rotations";
  return out;
}

void deformPosed(Deformer& deformer, const PosedRig& posed, std::vector<glm::vec3>& out) {
  if (posed.clip < 0) {
    deformer.deform(posed.pose, out);
    return;
  }
  const AnimationClip& clip = posed.rig.clips[static_cast<size_t>(posed.clip)];
  deformer.deformFrame(
      posed.frame,
      [&](int f) {
        Pose pose = clipPose(posed.rig, clip, static_cast<float>(f / posed.fps));
        applyRotations(posed.rig, posed.rotations, pose);
        return pose;
      },
      out);
}

ui::RenderBackend resolveBackend(const ImageOptions& o) {
  ui::RenderBackend requested = ui::RenderBackend::Auto;
  ui::parseRenderBackend(o.backend, requested);
  return ui::checkRenderBackend(requested);
}

int checkAgainstReference(const ImageOptions& o) {
  if (o.reference.empty()) return kOk;
  if (!std::ifstream(o.reference).good()) {
    std::fprintf(stderr,
                 "error: %s: no such reference image (the actual image is %s; copy it there "
                 "to accept it)\n",
                 o.reference.c_str(), o.output.c_str());
    return kInputError;
  }
  const std::string diff = ui::diffPathFor(o.output);
  const ui::ImageComparison c = ui::compareImages(o.output, o.reference, diff, o.tolerance);
  if (!c.sameSize) {
    std::fprintf(stderr, "error: %s is %dx%d but the reference %s is %dx%d\n", o.output.c_str(),
                 c.width, c.height, o.reference.c_str(), c.refWidth, c.refHeight);
    return kInputError;
  }
  const bool ok = c.differingFraction <= o.threshold;
  std::printf(
      "compared with %s: %.4f%% of pixels differ by more than %d (threshold %.4f%%), "
      "largest channel difference %d: %s (difference image %s)\n",
      o.reference.c_str(), 100.0 * c.differingFraction, o.tolerance, 100.0 * o.threshold,
      c.maxDifference, ok ? "same" : "DIFFERENT", diff.c_str());
  if (!ok)
    std::fprintf(stderr, "error: %s differs from the reference %s beyond the threshold\n",
                 o.output.c_str(), o.reference.c_str());
  return ok ? kOk : kInputError;
}

}  // namespace isoskin::cli
