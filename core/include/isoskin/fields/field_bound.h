#pragma once
// The region a bone's field is trusted in. An HRBF is a distance only near its centres: away
// from them it can turn inside again (a phantom blob) or stay below r where the support box
// ends, and the grid then jumps from f > 0 to the background 0. The bound clips the HRBF to the
// intersection of a capsule around the bone axis and the samples' box, both grown by a margin,
// so f = t_r(d) falls to 0 within r of the bound, inside the support box, and is continuous.

#include <glm/glm.hpp>

namespace isoskin {

/// Bone-local (BoneFieldInfo::restFrame), model units. The capsule is the segment
/// (0, 0, z0)..(0, 0, z1) of the bone axis swept by `radius`; the box is [boxMin, boxMax].
struct FieldBound {
  double z0 = 0.0, z1 = 0.0, radius = 0.0;
  glm::dvec3 boxMin{0.0}, boxMax{0.0};
};

/// The bound of samples `local` (bone-local): the capsule over their z range with radius their
/// largest distance from the axis plus `margin`, and their bounding box grown by `margin`.
template <class Points>
FieldBound boundOfSamples(const Points& local, double margin) {
  FieldBound b;
  b.z0 = b.boxMin.z = 1e300;
  b.z1 = b.boxMax.z = -1e300;
  b.boxMin.x = b.boxMin.y = 1e300;
  b.boxMax.x = b.boxMax.y = -1e300;
  double radial = 0.0;
  for (const glm::dvec3& q : local) {
    b.boxMin = glm::min(b.boxMin, q);
    b.boxMax = glm::max(b.boxMax, q);
    radial = glm::max(radial, glm::length(glm::dvec2(q.x, q.y)));
  }
  b.z0 = b.boxMin.z;
  b.z1 = b.boxMax.z;
  b.radius = radial + margin;
  b.boxMin -= glm::dvec3(margin);
  b.boxMax += glm::dvec3(margin);
  return b;
}

/// Signed distance from bone-local `q` to the bound (negative inside; exact outside each of
/// the capsule and the box, their maximum), and its gradient in `gradient`.
double boundDistance(const FieldBound& bound, const glm::dvec3& q, glm::dvec3& gradient);

/// The HRBF value `d` (gradient `gradD`, bone-local) clipped to the bound: a smooth maximum of
/// d and boundDistance(q) over a width `blend` (model units), so it is C1 and equals d wherever
/// the two differ by more than `blend`. Returns the value and writes its gradient to `gradOut`.
double boundedDistance(const FieldBound& bound, const glm::dvec3& q, double d,
                       const glm::dvec3& gradD, double blend, glm::dvec3& gradOut);

}  // namespace isoskin
