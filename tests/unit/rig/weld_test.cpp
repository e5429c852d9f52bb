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

}  // namespace
}  // namespace isoskin
