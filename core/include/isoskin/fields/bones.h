#pragma once
// Bones: the segment from a joint to its child, in the model frame at bind time (DESIGN.md
// "Rig"). They give each joint's field its axis, its culling slab and its support.

#include <vector>

#include <glm/glm.hpp>

#include "isoskin/rig/rig.h"

namespace isoskin {

struct Bone {
  int joint = -1;       // Rig::joints index
  int child = -1;       // the child joint the bone ends at, or -1 (a leaf: ends at its vertices)
  glm::vec3 start{};    // the joint's bind position (model frame)
  glm::vec3 end{};      // the bone's end (model frame)
  size_t vertices = 0;  // welded vertices whose dominant weight is this joint
};

/// One bone per joint that carries a vertex (by dominant weight, welded): it ends at the child
/// whose subtree carries the most vertices; a joint without such a child ends where its
/// vertices end along the parent-to-joint direction (or along its own bind z axis for a root).
std::vector<Bone> computeBones(const Rig& rig);

/// The bone's rest frame, bone-local to model rest frame (rigid): origin at the start, z along
/// the bone, x and y a fixed right-handed completion.
glm::dmat4 boneRestFrame(const Bone& bone);

/// The joint of largest weight for each welded vertex (ties: the lower joint index).
std::vector<int> dominantJoints(const Rig& rig);

/// Culling parameter t = (p - b0).(b1 - b0) / |b1 - b0|^2 of a point against a bone (0 at the
/// joint, 1 at the end). The seed's rule keeps a vertex of the bone when h < t < 1 - h.
float boneParameter(const Bone& bone, const glm::vec3& p);

}  // namespace isoskin
