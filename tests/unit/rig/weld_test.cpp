#include "isoskin/rig/weld.h"

#include <gtest/gtest.h>

namespace isoskin {
namespace {

TEST(Weld, MergesCoincidentPositionsInFirstAppearanceOrder) {
  const std::vector<glm::vec3> p = {{0, 0, 0}, {1, 0, 0}, {0, 0, 0},
                                    {1, 0, 0}, {0, 1, 0}, {-0.0f, 0, 0}};
  const Welding w = weldByPosition(p, 1e-6f);
  EXPECT_EQ(w.weldedCount, 3u);
  EXPECT_EQ(w.toWelded, (std::vector<uint32_t>{0, 1, 0, 1, 2, 0}));
}

TEST(Weld, KeepsDistinctPositionsApart) {
  const std::vector<glm::vec3> p = {{0, 0, 0}, {1e-3f, 0, 0}};
  EXPECT_EQ(weldByPosition(p, 1e-6f).weldedCount, 2u);
}

SparseWeights rows(const std::vector<std::vector<std::pair<uint32_t, float>>>& influences) {
  SparseWeights w;
  for (const auto& row : influences) {
    for (const auto& [joint, weight] : row) {
      w.joints.push_back(joint);
      w.weights.push_back(weight);
    }
    w.offsets.push_back(static_cast<uint32_t>(w.joints.size()));
  }
  return w;
}

TEST(Weld, GivenWeightsWeldsOnlyCoincidentVerticesWithTheSameSkin) {
  // 0, 1, 2 and 3 coincide: 0 and 2 are one seam vertex (the same skin, rows in another joint
  // order and within the tolerance), 1 and 3 are another piece touching it (a robot's shin plate
  // against its thigh), 4 is alone.
  const std::vector<glm::vec3> p = {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}, {0, 0, 0}, {1, 0, 0}};
  const SparseWeights w = rows({{{0, 0.7f}, {1, 0.3f}},
                                {{2, 1.0f}},
                                {{1, 0.3f + 0.5f * kSeamWeightTolerance}, {0, 0.7f}},
                                {{2, 1.0f}},
                                {{0, 1.0f}}});
  const Welding welded = weldByPosition(p, 1e-6f, &w);
  EXPECT_EQ(welded.weldedCount, 3u);
  EXPECT_EQ(welded.toWelded, (std::vector<uint32_t>{0, 1, 0, 1, 2}));
  // Without weights the four are one vertex.
  EXPECT_EQ(weldByPosition(p, 1e-6f).toWelded, (std::vector<uint32_t>{0, 0, 0, 0, 1}));
}

TEST(Weld, SkinsThatDifferPastTheToleranceStayApart) {
  const std::vector<glm::vec3> p = {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}};
  const SparseWeights w =
      rows({{{0, 0.5f}, {1, 0.5f}},
            {{0, 0.5f - 2.0f * kSeamWeightTolerance}, {1, 0.5f + 2.0f * kSeamWeightTolerance}},
            {{0, 0.5f}, {1, 0.5f}, {2, 2.0f * kSeamWeightTolerance}}});
  EXPECT_EQ(weldByPosition(p, 1e-6f, &w).toWelded, (std::vector<uint32_t>{0, 1, 2}));
}

}  // namespace
}  // namespace isoskin
