#pragma once
// Import of rigged, skinned, animated models through Assimp: glTF 2.0 (.gltf/.glb), FBX and
// COLLADA (.dae). See rig.h for frames and units.

#include <string>
#include <vector>

#include "isoskin/rig/rig.h"

namespace isoskin {

/// What the importer repaired or noticed, for the user to read.
struct ImportReport {
  std::vector<std::string> warnings;
  size_t renormalisedVertices = 0;
  float lowestWeightSum = 1.0f;
  size_t maxInfluences = 0;
  size_t verticesOverFourInfluences = 0;
  size_t jointsWithoutVertices = 0;
  size_t skippedMeshes = 0;    // meshes without skin
  size_t ignoredChannels = 0;  // animation channels that name no joint
};

/// Reads a skinned model. Several skinned meshes are merged into one (Rig::meshes maps back),
/// every influence is kept, weights are renormalised, seam duplicates are welded for topology.
/// Throws InputError naming the file for: a missing, empty, unreadable or truncated file, no
/// mesh, no skin, NaN or infinite data, joints that do not resolve, a vertex with no weight.
Rig importRig(const std::string& path, ImportReport& report);

/// Reads the clips of `path` (which may hold only a skeleton and animations) and binds them to
/// the joints of `rig` by name; channels for other nodes are ignored and counted. Returns the
/// clips; throws InputError when the file has no animation or no channel matches a joint.
std::vector<AnimationClip> importClips(const std::string& path, const Rig& rig,
                                       ImportReport& report);

/// The rig that the CLI and the GUI open: "default" is the built-in arm (makeArmRig), any
/// other name a model file; the clips of each of `animFiles` are appended (importClips).
Rig loadRig(const std::string& model, const std::vector<std::string>& animFiles,
            ImportReport& report);

}  // namespace isoskin
