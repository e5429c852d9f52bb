#include "isoskin/implicit/side_repair.h"

#include <stdexcept>

#include "isoskin/implicit/contact_surface.h"

namespace isoskin {

int repairSides(const SkinBinding& binding, const CorrectionParams& params, double stretchLimit,
                GlobalField::Evaluator& eval, IntersectionGuard& guard,
                const std::vector<bool>& held, std::vector<glm::dvec3>& positions,
                std::vector<bool>& guarded, std::vector<bool>& repaired) {
  const size_t n = positions.size();
  if (binding.size() != n || held.size() != n || guarded.size() != n || repaired.size() != n)
    throw std::invalid_argument("repairSides: one entry per welded vertex in every array");
  std::vector<glm::dvec3> put(n);  // where the last repair of a vertex put it
  std::vector<bool> tried(n);
  std::vector<int> other(n);
  std::vector<bool> wrong(n);
  int round = 0;
  while (round < params.sideRepairRounds) {
    // The vertices past the surface where the home field equals that of an own bone it led at
    // rest (of several, the one that exceeds it most). Only pairs with one of them can be
    // repaired, so only those are tested.
    bool any = false;
    for (size_t w = 0; w < n; ++w) {
      other[w] = -1;
      if (binding.home[w] >= 0 && binding.confidence[w] > 0.0f) {
        const double own = eval.boneValue(static_cast<size_t>(binding.home[w]), positions[w]);
        double most = 0.0;
        for (size_t i = 0; i < binding.bones[w].size(); ++i) {
          const size_t b = binding.bones[w][i];
          if (static_cast<int>(b) == binding.home[w] || !(binding.lead[w][i] > 0.0f)) continue;
          const double excess = eval.boneValue(b, positions[w]) - own;
          if (excess > most) {
            most = excess;
            other[w] = static_cast<int>(b);
          }
        }
      }
      wrong[w] = other[w] >= 0;
      any = any || wrong[w];
    }
    if (!any) break;
    const std::vector<bool> crossing = guard.crossingVertices(positions, &wrong);
    const std::vector<glm::dvec3> before = positions;
    bool moved = false;
    for (size_t w = 0; w < n; ++w) {
      if (!crossing[w] || !wrong[w]) continue;
      const size_t home = static_cast<size_t>(binding.home[w]);
      const size_t b = static_cast<size_t>(other[w]);
      const glm::dvec3 x = positions[w];
      positions[w] =
          ontoContactSurface(eval, home, b, x, eval.boneField(home, x), eval.boneField(b, x), 0.0,
                             contactProjection(params, binding.radius[w]));
      if (positions[w] == x) continue;
      moved = true;
      put[w] = positions[w];
      tried[w] = true;
    }
    if (!moved) break;
    ++round;
    if (!guard.keepRound(before, held, params.intersectionHalvings, stretchLimit, positions,
                         guarded))
      break;
  }
  for (size_t w = 0; w < n; ++w)
    repaired[w] = tried[w] && positions[w] == put[w];
  return round;
}

}  // namespace isoskin
