#include "isoskin/implicit/mean_value_weights.h"

#include <cmath>

#include <gtest/gtest.h>

#include "isoskin/rig/default_rig.h"
#include "isoskin/rig/rest_mesh.h"
#include "isoskin/rig/weld.h"

namespace isoskin {
namespace {

constexpr double kPi = 3.14159265358979323846;

// A star-shaped, irregular polygon around the origin.
std::vector<glm::dvec2> starPolygon() {
  std::vector<glm::dvec2> poly;
  const double radii[] = {1.0, 0.6, 1.3, 0.9, 0.7, 1.1, 0.8};
  for (int i = 0; i < 7; ++i) {
    const double a = 2.0 * kPi * (i + 0.3 * (i % 2)) / 7.0;
    poly.emplace_back(radii[i] * std::cos(a), radii[i] * std::sin(a));
  }
  return poly;
}

TEST(MeanValueWeights, LinearPrecisionInAPolygon) {
  const std::vector<glm::dvec2> poly = starPolygon();
  for (const glm::dvec2 x : {glm::dvec2(0.0), glm::dvec2(0.2, -0.1), glm::dvec2(-0.3, 0.25)}) {
    const std::vector<double> w = meanValueCoordinates(poly, x);
    ASSERT_EQ(w.size(), poly.size());
    glm::dvec2 sum(0.0);
    double total = 0.0;
    for (size_t i = 0; i < w.size(); ++i) {
      EXPECT_GT(w[i], 0.0);
      sum += w[i] * poly[i];
      total += w[i];
    }
    EXPECT_NEAR(total, 1.0, 1e-12);
    EXPECT_NEAR(sum.x, x.x, 1e-12);
    EXPECT_NEAR(sum.y, x.y, 1e-12);
  }
  // Clockwise order gives the same weights.
  std::vector<glm::dvec2> reversed(poly.rbegin(), poly.rend());
  const std::vector<double> w = meanValueCoordinates(poly, {0.1, 0.1});
  const std::vector<double> r = meanValueCoordinates(reversed, {0.1, 0.1});
  for (size_t i = 0; i < w.size(); ++i)
    EXPECT_NEAR(w[i], r[w.size() - 1 - i], 1e-12);
  // On a vertex: uniform, finite.
  for (double wi : meanValueCoordinates(poly, poly[2]))
    EXPECT_NEAR(wi, 1.0 / 7.0, 1e-12);
}

// A planar fan in 3D, tilted: the ring weights reproduce the centre (the relaxation's fixed
// point at rest), and a boundary vertex gets uniform weights.
TEST(MeanValueWeights, PlanarOneRingReproducesItsCentre) {
  const glm::dvec3 n = glm::normalize(glm::dvec3(0.3, -0.4, 1.0));
  const glm::dvec3 t1 = glm::normalize(glm::cross(n, glm::dvec3(1, 0, 0)));
  const glm::dvec3 t2 = glm::cross(n, t1);
  const glm::dvec3 centre(0.5, 2.0, -1.0);
  std::vector<glm::dvec3> pos{centre + 0.1 * t1 - 0.05 * t2};
  const glm::dvec3 v0 = pos[0];
  for (const glm::dvec2& q : starPolygon())
    pos.push_back(centre + q.x * t1 + q.y * t2);
  Rig fan;  // the topology; the weights use the double positions
  fan.restPositions.assign(pos.begin(), pos.end());
  for (uint32_t i = 0; i < 7; ++i)
    fan.triangles.emplace_back(0, 1 + i, 1 + (i + 1) % 7);
  fan.welding = weldByPosition(fan.restPositions, 0.0f);
  const OneRingWeights rw =
      meanValueWeights(*restMeshOf(fan), pos, std::vector<glm::dvec3>(pos.size(), n));
  ASSERT_TRUE(rw.closedFan[0]);
  glm::dvec3 sum(0.0);
  for (uint32_t k = rw.offsets[0]; k < rw.offsets[1]; ++k)
    sum += rw.weights[k] * pos[rw.ids[k]];
  EXPECT_LT(glm::length(sum - v0), 1e-12);
  // Vertex 1 is on the fan's boundary: uniform over its neighbours 0, 2 and 7.
  EXPECT_FALSE(rw.closedFan[1]);
  ASSERT_EQ(rw.offsets[2] - rw.offsets[1], 3u);
  EXPECT_EQ(rw.ids[rw.offsets[1]], 0u);
  for (uint32_t k = rw.offsets[1]; k < rw.offsets[2]; ++k)
    EXPECT_NEAR(rw.weights[k], 1.0 / 3, 1e-15);
}

TEST(MeanValueWeights, ArmRingsAreClosedFans) {
  const Rig arm = makeArmRig();
  std::vector<glm::dvec3> pos(arm.restPositions.begin(), arm.restPositions.end());
  std::vector<glm::dvec3> normals;
  for (const glm::dvec3& p : pos)
    normals.push_back(glm::length(glm::dvec2(p)) > 0.5 ? glm::normalize(glm::dvec3(p.x, p.y, 0))
                                                       : glm::dvec3(0, 0, p.z > 5 ? 1 : -1));
  const OneRingWeights rw = meanValueWeights(*restMeshOf(arm), pos, normals);
  ASSERT_EQ(rw.vertexCount(), arm.vertexCount());
  for (size_t v = 0; v < rw.vertexCount(); ++v) {
    EXPECT_TRUE(rw.closedFan[v]) << v;
    double total = 0.0;
    for (uint32_t k = rw.offsets[v]; k < rw.offsets[v + 1]; ++k) {
      EXPECT_GE(rw.weights[k], 0.0);
      total += rw.weights[k];
    }
    EXPECT_NEAR(total, 1.0, 1e-12);
  }
  // A ring vertex of the side has 6 neighbours, a cap centre 32.
  EXPECT_EQ(rw.offsets[40 * 32 + 1] - rw.offsets[40 * 32], 6u);
  EXPECT_EQ(rw.offsets[81 * 32 + 1] - rw.offsets[81 * 32], 32u);
}

}  // namespace
}  // namespace isoskin
