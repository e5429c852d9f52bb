#pragma once
// The contact surface between two bones' fields (DESIGN.md "Correction (per frame)"): where the
// other bone's field exceeds the home bone's by a target, 0 for a crease between own bones (where
// the two are equal) and the rest excess plus obstacle_tolerance for an obstacle. The march's
// interpenetration rule and the side repair (side_repair.h) put a vertex onto it, on its own side.

#include <cstddef>

#include <glm/glm.hpp>

#include "isoskin/implicit/global_field.h"

namespace isoskin {

/// The steps toward a contact surface, for one vertex (lengths in model units).
struct ContactProjection {
  int steps = 8;          ///< Newton steps at most (correction.steps_per_round)
  double epsilon = 1e-3;  ///< done within this of the target (field units)
  double maxStep = 0.0;   ///< longest step: step_clamp r of the vertex's dominant bone
  double flat = 0.0;      ///< |grad (f_other - f_home)| at most this: no direction, stop
  double gap = 0.0;       ///< then this far toward the home side: contact_gap r
};

/// From `x` (posed, model frame), where `own` and `oth` are the home and other bones' fields:
/// Newton steps on g = f_other - f_home toward g = target, x += -(g - target) grad g / |grad g|^2
/// each clamped to maxStep, then the gap along -grad g (into the home bone's side). Returns the
/// point reached.
glm::dvec3 ontoContactSurface(GlobalField::Evaluator& eval, size_t home, size_t other, glm::dvec3 x,
                              FieldSample own, FieldSample oth, double target,
                              const ContactProjection& step);

/// The projection parameters of a vertex whose dominant bone's field has radius `radius`.
ContactProjection contactProjection(const CorrectionParams& params, double radius);

}  // namespace isoskin
