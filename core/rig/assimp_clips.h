#pragma once
// Private to the importer (rig_import.cpp): the animations of an Assimp scene as the rig's
// clips. A clip source that reads a file's animations itself (not through Assimp) gives the
// same: clips bound to rig.nodes by name, with the same report entries.

#include <string>
#include <vector>

#include <assimp/scene.h>

#include "isoskin/rig/rig.h"
#include "isoskin/rig/rig_import.h"

namespace isoskin {

/// Every animation of `scene` as a clip of `rig`: times in seconds (ticks / ticks per second,
/// 25 when the file gives none), rotations normalised, a channel bound to the node of
/// rig.nodes with its name. Clip names are the file's, made unique against rig.clips and each
/// other ("animation_<i>" when unnamed). Channels naming no node of the rig are counted in
/// report.ignoredChannels, and named in a warning unless they only repeat the rest pose;
/// `matchedChannels` is the number bound. Throws InputError (naming `path`) on a NaN or
/// infinite key.
std::vector<AnimationClip> convertClips(const aiScene& scene, const Rig& rig,
                                        const std::string& path, ImportReport& report,
                                        size_t& matchedChannels);

}  // namespace isoskin
