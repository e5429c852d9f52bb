#pragma once
// The skinned half of the glTF export (gltf_writer.h): the skeleton, skin and joint animation,
// and the corrective morph targets in bind space. Private to io/.

#include <cstddef>
#include <vector>

#include <glm/glm.hpp>
#include <nlohmann/json.hpp>

#include "gltf_builder.h"
#include "isoskin/rig/pose.h"
#include "isoskin/rig/rig.h"

namespace isoskin {

/// Corrective deltas of one frame: d = A^-1 (p - M b) per vertex (gltf_writer.h), and the
/// normal deltas that turn the skinned rest normal into the frame's.
class SkinCorrector {
 public:
  explicit SkinCorrector(const Rig& rig);
  /// `positions` and `normals` (unit) are the frame's, `restNormals` the mesh's; `pose` is the
  /// frame's pose. Fills the deltas, and raises `maxError` (|M (b + d) - p| with d in float)
  /// and `nearSingular` (vertices whose A is near singular).
  void frame(const Pose& pose, const std::vector<glm::vec3>& positions,
             const std::vector<glm::vec3>& normals, const std::vector<glm::vec3>& restNormals,
             std::vector<glm::vec3>& dp, std::vector<glm::vec3>& dn, double& maxError,
             size_t& nearSingular) const;

 private:
  const Rig& rig_;
  float zero_;  // deltas shorter than this (model units) are written as 0
};

/// Adds JOINTS_n / WEIGHTS_n (sets of 4, every influence, weights summing to 1) of the
/// vertices of `mesh` to `attributes`.
void addSkinAttributes(GltfBuilder& gltf, const Rig& rig, const SourceMesh& mesh,
                       nlohmann::json& attributes);

/// Adds the rig's nodes (rest TRS, children), the skin and the mesh node at the root (with
/// `mesh`, and the skin), and a LINEAR sampler and channel for each node transform component
/// that moves over `poses` (one per frame; keyed at `times`, seconds). Returns the mesh
/// node's index.
size_t addSkeleton(GltfBuilder& gltf, const Rig& rig, const std::vector<Pose>& poses,
                   const std::vector<float>& times, nlohmann::json& samplers,
                   nlohmann::json& channels);

}  // namespace isoskin
