#include "isoskin/implicit/displacement_smoothing.h"

#include <gtest/gtest.h>

namespace isoskin {
namespace {

// A path 0 - 1 - 2 - 3 - 4 as one-rings.
VertexRows path(size_t n) {
  VertexRows rows;
  for (size_t v = 0; v < n; ++v) {
    if (v > 0) rows.ids.push_back(uint32_t(v - 1));
    if (v + 1 < n) rows.ids.push_back(uint32_t(v + 1));
    rows.offsets.push_back(uint32_t(rows.ids.size()));
  }
  return rows;
}

TEST(DisplacementSmoothing, ConfidenceScalesAndRoundsAverageWithTheRing) {
  const VertexRows rows = path(5);
  const std::vector<glm::dvec3> base(5, glm::dvec3(1.0, 2.0, 3.0));
  std::vector<glm::dvec3> p = base;
  p[1] += glm::dvec3(0.0, 0.0, 4.0);
  p[2] += glm::dvec3(0.0, 0.0, 8.0);
  p[3] += glm::dvec3(0.0, 0.0, 4.0);
  std::vector<float> confidence(5, 1.0f);
  confidence[3] = 0.5f;
  const std::vector<bool> held(5, false);
  smoothDisplacements(rows, base, confidence, held, 1, p);
  // d = (0, 4, 8, 2, 0) after the confidence; vertices 0 and 4 are untouched (d = 0) and stay.
  EXPECT_EQ(p[0], base[0]);
  EXPECT_EQ(p[4], base[4]);
  EXPECT_DOUBLE_EQ(p[1].z - base[1].z, 0.5 * (4.0 + 0.5 * (0.0 + 8.0)));
  EXPECT_DOUBLE_EQ(p[2].z - base[2].z, 0.5 * (8.0 + 0.5 * (4.0 + 2.0)));
  EXPECT_DOUBLE_EQ(p[3].z - base[3].z, 0.5 * (2.0 + 0.5 * (8.0 + 0.0)));
  EXPECT_DOUBLE_EQ(p[2].x, base[2].x);
}

TEST(DisplacementSmoothing, HeldVerticesKeepTheirDisplacementAndZeroRoundsOnlyScale) {
  const VertexRows rows = path(3);
  const std::vector<glm::dvec3> base(3, glm::dvec3(0.0));
  std::vector<glm::dvec3> p = {glm::dvec3(1.0), glm::dvec3(3.0), glm::dvec3(5.0)};
  std::vector<bool> held = {false, true, false};
  smoothDisplacements(rows, base, {1.0f, 1.0f, 1.0f}, held, 3, p);
  EXPECT_EQ(p[1], glm::dvec3(3.0));  // a contact vertex stays on its side
  EXPECT_GT(p[0].x, 1.0);            // pulled toward the held neighbour
  std::vector<glm::dvec3> q = {glm::dvec3(1.0), glm::dvec3(3.0), glm::dvec3(5.0)};
  smoothDisplacements(rows, base, {0.0f, 0.5f, 1.0f}, {false, false, false}, 0, q);
  EXPECT_EQ(q[0], glm::dvec3(0.0));
  EXPECT_EQ(q[1], glm::dvec3(1.5));
  EXPECT_EQ(q[2], glm::dvec3(5.0));
}

TEST(DisplacementSmoothing, RefusesArraysOfAnotherSize) {
  const VertexRows rows = path(3);
  std::vector<glm::dvec3> p(3);
  EXPECT_THROW(
      smoothDisplacements(rows, std::vector<glm::dvec3>(2), {1, 1, 1}, {false, false, false}, 1, p),
      std::invalid_argument);
}

}  // namespace
}  // namespace isoskin
