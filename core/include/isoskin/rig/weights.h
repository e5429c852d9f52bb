#pragma once
// Repairs of the weights that real rigs commonly carry.

#include <cstddef>

#include "isoskin/rig/rig.h"

namespace isoskin {

struct WeightRepair {
  size_t renormalised = 0;        // vertices whose weights did not sum to 1 (|sum - 1| > 1e-4)
  float lowestSum = 1.0f;         // the smallest sum found before renormalising
  size_t droppedNonPositive = 0;  // zero or negative influences removed
  size_t verticesWithoutWeight = 0;
  size_t firstVertexWithoutWeight = 0;
};

/// Removes non-positive influences, merges repeated joints of a vertex and scales each
/// vertex's weights to sum to 1. Vertices left without weight are counted, not changed.
WeightRepair normaliseWeights(SparseWeights& weights);

}  // namespace isoskin
