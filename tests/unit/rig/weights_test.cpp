#include "isoskin/rig/weights.h"

#include <gtest/gtest.h>

namespace isoskin {
namespace {

SparseWeights make(const std::vector<std::vector<std::pair<uint32_t, float>>>& rows) {
  SparseWeights w;
  for (const auto& row : rows) {
    for (const auto& [j, x] : row) {
      w.joints.push_back(j);
      w.weights.push_back(x);
    }
    w.offsets.push_back(static_cast<uint32_t>(w.joints.size()));
  }
  return w;
}

TEST(Weights, RenormalisesAndCountsWhatChanged) {
  SparseWeights w = make({{{0, 0.5f}, {1, 0.5f}}, {{0, 0.3f}, {2, 0.3f}}, {{1, 0.95f}}});
  const WeightRepair r = normaliseWeights(w);
  EXPECT_EQ(r.renormalised, 2u);
  EXPECT_NEAR(r.lowestSum, 0.6f, 1e-6f);
  EXPECT_FLOAT_EQ(w.weights[0], 0.5f);
  EXPECT_FLOAT_EQ(w.weights[2], 0.5f);
  EXPECT_FLOAT_EQ(w.weights[3], 0.5f);
  EXPECT_FLOAT_EQ(w.weights[4], 1.0f);
}

TEST(Weights, DropsNonPositiveAndMergesRepeatedJoints) {
  SparseWeights w = make({{{3, 0.25f}, {1, 0.0f}, {3, 0.25f}, {2, -0.1f}, {0, 0.5f}}, {{4, 0.0f}}});
  const WeightRepair r = normaliseWeights(w);
  EXPECT_EQ(r.droppedNonPositive, 3u);
  ASSERT_EQ(w.influenceCount(0), 2u);
  EXPECT_EQ(w.joints[0], 0u);
  EXPECT_EQ(w.joints[1], 3u);
  EXPECT_FLOAT_EQ(w.weights[1], 0.5f);
  EXPECT_EQ(r.verticesWithoutWeight, 1u);
  EXPECT_EQ(r.firstVertexWithoutWeight, 1u);
}

}  // namespace
}  // namespace isoskin
