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

/// The support box of samples `points` (model rest frame) in the frame `restFrame` (bone-local
/// to model): their bounding box grown by `radius` on every side. Fills info.restFrame,
/// radius, boxMin, boxMax and voxelSize = longest side / `resolution`.
void layoutField(const std::vector<glm::dvec3>& points, const glm::dmat4& restFrame, double radius,
                 int resolution, BoneFieldInfo& info);

/// Bakes f = t_r(hrbf) with r = info.radius and grad f at the voxel centres of info's box into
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
