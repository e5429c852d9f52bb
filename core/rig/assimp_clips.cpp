#include "assimp_clips.h"

#include <algorithm>
#include <cmath>

#include "assimp_scene.h"
#include "isoskin/base/error.h"
#include "isoskin/rig/gltf_samplers.h"

namespace isoskin {
namespace {

bool finiteValue(const glm::vec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

bool finiteValue(const glm::quat& q) {
  return std::isfinite(q.w) && std::isfinite(q.x) && std::isfinite(q.y) && std::isfinite(q.z);
}

/// The clip name, unique within `taken`: the file's name, or "animation_<i>" when it has none.
std::string clipName(const aiAnimation& a, unsigned index, std::vector<std::string>& taken) {
  std::string base = a.mName.length > 0 ? a.mName.C_Str() : "animation_" + std::to_string(index);
  std::string name = base;
  for (int k = 2; std::find(taken.begin(), taken.end(), name) != taken.end(); ++k)
    name = base + "_" + std::to_string(k);
  taken.push_back(name);
  return name;
}

template <class Key, class T, class Convert>
Track<T> convertKeys(const Key* keys, unsigned count, double tps, Convert convert,
                     const std::string& path, const std::string& clip) {
  Track<T> track;
  for (unsigned i = 0; i < count; ++i) {
    const float t = static_cast<float>(keys[i].mTime / tps);
    const T v = convert(keys[i].mValue);
    if (!std::isfinite(t) || !finiteValue(v))
      throw InputError(path, "clip '" + clip + "' has a NaN or infinite key");
    if (!track.times.empty() && t <= track.times.back()) {
      if (t < track.times.back()) continue;  // out of order: Assimp sorts, so this is noise
      track.values.back() = v;               // repeated time: the later key wins
      continue;
    }
    track.times.push_back(t);
    track.values.push_back(v);
  }
  return track;
}

/// True when every key of the channel equals its node's rest transform: such a channel changes
/// nothing and can be dropped without a word.
bool isStaticChannel(const aiScene& scene, const aiNodeAnim& ch) {
  const aiNode* node = findJointNode(scene.mRootNode, ch.mNodeName);
  if (node == nullptr) return false;
  aiVector3D scale, pos;
  aiQuaternion rot;
  node->mTransformation.Decompose(scale, rot, pos);
  const auto near = [](const aiVector3D& a, const aiVector3D& b) {
    return (a - b).Length() <= 1e-5f * std::max(1.0f, b.Length());
  };
  for (unsigned k = 0; k < ch.mNumPositionKeys; ++k)
    if (!near(ch.mPositionKeys[k].mValue, pos)) return false;
  for (unsigned k = 0; k < ch.mNumScalingKeys; ++k)
    if (!near(ch.mScalingKeys[k].mValue, scale)) return false;
  for (unsigned k = 0; k < ch.mNumRotationKeys; ++k) {
    const aiQuaternion& q = ch.mRotationKeys[k].mValue;
    if (std::abs(q.w * rot.w + q.x * rot.x + q.y * rot.y + q.z * rot.z) < 1.0f - 1e-6f)
      return false;
  }
  return true;
}

}  // namespace

std::vector<AnimationClip> convertClips(const aiScene& scene, const Rig& rig,
                                        const std::string& path, ImportReport& report,
                                        size_t& matchedChannels) {
  std::vector<AnimationClip> clips;
  std::vector<std::string> taken;
  for (const AnimationClip& c : rig.clips)
    taken.push_back(c.name);
  matchedChannels = 0;
  for (unsigned a = 0; a < scene.mNumAnimations; ++a) {
    const aiAnimation& anim = *scene.mAnimations[a];
    const double tps = anim.mTicksPerSecond > 0.0 ? anim.mTicksPerSecond : 25.0;
    AnimationClip clip;
    clip.name = clipName(anim, a, taken);
    clip.duration = static_cast<float>(anim.mDuration / tps);
    std::vector<std::string> ignored;
    for (unsigned c = 0; c < anim.mNumChannels; ++c) {
      const aiNodeAnim& na = *anim.mChannels[c];
      const int node = rig.findNode(na.mNodeName.C_Str());
      if (node < 0) {
        ++report.ignoredChannels;
        if (!isStaticChannel(scene, na)) ignored.emplace_back(na.mNodeName.C_Str());
        continue;
      }
      NodeChannel ch;
      ch.node = node;
      ch.translation = convertKeys<aiVectorKey, glm::vec3>(
          na.mPositionKeys, na.mNumPositionKeys, tps,
          [](const aiVector3D& v) { return glm::vec3(v.x, v.y, v.z); }, path, clip.name);
      ch.scale = convertKeys<aiVectorKey, glm::vec3>(
          na.mScalingKeys, na.mNumScalingKeys, tps,
          [](const aiVector3D& v) { return glm::vec3(v.x, v.y, v.z); }, path, clip.name);
      ch.rotation = convertKeys<aiQuatKey, glm::quat>(
          na.mRotationKeys, na.mNumRotationKeys, tps,
          [](const aiQuaternion& q) { return glm::normalize(glm::quat(q.w, q.x, q.y, q.z)); }, path,
          clip.name);
      for (const auto* tr : {&ch.translation.times, &ch.rotation.times, &ch.scale.times})
        if (!tr->empty()) clip.duration = std::max(clip.duration, tr->back());
      clip.channels.push_back(std::move(ch));
    }
    matchedChannels += clip.channels.size();
    if (!ignored.empty()) {
      std::string names;
      for (size_t i = 0; i < ignored.size() && i < 4; ++i)
        names += (i ? ", " : "") + ignored[i];
      if (ignored.size() > 4) names += ", ...";
      report.warnings.push_back(
          "clip '" + clip.name + "': " + std::to_string(ignored.size()) +
          " channel(s) move nodes that are not in the skin's hierarchy and are ignored (" + names +
          ")");
    }
    clips.push_back(std::move(clip));
  }
  if (isGltf(path)) applyGltfSamplers(path, rig, clips, report.warnings);  // modes, tangents
  return clips;
}

}  // namespace isoskin
