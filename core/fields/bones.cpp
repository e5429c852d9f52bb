#include "isoskin/fields/bones.h"

#include <algorithm>

#include "isoskin/rig/pose.h"

namespace isoskin {

std::vector<int> dominantJoints(const Rig& rig) {
  std::vector<int> dominant(rig.welding.weldedCount, -1);
  std::vector<float> best(rig.welding.weldedCount, -1.0f);
  const SparseWeights& w = rig.weights;
  for (size_t v = 0; v < rig.vertexCount(); ++v) {
    const uint32_t id = rig.welding.toWelded[v];
    for (uint32_t k = w.offsets[v]; k < w.offsets[v + 1]; ++k) {
      const int joint = static_cast<int>(w.joints[k]);
      if (w.weights[k] > best[id] || (w.weights[k] == best[id] && joint < dominant[id])) {
        best[id] = w.weights[k];
        dominant[id] = joint;
      }
    }
  }
  return dominant;
}

float boneParameter(const Bone& bone, const glm::vec3& p) {
  const glm::vec3 axis = bone.end - bone.start;
  const float len2 = glm::dot(axis, axis);
  return len2 > 0.0f ? glm::dot(p - bone.start, axis) / len2 : 0.0f;
}

glm::dmat4 boneRestFrame(const Bone& bone) {
  glm::dvec3 z = glm::dvec3(bone.end) - glm::dvec3(bone.start);
  z = glm::length(z) > 0.0 ? glm::normalize(z) : glm::dvec3(0, 0, 1);
  // Complete with the world axis least aligned with z, so the frame is well conditioned.
  const glm::dvec3 a = glm::abs(z);
  const glm::dvec3 helper = a.x <= a.y && a.x <= a.z ? glm::dvec3(1, 0, 0)
                            : a.y <= a.z             ? glm::dvec3(0, 1, 0)
                                                     : glm::dvec3(0, 0, 1);
  const glm::dvec3 x = glm::normalize(glm::cross(helper, z));
  const glm::dvec3 y = glm::cross(z, x);
  return glm::dmat4(glm::dvec4(x, 0.0), glm::dvec4(y, 0.0), glm::dvec4(z, 0.0),
                    glm::dvec4(glm::dvec3(bone.start), 1.0));
}

std::vector<Bone> computeBones(const Rig& rig) {
  const size_t n = rig.joints.size();
  const std::vector<int> dominant = dominantJoints(rig);
  std::vector<size_t> carried(n, 0);
  std::vector<glm::vec3> welded(rig.welding.weldedCount);
  for (size_t v = 0; v < rig.vertexCount(); ++v)
    welded[rig.welding.toWelded[v]] = rig.restPositions[v];
  for (int j : dominant)
    if (j >= 0) ++carried[static_cast<size_t>(j)];
  std::vector<size_t> subtree = carried;  // joints are parents first: accumulate backwards
  for (size_t j = n; j-- > 0;)
    if (rig.joints[j].parent >= 0) subtree[static_cast<size_t>(rig.joints[j].parent)] += subtree[j];

  const std::vector<glm::mat4> bind = bindTransforms(rig);
  const float diagonal = rig.boundingDiagonal();
  std::vector<Bone> bones;
  for (size_t j = 0; j < n; ++j) {
    if (carried[j] == 0) continue;
    Bone bone;
    bone.joint = static_cast<int>(j);
    bone.vertices = carried[j];
    bone.start = glm::vec3(bind[j][3]);
    int child = -1;
    for (size_t c = j + 1; c < n; ++c)
      if (rig.joints[c].parent == static_cast<int>(j) &&
          (child < 0 || subtree[c] > subtree[static_cast<size_t>(child)]))
        child = static_cast<int>(c);
    const glm::vec3 childPos =
        child >= 0 ? glm::vec3(bind[static_cast<size_t>(child)][3]) : bone.start;
    if (child >= 0 && glm::distance(childPos, bone.start) > 1e-6f * diagonal) {
      bone.end = childPos;
      bone.child = child;
    } else {
      // A leaf: it ends where its vertices end along the parent-to-joint direction.
      const int parent = rig.joints[j].parent;
      glm::vec3 dir = parent >= 0 ? bone.start - glm::vec3(bind[static_cast<size_t>(parent)][3])
                                  : glm::vec3(bind[j][2]);
      if (glm::length(dir) <= 0.0f) dir = glm::vec3(0, 0, 1);
      dir = glm::normalize(dir);
      float reach = 0.0f;
      for (size_t id = 0; id < welded.size(); ++id)
        if (dominant[id] == static_cast<int>(j))
          reach = std::max(reach, glm::dot(welded[id] - bone.start, dir));
      bone.end = bone.start + std::max(reach, 1e-3f * diagonal) * dir;
    }
    bones.push_back(bone);
  }
  return bones;
}

}  // namespace isoskin
