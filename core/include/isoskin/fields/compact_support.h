#pragma once
// Compact support of a bone's distance-like field (Vaillant et al. 2013, Sec. 4.1; DESIGN.md
// "Compact support"). The field f = t_r(d) maps the HRBF's d (< 0 inside, > 0 outside, model
// units) to [0, 1]: 1 deep inside, 1/2 on the surface d = 0, 0 outside beyond d = r. Because t_r
// decreases, grad f = t_r'(d) grad d points *inward*.

#include <algorithm>

#include <glm/glm.hpp>

namespace isoskin {

/// t_r(x) = 1 for x < -r, 0 for x > r, else -3/16 u^5 + 5/8 u^3 - 15/16 u + 1/2 with u = x / r.
/// C1 at x = +-r (t_r' vanishes there). `r` > 0, in the same units as x.
inline double compactSupport(double x, double r) {
  if (x <= -r) return 1.0;
  if (x >= r) return 0.0;
  const double u = x / r;
  const double u2 = u * u;
  // Rounding near |u| = 1 can leave the polynomial a hair outside [0, 1].
  return std::clamp(u * (-3.0 / 16.0 * u2 * u2 + 5.0 / 8.0 * u2 - 15.0 / 16.0) + 0.5, 0.0, 1.0);
}

/// dt_r/dx = -15 / (16 r) (u^2 - 1)^2 for |x| < r, else 0 (u = x / r). Units 1 / length.
inline double compactSupportDerivative(double x, double r) {
  if (x <= -r || x >= r) return 0.0;
  const double u = x / r;
  const double w = u * u - 1.0;
  return -15.0 / (16.0 * r) * w * w;
}

/// A field value and its gradient (gradient in the frame of the gradient that went in).
struct FieldSample {
  double value = 0.0;
  glm::dvec3 gradient{0.0};
};

/// f = t_r(d) and grad f = t_r'(d) grad d (chain rule), from a distance value `d` and its
/// gradient `gradD` (e.g. Hrbf::valueAndGradient, bone rest frame).
inline FieldSample compactField(double d, const glm::dvec3& gradD, double r) {
  FieldSample s;
  s.value = compactSupport(d, r);
  s.gradient = compactSupportDerivative(d, r) * gradD;
  return s;
}

}  // namespace isoskin
