#pragma once
// Skin on the wrong side of a crease, where it crosses skin (DESIGN.md "Correction (per
// frame)"). The march puts a vertex onto the contact surface between its home bone and another
// own bone where their gradients oppose (penetration_degrees) or, tracking, where the home bone
// led by more than side_lead at rest. At the sides of a deep fold the two limbs' gradients agree,
// so both skins converge onto the blend's envelope, and the skin just beside the crease, which
// its home bone led by less than that, ends a hair inside the other limb, across the other
// limb's skin (the arm at 140 degrees under tracking: 59 pairs, each with such a corner). The
// repair moves these vertices, and only these, back to their own side.

#include <vector>

#include <glm/glm.hpp>

#include "isoskin/base/params.h"
#include "isoskin/implicit/global_field.h"
#include "isoskin/implicit/intersection_guard.h"
#include "isoskin/implicit/skin_binding.h"

namespace isoskin {

/// In up to params.side_repair_rounds rounds: every corner of a triangle pair that crosses at
/// `positions` and not at rest (IntersectionGuard::crossingVertices) with confidence above 0,
/// whose home bone's field led another own bone's at rest (SkinBinding::lead > 0) and is now
/// below it, goes onto the contact surface f_home = f_other, contact_gap r on its home side
/// (ontoContactSurface; of several such bones, the one that exceeds the home field most). Then
/// the guard takes back what the round made cross or spike (IntersectionGuard::apply against
/// the positions before the round, `held` and `stretchLimit` as there), so the repair never
/// adds a crossing. Stops after a round that moves nothing or whose moves the guard took back
/// entirely (the next would repeat it). One entry per welded vertex in every array; posed,
/// model frame; `eval` evaluates the posed field (serial: the candidates are few). Sets guarded[w]
/// for the vertices the guard moved and repaired[w] for those that end where the repair put them;
/// returns the rounds made.
int repairSides(const SkinBinding& binding, const CorrectionParams& params, double stretchLimit,
                GlobalField::Evaluator& eval, IntersectionGuard& guard,
                const std::vector<bool>& held, std::vector<glm::dvec3>& positions,
                std::vector<bool>& guarded, std::vector<bool>& repaired);

}  // namespace isoskin
