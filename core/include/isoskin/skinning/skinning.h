#pragma once
// Base skinning: linear blend skinning (LBS) and dual-quaternion skinning (DQS).
// Positions in and out are in the model frame (see rig.h); one skinning matrix per joint.

#include <vector>

#include <glm/glm.hpp>

#include "isoskin/rig/rig.h"

namespace isoskin {

/// LBS: v'_i = sum_j w_ij S_j v_i. `out` is resized to the rig's vertex count.
void skinLbs(const Rig& rig, const std::vector<glm::mat4>& skinning, std::vector<glm::vec3>& out);

/// DQS (Kavan et al. 2008, "Geometric skinning with approximate dual quaternion blending").
/// Each S_j is split by polar decomposition (Higham's iteration) into a rigid part, blended as unit
/// dual quaternions with the hemisphere sign fix (each flipped to the side of the vertex's first
/// influence), and a scale/shear part blended linearly and applied first (the paper's
/// two-phase scheme). For rigid S_j this is plain DQS.
void skinDqs(const Rig& rig, const std::vector<glm::mat4>& skinning, std::vector<glm::vec3>& out);

}  // namespace isoskin
