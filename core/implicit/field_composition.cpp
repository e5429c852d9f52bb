#include "isoskin/implicit/field_composition.h"

#include <algorithm>
#include <cmath>

namespace isoskin {

FieldSample composeMax(const FieldSample& a, const FieldSample& b) {
  return b.value > a.value ? b : a;
}

double gradientAngle(const glm::dvec3& a, const glm::dvec3& b) {
  const double la = glm::length(a), lb = glm::length(b);
  if (!(la > 0.0) || !(lb > 0.0)) return 0.0;
  return std::acos(std::clamp(glm::dot(a, b) / (la * lb), -1.0, 1.0));
}

double blendController(double theta, const CompositionParams& params) {
  const double deg = theta * (180.0 / 3.14159265358979323846);
  if (deg <= params.blendDegrees) return 1.0;
  if (deg >= params.unionDegrees) return 0.0;
  const double t = (deg - params.blendDegrees) / (params.unionDegrees - params.blendDegrees);
  return 1.0 - t * t * (3.0 - 2.0 * t);
}

FieldSample composeBlendAt(const FieldSample& a, const FieldSample& b, double k,
                           const CompositionParams& params) {
  const double f1 = a.value, f2 = b.value;
  // P and its partial derivatives.
  const double q1 = f1 * (1.0 - f1), q2 = f2 * (1.0 - f2);
  const double p = 16.0 * q1 * q2;
  const double dp1 = 16.0 * (1.0 - 2.0 * f1) * q2, dp2 = 16.0 * q1 * (1.0 - 2.0 * f2);

  // max(f1, f2): dg/df1 = 1, dg/df2 = 0 when f1 >= f2 (the tie goes to the first).
  const bool firstLarger = f1 >= f2;
  double g = firstLarger ? f1 : f2;
  double d1 = firstLarger ? 1.0 : 0.0, d2 = 1.0 - d1;

  // Smooth-max bump B(w, delta), w = width P, delta = |f1 - f2|.
  const double w = params.blendWidth * p;
  const double delta = std::abs(f1 - f2);
  if (k > 0.0 && w > 0.0 && delta < w) {
    const double s = firstLarger ? 1.0 : -1.0;  // d delta / d f1
    const double bump = (w - delta) * (w - delta) / (4.0 * w);
    const double dbdw = (w * w - delta * delta) / (4.0 * w * w);
    const double dbdd = -(w - delta) / (2.0 * w);
    g += k * bump;
    d1 += k * (dbdw * params.blendWidth * dp1 + dbdd * s);
    d2 += k * (dbdw * params.blendWidth * dp2 - dbdd * s);
  }
  // Contact with bulge.
  if (params.bulge && k < 1.0) {
    // T = h P s c(max): c(m) = 1 - (2m - 1)^2 for m > 1/2, else 1: full height up to the larger
    // field's surface, fading deeper inside so that g <= 1. s = smoothstep(0, 1/5, smaller
    // field) keeps it near the other bone's surface: P alone is still 1/4 where the smaller
    // field is 0.07, and the bulge there changes with the angle of the gradients, so skin far
    // from any contact (a face over the torso's field) moved whenever the bones turned.
    const double h = (1.0 - k) * params.bulgeHeight;
    const double m = firstLarger ? f1 : f2;
    const double e = std::max(0.0, 2.0 * m - 1.0);
    const double inner = 1.0 - e * e, dInner = -4.0 * e;  // dc/dm
    constexpr double kReach = 0.2;
    const double u = std::min(1.0, (firstLarger ? f2 : f1) / kReach);
    const double win = u * u * (3.0 - 2.0 * u);
    const double dWin = u < 1.0 ? 6.0 * u * (1.0 - u) / kReach : 0.0;  // ds/d(smaller)
    const double t = p * win;
    g += h * t * inner;
    d1 += h *
          ((dp1 * win + (firstLarger ? 0.0 : p * dWin)) * inner + (firstLarger ? t * dInner : 0.0));
    d2 += h *
          ((dp2 * win + (firstLarger ? p * dWin : 0.0)) * inner + (firstLarger ? 0.0 : t * dInner));
  }
  FieldSample out;
  out.value = g;
  out.gradient = d1 * a.gradient + d2 * b.gradient;
  return out;
}

BlendController::BlendController(const CompositionParams& params)
    : params_(params),
      cosBlend_(std::cos(glm::radians(params.blendDegrees))),
      cosUnion_(std::cos(glm::radians(params.unionDegrees))) {}

double BlendController::operator()(const glm::dvec3& a, const glm::dvec3& b) const {
  const double la = glm::length(a), lb = glm::length(b);
  if (!(la > 0.0) || !(lb > 0.0)) return 1.0;
  // Outside the ramp the cosine decides, without an acos.
  const double c = glm::dot(a, b) / (la * lb);
  if (c >= cosBlend_) return 1.0;
  if (c <= cosUnion_) return 0.0;
  return blendController(std::acos(std::clamp(c, -1.0, 1.0)), params_);
}

FieldSample composeBlend(const FieldSample& a, const FieldSample& b,
                         const CompositionParams& params) {
  // The controller is evaluated here and then held constant (see the header).
  return composeBlendAt(a, b, BlendController(params)(a.gradient, b.gradient), params);
}

FieldSample compose(CompositionOperator op, const FieldSample& a, const FieldSample& b,
                    const CompositionParams& params) {
  return op == CompositionOperator::Max ? composeMax(a, b) : composeBlend(a, b, params);
}

}  // namespace isoskin
