#pragma once
// Import to fields in one call (DESIGN.md "Samples", "HRBF fit", "Baking"): selectSamples with
// params.sampling, then fit and bake every bone's field with params.field. This is what the
// implicit deformer, the CLI and the GUI need from a rig.

#include <string>
#include <vector>

#include "isoskin/base/params.h"
#include "isoskin/base/progress.h"
#include "isoskin/fields/bone_field.h"
#include "isoskin/rig/rig.h"

namespace isoskin {

/// The baked fields of `rig` (rest frame) for `params`. Sampling warnings go to `warnings` when
/// given. Throws Cancelled when `progress` asks to stop.
BakedFields fitAndBakeFields(const Rig& rig, const ImplicitSkinningParams& params,
                             Progress& progress = noProgress(),
                             std::vector<std::string>* warnings = nullptr);

}  // namespace isoskin
