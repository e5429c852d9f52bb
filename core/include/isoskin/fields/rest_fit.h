#pragma once
// How well each baked field describes its own bone's skin at rest (the fields issue's
// integration check): every vertex a bone dominates should lie near that field's iso-surface.

#include <vector>

#include "isoskin/fields/bone_field.h"
#include "isoskin/fields/bone_samples.h"
#include "isoskin/rig/rig.h"

namespace isoskin {

/// The rest-pose distance of one bone's vertices to its own surface f = 1/2.
struct RestFit {
  int joint = -1;
  /// Per vertex of BoneSamples::vertices (welded ids, same order): the first-order distance
  /// |f - 1/2| / |grad f| from the baked grids, relative to the field's radius r (so 0.1 means
  /// a tenth of r). Infinity where grad f vanishes (the vertex is outside the field's reach).
  std::vector<double> distance;
  /// Per vertex: true when it was culled near a joint (not a centre); its distance is expected
  /// to be larger, since the neighbouring bone's field covers it.
  std::vector<bool> culled;
};

/// One RestFit per entry of `samples` that has a field in `fields` (by joint). Rest positions
/// are the welded positions of `rig` (the first duplicate's), model rest frame.
std::vector<RestFit> measureRestFit(const Rig& rig, const std::vector<BoneSamples>& samples,
                                    const BakedFields& fields);

/// The q-quantile (0..1, nearest rank) of `values`; 0 for none.
double quantile(std::vector<double> values, double q);

}  // namespace isoskin
