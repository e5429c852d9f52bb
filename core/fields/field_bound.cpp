#include "isoskin/fields/field_bound.h"

#include <algorithm>
#include <cmath>

namespace isoskin {
namespace {

double capsuleDistance(const FieldBound& b, const glm::dvec3& q, glm::dvec3& gradient) {
  const glm::dvec3 axis(0.0, 0.0, std::clamp(q.z, b.z0, b.z1));
  const glm::dvec3 away = q - axis;
  const double len = glm::length(away);
  gradient = len > 0.0 ? away / len : glm::dvec3(1.0, 0.0, 0.0);
  return len - b.radius;
}

double boxDistance(const FieldBound& b, const glm::dvec3& q, glm::dvec3& gradient) {
  const glm::dvec3 centre = 0.5 * (b.boxMin + b.boxMax), half = 0.5 * (b.boxMax - b.boxMin);
  const glm::dvec3 rel = q - centre;
  const glm::dvec3 e = glm::abs(rel) - half;  // per axis: > 0 outside that slab
  const glm::dvec3 outside = glm::max(e, glm::dvec3(0.0));
  const double len = glm::length(outside);
  if (len > 0.0) {
    gradient = glm::sign(rel) * outside / len;
    return len;
  }
  const int axis = e.x >= e.y && e.x >= e.z ? 0 : (e.y >= e.z ? 1 : 2);
  gradient = glm::dvec3(0.0);
  gradient[axis] = rel[axis] >= 0.0 ? 1.0 : -1.0;
  return e[axis];
}

}  // namespace

double boundDistance(const FieldBound& bound, const glm::dvec3& q, glm::dvec3& gradient) {
  glm::dvec3 gc, gb;
  const double c = capsuleDistance(bound, q, gc), b = boxDistance(bound, q, gb);
  gradient = c >= b ? gc : gb;
  return std::max(c, b);
}

double boundedDistance(const FieldBound& bound, const glm::dvec3& q, double d,
                       const glm::dvec3& gradD, double blend, glm::dvec3& gradOut) {
  glm::dvec3 gs;
  const double s = boundDistance(bound, q, gs);
  // Polynomial smooth maximum: max(d, s) + k h^2 / 4 with h = max(k - |d - s|, 0) / k.
  const double k = std::max(blend, 1e-300);
  const double h = std::max(k - std::abs(d - s), 0.0) / k;
  const double t = d >= s ? 1.0 : 0.0;  // the larger one's share outside the blend
  const double wd = h > 0.0 ? std::clamp(0.5 + 0.5 * (d - s) / k, 0.0, 1.0) : t;
  gradOut = wd * gradD + (1.0 - wd) * gs;
  return std::max(d, s) + 0.25 * k * h * h;
}

}  // namespace isoskin
