#include "isoskin/implicit/contact_surface.h"

#include <cmath>

namespace isoskin {

glm::dvec3 ontoContactSurface(GlobalField::Evaluator& eval, size_t home, size_t other, glm::dvec3 x,
                              FieldSample own, FieldSample oth, double target,
                              const ContactProjection& step) {
  for (int k = 0; k < step.steps; ++k) {
    const double dv = oth.value - own.value - target;
    const glm::dvec3 dg = oth.gradient - own.gradient;
    const double dg2 = glm::dot(dg, dg);
    if (std::abs(dv) < step.epsilon || !(dg2 > step.flat * step.flat)) break;
    glm::dvec3 d = (-dv / dg2) * dg;
    const double len = glm::length(d);
    if (len > step.maxStep) d *= step.maxStep / len;
    x += d;
    own = eval.boneField(home, x);
    oth = eval.boneField(other, x);
  }
  const glm::dvec3 dg = oth.gradient - own.gradient;
  if (glm::length(dg) > 0.0) x -= step.gap * glm::normalize(dg);
  return x;
}

ContactProjection contactProjection(const CorrectionParams& params, double radius) {
  ContactProjection p;
  p.steps = params.stepsPerRound;
  p.epsilon = params.epsilon;
  p.maxStep = params.stepClamp * radius;
  p.flat = params.flatGradient / radius;
  p.gap = params.contactGap * radius;
  return p;
}

}  // namespace isoskin
