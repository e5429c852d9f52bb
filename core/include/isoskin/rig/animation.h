#pragma once
// Animation clips: per-joint translation, rotation and scale key tracks, sampled as glTF 2.0
// samplers are (spec section 3.11 and appendix C): LINEAR with lerp (translation, scale) and
// shortest-path slerp (rotation), STEP, or CUBICSPLINE (Hermite with in- and out-tangents,
// quaternions normalised after). Times are in seconds.

#include <string>
#include <vector>

#include "isoskin/rig/transform.h"

namespace isoskin {

enum class Interpolation { Linear, Step, CubicSpline };

/// Keys sorted by time. An empty track means "keep the joint's rest value".
template <class T>
struct Track {
  std::vector<float> times;  // seconds, strictly increasing
  std::vector<T> values;     // same size as times
  Interpolation interpolation = Interpolation::Linear;
  /// CubicSpline only, same size as times: the in-tangent a_k and out-tangent b_k of each key
  /// (value units per second; glTF's order in, value, out).
  std::vector<T> inTangents, outTangents;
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

/// Value of a track at time t (seconds): the key at a key time; between keys k and k+1 the key
/// k (Step), lerp/slerp (Linear) or the Hermite spline of the glTF spec (CubicSpline); the
/// first or last key outside them; `fallback` when the track is empty.
glm::vec3 sampleTrack(const Track<glm::vec3>& track, float t, const glm::vec3& fallback);
glm::quat sampleTrack(const Track<glm::quat>& track, float t, const glm::quat& fallback);

}  // namespace isoskin
