#pragma once
// Composition operators of two bones' fields (DESIGN.md "Composition"; Vaillant et al. 2013,
// Sec. 4.2; Gourmel et al. 2013). Each takes two field samples (value in [0, 1], 1/2 on the
// surface, gradient pointing inward, any one frame) and returns the composed value and its
// gradient in that frame.
//
// The gradient of every operator is dg/df1 grad f1 + dg/df2 grad f2. The gradient-based
// operators also depend on the angle between grad f1 and grad f2; the grids store no second
// derivatives, so that angle (and the controller value computed from it) is treated as locally
// constant when differentiating. This is the approximation the paper's GPU code makes too.

#include "isoskin/base/params.h"
#include "isoskin/fields/compact_support.h"

namespace isoskin {

/// Union: max(f1, f2), with the gradient of the larger (the first on a tie).
FieldSample composeMax(const FieldSample& a, const FieldSample& b);

/// Angle between two gradients in radians, in [0, pi]; 0 when either is zero.
double gradientAngle(const glm::dvec3& a, const glm::dvec3& b);

/// The controller curve k(theta) of the gradient-based blend: 1 (full blend) for
/// theta <= blendDegrees, 0 (union, contact) for theta >= unionDegrees, a smoothstep in
/// between. `theta` in radians.
double blendController(double theta, const CompositionParams& params);

/// blendController of the angle between two gradients, with the ramp's cosines computed once
/// (1 when either gradient is zero).
class BlendController {
 public:
  explicit BlendController(const CompositionParams& params);
  double operator()(const glm::dvec3& gradient1, const glm::dvec3& gradient2) const;

 private:
  CompositionParams params_;
  double cosBlend_, cosUnion_;
};

/// The gradient-based blend with the controller held at `k` (0 union .. 1 blend):
///   g = max(f1, f2) + k B(f1, f2) + (1 - k) [bulge] H P(f1, f2) s(min(f1, f2)) c(max(f1, f2)),
///   where
///   P = 16 f1 (1 - f1) f2 (1 - f2)            (1 where both fields are 1/2, 0 where either is
///                                              0 or 1, so g = max far from the joint),
///   w = blendWidth P, delta = |f1 - f2|,
///   B = (w - delta)^2 / (4 w) for delta < w, else 0  (a C1 smooth max of width w),
///   H = bulgeHeight, the contact-with-bulge term of Vaillant et al. 2013, Sec. 5: where the
///   gradients oppose (k = 0) the field is raised near the other bone's surface, so the skin
///   swells around the crease; s(m) = smoothstep(0, 1/5, m) keeps the swell near the other
///   bone's surface (P alone still gives a quarter of it where the other field is 0.07, far
///   from any contact); c(m) = 1 - (2m - 1)^2 above m = 1/2 (else 1) fades it deeper inside the
///   larger field.
/// g stays in [0, 1] for the parameter ranges params.cpp allows (blendWidth <= 1,
/// bulgeHeight <= 0.42), is continuous, and C1 away from the union's crease f1 = f2 at k < 1.
FieldSample composeBlendAt(const FieldSample& a, const FieldSample& b, double k,
                           const CompositionParams& params);

/// composeBlendAt with k = blendController(gradientAngle(grad f1, grad f2)).
FieldSample composeBlend(const FieldSample& a, const FieldSample& b,
                         const CompositionParams& params);

/// The operator `op` (Max or Blend).
FieldSample compose(CompositionOperator op, const FieldSample& a, const FieldSample& b,
                    const CompositionParams& params);

}  // namespace isoskin
