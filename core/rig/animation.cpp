#include "isoskin/rig/animation.h"

#include <algorithm>

namespace isoskin {
namespace {

/// Index i of the key interval [times[i], times[i+1]] holding t and the blend factor in it.
/// Requires at least two keys and times[0] < t < times.back().
std::pair<size_t, float> locate(const std::vector<float>& times, float t) {
  const auto it = std::upper_bound(times.begin(), times.end(), t);
  const size_t i = static_cast<size_t>(it - times.begin()) - 1;
  const float span = times[i + 1] - times[i];
  return {i, span > 0.0f ? (t - times[i]) / span : 0.0f};
}

template <class T, class Blend>
T sample(const Track<T>& track, float t, const T& fallback, Blend blend) {
  if (track.empty()) return fallback;
  if (t <= track.times.front()) return track.values.front();
  if (t >= track.times.back()) return track.values.back();
  const auto [i, a] = locate(track.times, t);
  return blend(track.values[i], track.values[i + 1], a);
}

}  // namespace

glm::vec3 sampleTrack(const Track<glm::vec3>& track, float t, const glm::vec3& fallback) {
  return sample(track, t, fallback,
                [](const glm::vec3& a, const glm::vec3& b, float s) { return glm::mix(a, b, s); });
}

glm::quat sampleTrack(const Track<glm::quat>& track, float t, const glm::quat& fallback) {
  // glm::slerp takes the shortest path (it flips b when dot(a, b) < 0).
  return sample(track, t, fallback, [](const glm::quat& a, const glm::quat& b, float s) {
    return glm::normalize(glm::slerp(a, b, s));
  });
}

}  // namespace isoskin
