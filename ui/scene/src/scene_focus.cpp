#include "isoskin/ui/scene_focus.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <glm/gtc/quaternion.hpp>

#include "isoskin/base/error.h"

namespace isoskin::ui {

std::vector<bool> skinAroundJoint(const Rig& rig, const std::vector<glm::vec3>& positions,
                                  int joint, const glm::vec3& at,
                                  const std::vector<glm::vec3>& jointPositions) {
  const size_t j = static_cast<size_t>(joint);
  std::vector<bool> near(rig.joints.size(), false);
  near[j] = true;
  const int parent = rig.joints[j].parent;
  if (parent >= 0) near[static_cast<size_t>(parent)] = true;
  float radius = 0.0f;
  if (parent >= 0) radius = glm::distance(at, jointPositions[static_cast<size_t>(parent)]);
  for (size_t c = 0; c < rig.joints.size(); ++c)
    if (rig.joints[c].parent == joint) {
      near[c] = true;
      if (parent < 0) radius = std::max(radius, glm::distance(at, jointPositions[c]));
    }
  std::vector<bool> keep(positions.size(), false);
  const SparseWeights& w = rig.weights;
  for (size_t v = 0; v < positions.size() && v < w.vertexCount(); ++v) {
    float share = 0.0f;
    for (uint32_t k = w.offsets[v]; k < w.offsets[v + 1]; ++k)
      if (near[w.joints[k]]) share += w.weights[k];
    keep[v] = share >= 0.25f && glm::distance(positions[v], at) <= radius;
  }
  return keep;
}

SceneInput cropScene(const SceneInput& in, const std::vector<bool>& keep, const std::string& what) {
  SceneInput out;
  const size_t n = in.meshes.empty() ? 0 : in.meshes.front().positions.size();
  std::vector<int64_t> index(n, -1);
  std::vector<uint32_t> used;
  for (const glm::uvec3& t : in.triangles) {
    if (t.x >= n || t.y >= n || t.z >= n || t.x >= keep.size() || t.y >= keep.size() ||
        t.z >= keep.size() || !keep[t.x] || !keep[t.y] || !keep[t.z])
      continue;
    glm::uvec3 r;
    for (int k = 0; k < 3; ++k) {
      if (index[t[k]] < 0) {
        index[t[k]] = static_cast<int64_t>(used.size());
        used.push_back(t[k]);
      }
      r[k] = static_cast<uint32_t>(index[t[k]]);
    }
    out.triangles.push_back(r);
  }
  if (out.triangles.empty()) throw InputError(what, "no triangle of the skin is in the region");
  for (const MeshInstance& m : in.meshes) {
    MeshInstance c{m.label, {}};
    for (const uint32_t v : used)
      c.positions.push_back(m.positions[v]);
    out.meshes.push_back(std::move(c));
  }
  for (const uint32_t v : used) {
    if (v < in.correctionMagnitude.size())
      out.correctionMagnitude.push_back(in.correctionMagnitude[v]);
    if (v < in.stopReasons.size()) out.stopReasons.push_back(in.stopReasons[v]);
  }
  if (out.correctionMagnitude.size() != used.size()) out.correctionMagnitude.clear();
  if (out.stopReasons.size() != used.size()) out.stopReasons.clear();
  glm::vec3 lo(std::numeric_limits<float>::max()), hi(-std::numeric_limits<float>::max());
  for (const glm::vec3& p : out.meshes.front().positions) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  const SkeletonInput& s = in.skeleton;
  std::vector<int> joint(s.positions.size(), -1);
  for (size_t j = 0; j < s.positions.size(); ++j) {
    const glm::vec3& p = s.positions[j];
    if (glm::any(glm::lessThan(p, lo)) || glm::any(glm::greaterThan(p, hi))) continue;
    joint[j] = static_cast<int>(out.skeleton.positions.size());
    out.skeleton.positions.push_back(p);
    out.skeleton.names.push_back(j < s.names.size() ? s.names[j] : std::string());
  }
  for (size_t j = 0; j < s.positions.size(); ++j)
    if (joint[j] >= 0) {
      const int p = j < s.parents.size() ? s.parents[j] : -1;
      out.skeleton.parents.push_back(
          p >= 0 && static_cast<size_t>(p) < joint.size() ? joint[static_cast<size_t>(p)] : -1);
    }
  out.bones = in.bones;
  out.correctedMesh = in.correctedMesh;
  out.correctionRange = in.correctionRange;
  out.selectedBone = in.selectedBone;
  out.highlightedVertex = in.highlightedVertex >= 0 && static_cast<size_t>(in.highlightedVertex) < n
                              ? static_cast<int>(index[static_cast<size_t>(in.highlightedVertex)])
                              : -1;
  out.isoOpacity = in.isoOpacity;
  out.meshOpacity = in.meshOpacity;
  out.viewDirection = in.viewDirection;
  out.viewUp = in.viewUp;
  return out;
}

void turnView(SceneInput& in, double azimuth, double elevation) {
  glm::dvec3 d =
      glm::length(in.viewDirection) > 0.0f ? glm::dvec3(in.viewDirection) : glm::dvec3(0, 0, -1);
  glm::dvec3 u = glm::length(in.viewUp) > 0.0f ? glm::dvec3(in.viewUp) : glm::dvec3(0, 1, 0);
  d = glm::normalize(d);
  u = glm::normalize(u - glm::dot(u, d) * d);
  // The camera moving right about the up axis turns the direction it looks along to the left.
  d = glm::angleAxis(glm::radians(azimuth), u) * d;
  // Raised toward the up vector, it looks down: turn about the camera's right axis.
  const glm::dvec3 right = glm::cross(d, u);
  const glm::dquat tilt = glm::angleAxis(glm::radians(-elevation), right);
  in.viewDirection = glm::vec3(tilt * d);
  in.viewUp = glm::vec3(tilt * u);
}

}  // namespace isoskin::ui
