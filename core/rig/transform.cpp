#include "isoskin/rig/transform.h"

#include <cmath>

namespace isoskin {

glm::mat4 Transform::matrix() const {
  glm::mat4 m = glm::mat4_cast(rotation);
  m[0] *= scale.x;
  m[1] *= scale.y;
  m[2] *= scale.z;
  m[3] = glm::vec4(translation, 1.0f);
  return m;
}

Transform Transform::fromMatrix(const glm::mat4& m) {
  Transform t;
  t.translation = glm::vec3(m[3]);
  glm::vec3 c0(m[0]), c1(m[1]), c2(m[2]);
  t.scale = glm::vec3(glm::length(c0), glm::length(c1), glm::length(c2));
  if (glm::dot(glm::cross(c0, c1), c2) < 0.0f) t.scale.x = -t.scale.x;
  glm::mat3 r(t.scale.x != 0.0f ? c0 / t.scale.x : glm::vec3(1, 0, 0),
              t.scale.y != 0.0f ? c1 / t.scale.y : glm::vec3(0, 1, 0),
              t.scale.z != 0.0f ? c2 / t.scale.z : glm::vec3(0, 0, 1));
  t.rotation = glm::normalize(glm::quat_cast(r));
  return t;
}

bool isFinite(const glm::mat4& m) {
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r)
      if (!std::isfinite(m[c][r])) return false;
  return true;
}

}  // namespace isoskin
