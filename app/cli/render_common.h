#pragma once
// What `render` and `plot` share: the model/pose options, the rendering backend, the output
// and the reference comparison that makes them a regression harness.

#include <memory>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "isoskin/rig/pose.h"
#include "isoskin/rig/rig.h"
#include "isoskin/skinning/deformer.h"
#include "isoskin/ui/render_backend.h"

namespace isoskin::cli {

struct PoseOptions {
  std::string model;
  std::vector<std::string> anims;
  std::string clip;
  std::string frame;  // "N" or "last"; empty: rest pose unless --clip is given (then frame 0)
  double fps = 30.0;
  std::vector<std::string> rotations;
};

struct ImageOptions {
  std::string size = "800x600";
  std::string output;
  std::string reference;
  double threshold = 0.002;
  int tolerance = 10;
  std::string backend = "auto";
};

void addPoseOptions(CLI::App* cmd, PoseOptions& o);
void addImageOptions(CLI::App* cmd, ImageOptions& o);

/// The rig and its pose (clip at frame / fps, then the rotations). `description` says which.
struct PosedRig {
  Rig rig;
  Pose pose;
  std::string description;
  int clip = -1;   // Rig::clips index, or -1 for the rest pose
  int frame = -1;  // the clip's frame, or -1
  double fps = 30.0;
  JointRotations rotations;
};
PosedRig loadPosedRig(const PoseOptions& o);

/// `posed`'s pose through `deformer`: frame `frame` of its clip (with the rotations on every
/// frame), so a deformer with history (implicit tracking) follows the clip up to it; or the
/// lone pose when there is no clip.
void deformPosed(Deformer& deformer, const PosedRig& posed, std::vector<glm::vec3>& out);

/// Resolves --rendering-backend before anything is loaded (throws InputError).
ui::RenderBackend resolveBackend(const ImageOptions& o);

/// After OUT.png is written: with --reference, compares, writes OUT.diff.png and returns 1
/// when the images differ beyond the threshold (or in size, or the reference is missing).
int checkAgainstReference(const ImageOptions& o);

}  // namespace isoskin::cli
