#pragma once
// Animation clips: per-joint translation, rotation and scale key tracks, sampled with lerp
// (translation, scale) and shortest-path slerp (rotation). Times are in seconds.

#include <string>
#include <vector>

#include "isoskin/rig/transform.h"

namespace isoskin {

/// Keys sorted by time. An empty track means "keep the joint's rest value".
template <class T>
struct Track {
  std::vector<float> times;  // seconds, strictly increasing
  std::vector<T> values;     // same size as times
  bool empty() const { return times.empty(); }
};

/// Keys of one node. Values are local to the node's parent (as Node::restLocal).
struct NodeChannel {
  int node = -1;  // index into Rig::nodes
  Track<glm::vec3> translation;
  Track<glm::quat> rotation;
  Track<glm::vec3> scale;
};

struct AnimationClip {
  std::string name;
  float duration = 0.0f;  // seconds; sampling clamps to [0, duration]'s keys
  std::vector<NodeChannel> channels;
};

/// Value of a track at time t (seconds): the key at a key time, lerp/slerp between keys, the
/// first or last key outside them, `fallback` when the track is empty.
glm::vec3 sampleTrack(const Track<glm::vec3>& track, float t, const glm::vec3& fallback);
glm::quat sampleTrack(const Track<glm::quat>& track, float t, const glm::quat& fallback);

}  // namespace isoskin
