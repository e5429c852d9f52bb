#include "isoskin/rig/rig.h"

#include <cmath>
#include <limits>

#include "isoskin/base/error.h"

namespace isoskin {

int Rig::findJoint(const std::string& n) const {
  for (size_t j = 0; j < joints.size(); ++j)
    if (joints[j].name == n) return static_cast<int>(j);
  return -1;
}

int Rig::findNode(const std::string& n) const {
  for (size_t i = 0; i < nodes.size(); ++i)
    if (nodes[i].name == n) return static_cast<int>(i);
  return -1;
}

int Rig::findClip(const std::string& nameOrIndex) const {
  for (size_t c = 0; c < clips.size(); ++c)
    if (clips[c].name == nameOrIndex) return static_cast<int>(c);
  if (!nameOrIndex.empty() && nameOrIndex.find_first_not_of("0123456789") == std::string::npos) {
    if (nameOrIndex.size() > 9) return -1;  // past any clip count (and past what stoul reads)
    const unsigned long i = std::stoul(nameOrIndex);
    return i < clips.size() ? static_cast<int>(i) : -1;
  }
  int found = -1;
  for (size_t c = 0; c < clips.size(); ++c) {
    const std::string& full = clips[c].name;
    const size_t bar = full.rfind('|');
    if (bar == std::string::npos || full.compare(bar + 1, std::string::npos, nameOrIndex) != 0)
      continue;
    if (found >= 0) return -1;  // two armatures' actions of that name: only the full one will do
    found = static_cast<int>(c);
  }
  return found;
}

std::string Rig::missingClip(const std::string& nameOrIndex) const {
  if (clips.empty()) return "no clip '" + nameOrIndex + "' (it has no clips)";
  constexpr size_t kListed = 12;
  std::string list;
  for (size_t c = 0; c < clips.size() && c < kListed; ++c)
    list += (c == 0 ? "'" : ", '") + clips[c].name + "'";
  if (clips.size() > kListed) list += " and " + std::to_string(clips.size() - kListed) + " more";
  return "no clip '" + nameOrIndex + "' (clips: " + list + ")";
}

float Rig::boundingDiagonal() const {
  if (restPositions.empty()) return 0.0f;
  glm::vec3 lo(std::numeric_limits<float>::max()), hi(-std::numeric_limits<float>::max());
  for (const glm::vec3& p : restPositions) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  return glm::length(hi - lo);
}

namespace {

bool finite(const glm::vec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

bool finite(const Transform& t) {
  return finite(t.translation) && finite(t.scale) && std::isfinite(t.rotation.w) &&
         std::isfinite(t.rotation.x) && std::isfinite(t.rotation.y) && std::isfinite(t.rotation.z);
}

}  // namespace

void validateRig(const Rig& rig, const std::string& source) {
  const size_t n = rig.vertexCount();
  if (n == 0) throw InputError(source, "the model has no mesh vertices");
  if (rig.triangles.empty()) throw InputError(source, "the model has no triangles");
  if (rig.joints.empty()) throw InputError(source, "the model has no skin (no joints)");
  for (size_t v = 0; v < n; ++v)
    if (!finite(rig.restPositions[v]))
      throw InputError(source, "vertex " + std::to_string(v) + " has a NaN or infinite position");
  for (size_t t = 0; t < rig.triangles.size(); ++t)
    for (int c = 0; c < 3; ++c)
      if (rig.triangles[t][c] >= n)
        throw InputError(source, "triangle " + std::to_string(t) + " indexes a missing vertex");
  for (size_t i = 0; i < rig.nodes.size(); ++i) {
    if (rig.nodes[i].parent >= static_cast<int>(i))
      throw InputError(source, "node '" + rig.nodes[i].name + "' comes before its parent");
    if (!finite(rig.nodes[i].restLocal))
      throw InputError(source, "node '" + rig.nodes[i].name + "' has a NaN or infinite transform");
  }
  for (size_t j = 0; j < rig.joints.size(); ++j) {
    const Joint& joint = rig.joints[j];
    if (joint.parent >= static_cast<int>(j))
      throw InputError(source, "joint '" + joint.name + "' comes before its parent");
    if (joint.node < 0 || joint.node >= static_cast<int>(rig.nodes.size()))
      throw InputError(source, "joint '" + joint.name + "' has no node");
    if (!isFinite(joint.inverseBind))
      throw InputError(source, "joint '" + joint.name + "' has a NaN or infinite bind matrix");
    if (std::abs(glm::determinant(glm::mat3(joint.inverseBind))) < 1e-20f)
      throw InputError(source, "joint '" + joint.name + "' has a singular inverse bind matrix");
  }
  const SparseWeights& w = rig.weights;
  if (w.vertexCount() != n || w.joints.size() != w.weights.size() ||
      w.offsets.back() != w.joints.size())
    throw InputError(source, "the weights do not match the vertices");
  for (size_t v = 0; v < n; ++v) {
    if (w.influenceCount(v) == 0)
      throw InputError(source, "vertex " + std::to_string(v) + " has no skin weight");
    for (uint32_t k = w.offsets[v]; k < w.offsets[v + 1]; ++k) {
      if (w.joints[k] >= rig.joints.size())
        throw InputError(source, "vertex " + std::to_string(v) + " names a missing joint");
      if (!std::isfinite(w.weights[k]))
        throw InputError(source, "vertex " + std::to_string(v) + " has a NaN weight");
    }
  }
  for (const AnimationClip& clip : rig.clips) {
    for (const NodeChannel& ch : clip.channels) {
      if (ch.node < 0 || ch.node >= static_cast<int>(rig.nodes.size()))
        throw InputError(source, "clip '" + clip.name + "' animates a missing node");
      for (const glm::vec3& t : ch.translation.values)
        if (!finite(t)) throw InputError(source, "clip '" + clip.name + "' has NaN keys");
      for (const glm::vec3& s : ch.scale.values)
        if (!finite(s)) throw InputError(source, "clip '" + clip.name + "' has NaN keys");
      for (const glm::quat& q : ch.rotation.values)
        if (!std::isfinite(q.w) || !std::isfinite(q.x) || !std::isfinite(q.y) ||
            !std::isfinite(q.z))
          throw InputError(source, "clip '" + clip.name + "' has NaN keys");
    }
  }
}

}  // namespace isoskin
