#pragma once
// Poses: local joint transforms, from a clip at a time, from the rest pose, or from explicit
// rotations; and the global and skinning matrices they give.

#include <string>
#include <utility>
#include <vector>

#include "isoskin/rig/rig.h"

namespace isoskin {

/// One local transform per node (Rig::nodes order), relative to the parent node.
struct Pose {
  std::vector<Transform> local;
};

/// The nodes' rest transforms (which may differ from the bind pose; see bindPose).
Pose restPose(const Rig& rig);

/// The clip sampled at `seconds`; nodes without a channel keep their rest transform.
Pose clipPose(const Rig& rig, const AnimationClip& clip, float seconds);

/// (joint index into Rig::joints, extra rotation in the joint's local frame, applied after
/// its own rotation).
using JointRotations = std::vector<std::pair<int, glm::quat>>;

/// Turns the given joints of `pose`: local rotation becomes rotation * extra.
void applyRotations(const Rig& rig, const JointRotations& rotations, Pose& pose);

/// Parses rotations given as "NAME=RX,RY,RZ": degrees about the joint's local x, then y, then
/// z axes. Throws InputError naming the text when the joint is unknown or a number is invalid.
JointRotations parseJointRotations(const Rig& rig, const std::vector<std::string>& specs);

/// Model-frame joint matrices, one per joint: the product of the local transforms of the
/// joint's node and all its ancestors.
std::vector<glm::mat4> globalTransforms(const Rig& rig, const Pose& pose);

/// Skinning matrices S_j = G_j * inverseBind_j (model frame -> posed model frame).
std::vector<glm::mat4> skinningMatrices(const Rig& rig, const Pose& pose);

/// Bind-time joint matrices from the inverse bind matrices: B_j = inverse(inverseBind_j).
std::vector<glm::mat4> bindTransforms(const Rig& rig);

}  // namespace isoskin
