#pragma once
// Base skinning: linear blend skinning (LBS) and dual-quaternion skinning (DQS).
// Positions in and out are in the model frame (see rig.h); one skinning matrix per joint.

#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include "isoskin/rig/rig.h"

namespace isoskin {

/// LBS: v'_i = sum_j w_ij S_j v_i. `out` is resized to the rig's vertex count.
void skinLbs(const Rig& rig, const std::vector<glm::mat4>& skinning, std::vector<glm::vec3>& out);

/// One vertex's blended DQS transform: posed = rotation * (scaleShear * x) + translation, x in
/// the model rest frame (scaleShear is the identity for rigid skinning matrices).
struct BlendedTransform {
  glm::quat rotation{1.0f, 0.0f, 0.0f, 0.0f};
  glm::vec3 translation{0.0f};
  glm::mat3 scaleShear{1.0f};
  bool rigid = true;

  glm::vec3 apply(const glm::vec3& x) const {
    return rotation * (rigid ? x : scaleShear * x) + translation;
  }
  /// The rest-frame point that apply() takes to `y`.
  glm::vec3 applyInverse(const glm::vec3& y) const;
};

/// The DQS transform of every vertex (the blend skinDqs applies to the rest positions).
void dqsTransforms(const Rig& rig, const std::vector<glm::mat4>& skinning,
                   std::vector<BlendedTransform>& out);

/// DQS (Kavan et al. 2008, "Geometric skinning with approximate dual quaternion blending").
/// Each S_j is split by polar decomposition (Higham's iteration) into a rigid part, blended as unit
/// dual quaternions with the hemisphere sign fix (each flipped to the side of the vertex's first
/// influence), and a scale/shear part blended linearly and applied first (the paper's
/// two-phase scheme). For rigid S_j this is plain DQS.
void skinDqs(const Rig& rig, const std::vector<glm::mat4>& skinning, std::vector<glm::vec3>& out);

}  // namespace isoskin
