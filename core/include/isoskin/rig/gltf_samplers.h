#pragma once
// glTF animation samplers read from the file itself. Assimp 5.2 passes on only the key values
// of a glTF sampler: STEP keys become linear ramps and CUBICSPLINE tangents are read as keys.
// This reads each channel's sampler (times, values, mode, tangents) as glTF 2.0 defines it.

#include <string>
#include <vector>

#include "isoskin/rig/animation.h"
#include "isoskin/rig/rig.h"

namespace isoskin {

/// `clips` are the clips Assimp made from the glTF file `path`, one per glTF animation in the
/// file's order, bound to `rig`'s nodes. Every channel whose node is a glTF node of that name
/// (Assimp names an unnamed node "nodes[i]") gets the file's own tracks: times in seconds,
/// values, interpolation and, for CUBICSPLINE, the in- and out-tangents. The clip's duration
/// becomes its last key time. A channel whose node name is not unique in the file keeps
/// Assimp's keys, with a warning when its samplers are not LINEAR. Throws InputError naming the
/// file for samplers that break the spec (times not increasing, an output of the wrong length,
/// NaN keys).
void applyGltfSamplers(const std::string& path, const Rig& rig, std::vector<AnimationClip>& clips,
                       std::vector<std::string>& warnings);

}  // namespace isoskin
