#pragma once
// One step size for a whole piece of skin, found on the exact volume (private to
// core/implicit/): the volume guard and the fold relaxation move a piece by s times a fixed
// field of moves and look for the s that gives it a target volume.

#include <cmath>
#include <vector>

#include <glm/glm.hpp>

namespace isoskin {

/// The signed volume under `triangles` at `p` (divergence theorem: the enclosed volume of a
/// closed piece; between two open pieces that share their border, the difference is the volume
/// between them).
inline double signedVolume(const std::vector<glm::uvec3>& triangles,
                           const std::vector<glm::dvec3>& p) {
  double six = 0.0;
  for (const glm::uvec3& c : triangles)
    six += glm::dot(p[c.x], glm::cross(p[c.y], p[c.z]));
  return six / 6.0;
}

/// The s in [a, b] where f(s) = target, for f monotone on [a, b] with fa = f(a) and fb = f(b):
/// a when fa is already at the target or f moves away from it, b when f(b) falls short of it,
/// else found by regula falsi to 1e-9 of the target. f(s) is evaluated last at the s returned
/// (f may write the state it measures). Returns s.
template <class F>
double solveMonotone(F&& f, double a, double fa, double b, double fb, double target) {
  double s = a;
  if ((target - fa) * (fb - fa) <= 0.0) {
    s = a;
  } else if (std::abs(target - fa) >= std::abs(fb - fa)) {
    s = b;
  } else {
    for (int step = 0; step < 20; ++step) {
      s = a + (target - fa) * (b - a) / (fb - fa);
      const double fs = f(s);
      if (std::abs(fs - target) <= 1e-9 * std::abs(target)) break;
      if ((fs - target) * (fa - target) > 0.0) {
        a = s;
        fa = fs;
      } else {
        b = s;
        fb = fs;
      }
    }
  }
  f(s);
  return s;
}

}  // namespace isoskin
