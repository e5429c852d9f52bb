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

/// glTF 2.0 appendix C: p(s) = (2s^3 - 3s^2 + 1) v_k + td (s^3 - 2s^2 + s) b_k
///                           + (-2s^3 + 3s^2) v_k+1 + td (s^3 - s^2) a_k+1.
template <class T>
T hermite(const Track<T>& track, size_t k, float s) {
  const float td = track.times[k + 1] - track.times[k];
  const float s2 = s * s, s3 = s2 * s;
  return (2 * s3 - 3 * s2 + 1) * track.values[k] + td * (s3 - 2 * s2 + s) * track.outTangents[k] +
         (-2 * s3 + 3 * s2) * track.values[k + 1] + td * (s3 - s2) * track.inTangents[k + 1];
}

template <class T, class Blend, class Finish>
T sample(const Track<T>& track, float t, const T& fallback, Blend blend, Finish finish) {
  if (track.empty()) return fallback;
  if (t <= track.times.front()) return track.values.front();
  if (t >= track.times.back()) return track.values.back();
  const auto [i, a] = locate(track.times, t);
  switch (track.interpolation) {
    case Interpolation::Step:
      return track.values[i];
    case Interpolation::CubicSpline:
      return finish(hermite(track, i, a));
    case Interpolation::Linear:
      break;
  }
  return blend(track.values[i], track.values[i + 1], a);
}

}  // namespace

glm::vec3 sampleTrack(const Track<glm::vec3>& track, float t, const glm::vec3& fallback) {
  return sample(
      track, t, fallback,
      [](const glm::vec3& a, const glm::vec3& b, float s) { return glm::mix(a, b, s); },
      [](const glm::vec3& v) { return v; });
}

glm::quat sampleTrack(const Track<glm::quat>& track, float t, const glm::quat& fallback) {
  // glm::slerp takes the shortest path (it flips b when dot(a, b) < 0).
  return sample(
      track, t, fallback,
      [](const glm::quat& a, const glm::quat& b, float s) {
        return glm::normalize(glm::slerp(a, b, s));
      },
      [](const glm::quat& q) { return glm::normalize(q); });
}

}  // namespace isoskin
