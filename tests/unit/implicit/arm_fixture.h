#pragma once
// The default arm (radius 1, length 10, elbow at z = 5), its fields baked once with the default
// parameters, its quality rest state and its `fold` clip: shared by the implicit tests.

#include "isoskin/fields/fit_and_bake.h"
#include "isoskin/quality/quality_metrics.h"
#include "isoskin/rig/default_rig.h"
#include "isoskin/rig/pose.h"

namespace isoskin::test {

struct Arm {
  Rig rig = makeArmRig();
  BakedFields fields = fitAndBakeFields(rig, ImplicitSkinningParams{});
  QualityRest rest = makeQualityRest(rig);
};

inline const Arm& arm() {
  static const Arm a;
  return a;
}

/// The arm's `fold` clip (elbow 0 to 165 degrees about x in 2 s) at `fps` frames a second.
inline Pose foldPose(int frame, double fps) {
  const Rig& rig = arm().rig;
  return clipPose(rig, rig.clips[static_cast<size_t>(rig.findClip("fold"))],
                  static_cast<float>(frame / fps));
}

/// The fold at 33 frames a second: 2.5 degrees a frame, frame 6 k at 15 k degrees.
constexpr double kFoldFps = 33.0;
inline Pose foldAt(int frame) {
  return foldPose(frame, kFoldFps);
}

/// The default parameters in correction.mode = tracking (the default mode, said explicitly).
inline ImplicitSkinningParams trackingParams() {
  ImplicitSkinningParams p;
  p.correction.mode = CorrectionMode::Tracking;
  return p;
}

/// The default parameters in correction.mode = stateless (Vaillant et al. 2013).
inline ImplicitSkinningParams statelessParams() {
  ImplicitSkinningParams p;
  p.correction.mode = CorrectionMode::Stateless;
  return p;
}

}  // namespace isoskin::test
