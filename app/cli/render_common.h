#pragma once
// What `render` and `plot` share: the model/pose options, the rendering backend, the output
// and the reference comparison that makes them a regression harness.

#include <memory>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "isoskin/rig/pose.h"
#include "isoskin/rig/rig.h"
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
};
PosedRig loadPosedRig(const PoseOptions& o);

/// Resolves --rendering-backend before anything is loaded (throws InputError).
ui::RenderBackend resolveBackend(const ImageOptions& o);

/// After OUT.png is written: with --reference, compares, writes OUT.diff.png and returns 1
/// when the images differ beyond the threshold (or in size, or the reference is missing).
int checkAgainstReference(const ImageOptions& o);

}  // namespace isoskin::cli
