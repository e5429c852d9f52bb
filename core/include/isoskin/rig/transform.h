#pragma once
// A translation-rotation-scale transform, the form in which joints' local transforms and
// animation keys are stored.

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

namespace isoskin {

/// Local joint transform: M = T(translation) * R(rotation) * S(scale), column vectors.
struct Transform {
  glm::vec3 translation{0.0f};
  glm::quat rotation{1.0f, 0.0f, 0.0f, 0.0f};  // (w, x, y, z), unit
  glm::vec3 scale{1.0f};

  glm::mat4 matrix() const;
  /// Splits an affine matrix without shear into T * R * S. Negative determinants put the
  /// reflection into the scale's x component.
  static Transform fromMatrix(const glm::mat4& m);
};

/// True when every component of the matrix is finite.
bool isFinite(const glm::mat4& m);

}  // namespace isoskin
