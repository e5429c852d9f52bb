#pragma once
// Fit and bake (DESIGN.md "HRBF fit", "Compact support", "Baking"): each bone's samples become an
// HRBF d, then f = t_r(d) and grad f are sampled on OpenVDB grids over the bone's support box.

#include <functional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "isoskin/base/params.h"
#include "isoskin/base/progress.h"
#include "isoskin/fields/bone_field.h"
#include "isoskin/fields/bone_samples.h"
#include "isoskin/fields/hrbf.h"
#include "isoskin/rig/rig.h"

namespace isoskin {

/// The bound and support box of samples `points` (model rest frame) in the frame `restFrame`
/// (bone-local to model): info.bound is boundOfSamples with margin `boundMargin` x `radius`,
/// and the support box the bound's box and capsule grown by `radius` (where t_r reaches 0).
/// Fills info.restFrame, radius, bound, boxMin, boxMax and voxelSize = longest side /
/// `resolution`.
void layoutField(const std::vector<glm::dvec3>& points, const glm::dmat4& restFrame, double radius,
                 int resolution, BoneFieldInfo& info, double boundMargin = 0.25);

/// Bakes f = t_r(d) with d the HRBF clipped to info.bound (boundedDistance, blend 0.1 r) and
/// r = info.radius and grad f at the voxel centres of info's box into
/// a value and a gradient grid. Constant regions (f = 0 outside, f = 1 deep inside) are stored
/// as background or as tiles. Parallel over x slabs: `slabDone`, if given, is called after each
/// (from any thread) and returns true to stop, and then an empty field is returned. Fills
/// info.activeVoxels, activeTiles, memoryBytes, bakeSeconds.
BoneField bakeField(const Hrbf& hrbf, BoneFieldInfo info,
                    const std::function<bool()>& slabDone = {});

/// Fits and bakes every bone of `samples` (from selectSamples on `rig`), bones in parallel.
/// Reports progress, and throws Cancelled when `progress` asks to stop.
BakedFields bakeFields(const Rig& rig, const std::vector<BoneSamples>& samples,
                       const ImplicitSkinningParams& params, Progress& progress);

}  // namespace isoskin
