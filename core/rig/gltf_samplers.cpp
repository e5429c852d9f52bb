#include "isoskin/rig/gltf_samplers.h"

#include <cmath>
#include <map>

#include "isoskin/base/error.h"
#include "isoskin/rig/gltf_file.h"

namespace isoskin {
namespace {

using nlohmann::json;

Interpolation parseMode(const json& sampler) {
  const std::string mode = sampler.value("interpolation", std::string("LINEAR"));
  if (mode == "STEP") return Interpolation::Step;
  if (mode == "CUBICSPLINE") return Interpolation::CubicSpline;
  return Interpolation::Linear;
}

glm::vec3 toValue(const float* v, glm::vec3*) {
  return {v[0], v[1], v[2]};
}
glm::quat toValue(const float* v, glm::quat*) {
  return glm::quat(v[3], v[0], v[1], v[2]);
}

bool finite(const glm::vec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}
bool finite(const glm::quat& q) {
  return std::isfinite(q.w) && std::isfinite(q.x) && std::isfinite(q.y) && std::isfinite(q.z);
}

/// The track of `sampler`, values of `n` components (3: vec3, 4: quaternion x, y, z, w).
template <class T>
Track<T> readTrack(const GltfFile& f, const json& sampler, size_t n, const std::string& clip) {
  const auto bad = [&](const std::string& what) {
    return InputError(f.path, "clip '" + clip + "': " + what);
  };
  size_t c = 0;
  const std::vector<float> times = readAccessor(f, sampler.value("input", ~size_t{0}), c);
  if (c != 1) throw bad("a sampler's input is not SCALAR");
  const std::vector<float> out = readAccessor(f, sampler.value("output", ~size_t{0}), c);
  if (c != n) throw bad("a sampler's output has the wrong type for its path");
  Track<T> track;
  track.interpolation = parseMode(sampler);
  const bool cubic = track.interpolation == Interpolation::CubicSpline;
  const size_t perKey = cubic ? 3 : 1;
  if (out.size() != times.size() * n * perKey)
    throw bad("a sampler's output has " + std::to_string(out.size() / n) + " elements for " +
              std::to_string(times.size()) + " key times");
  for (size_t k = 0; k < times.size(); ++k) {
    if (!std::isfinite(times[k]) || (k > 0 && times[k] <= times[k - 1]))
      throw bad("a sampler's key times are not finite and strictly increasing");
    const float* e = out.data() + k * n * perKey;
    T value = toValue(e + (cubic ? n : 0), static_cast<T*>(nullptr));
    if constexpr (std::is_same_v<T, glm::quat>)
      if (!cubic) value = glm::normalize(value);  // files store keys like (0, 0, .383, .924)
    if (!finite(value)) throw bad("a sampler has a NaN or infinite key");
    track.times.push_back(times[k]);
    track.values.push_back(value);
    if (cubic) {
      track.inTangents.push_back(toValue(e, static_cast<T*>(nullptr)));
      track.outTangents.push_back(toValue(e + 2 * n, static_cast<T*>(nullptr)));
      if (!finite(track.inTangents.back()) || !finite(track.outTangents.back()))
        throw bad("a sampler has a NaN or infinite tangent");
    }
  }
  return track;
}

}  // namespace

void applyGltfSamplers(const std::string& path, const Rig& rig, std::vector<AnimationClip>& clips,
                       std::vector<std::string>& warnings) {
  const GltfFile f = readGltfFile(path);
  const json& animations = jsonMember(f.doc, "animations");
  const json& nodes = jsonMember(f.doc, "nodes");
  if (!animations.is_array() || !nodes.is_array()) return;
  if (animations.size() != clips.size()) {
    warnings.push_back(path + ": Assimp made " + std::to_string(clips.size()) + " clips of " +
                       std::to_string(animations.size()) +
                       " glTF animations; its keys are used as they are (STEP and CUBICSPLINE "
                       "samplers are read linearly)");
    return;
  }
  // Assimp's name of each glTF node, and how many nodes carry it.
  std::map<std::string, std::vector<size_t>> byName;
  for (size_t i = 0; i < nodes.size(); ++i) {
    const std::string name = nodes[i].value("name", std::string());
    byName[name.empty() ? "nodes[" + std::to_string(i) + "]" : name].push_back(i);
  }
  for (size_t a = 0; a < clips.size(); ++a) {
    AnimationClip& clip = clips[a];
    const json& samplers = jsonMember(animations[a], "samplers");
    const json& channels = jsonMember(animations[a], "channels");
    if (!samplers.is_array() || !channels.is_array()) continue;
    float duration = 0.0f;
    for (NodeChannel& ch : clip.channels) {
      const auto found = byName.find(rig.nodes[static_cast<size_t>(ch.node)].name);
      const bool unique = found != byName.end() && found->second.size() == 1;
      for (const json& c : channels) {
        const json& target = jsonMember(c, "target");
        const size_t sampler = c.value("sampler", ~size_t{0});
        if (found == byName.end() || target.value("node", ~size_t{0}) != found->second.front() ||
            sampler >= samplers.size())
          continue;
        const json& s = samplers[sampler];
        const std::string what = target.value("path", std::string());
        if (!unique) {
          if (parseMode(s) != Interpolation::Linear)
            warnings.push_back("clip '" + clip.name + "': node '" + found->first +
                               "' is not the only node of that name; its " + what +
                               " keys are sampled linearly");
          continue;
        }
        if (what == "translation") ch.translation = readTrack<glm::vec3>(f, s, 3, clip.name);
        if (what == "scale") ch.scale = readTrack<glm::vec3>(f, s, 3, clip.name);
        if (what == "rotation") ch.rotation = readTrack<glm::quat>(f, s, 4, clip.name);
      }
      for (const auto* tr : {&ch.translation.times, &ch.rotation.times, &ch.scale.times})
        if (!tr->empty()) duration = std::max(duration, tr->back());
    }
    if (!clip.channels.empty()) clip.duration = duration;
  }
}

}  // namespace isoskin
