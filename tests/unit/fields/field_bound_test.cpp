#include "isoskin/fields/field_bound.h"

#include <cmath>
#include <vector>

#include <gtest/gtest.h>

namespace isoskin {
namespace {

// The bound of the samples of a cylinder of radius 1 along z in [0, 4].
FieldBound cylinderBound(double margin) {
  std::vector<glm::dvec3> pts;
  for (int k = 0; k <= 8; ++k)
    for (int a = 0; a < 12; ++a) {
      const double t = a * 2.0 * 3.14159265358979 / 12.0;
      pts.emplace_back(std::cos(t), std::sin(t), 0.5 * k);
    }
  return boundOfSamples(pts, margin);
}

TEST(FieldBound, BoundOfSamplesHoldsTheSamplesWithTheMargin) {
  const FieldBound b = cylinderBound(0.25);
  EXPECT_DOUBLE_EQ(b.z0, 0.0);
  EXPECT_DOUBLE_EQ(b.z1, 4.0);
  EXPECT_NEAR(b.radius, 1.25, 1e-12);
  EXPECT_NEAR(b.boxMin.x, -1.25, 1e-12);
  EXPECT_NEAR(b.boxMax.z, 4.25, 1e-12);
}

TEST(FieldBound, DistanceIsExactOutsideAndNegativeInside) {
  const FieldBound b = cylinderBound(0.25);
  glm::dvec3 g;
  // Radially outside the capsule (inside the box's z range, the capsule is the nearer limit).
  EXPECT_NEAR(boundDistance(b, {0.0, 1.0, 2.0}, g), -0.25, 1e-12);
  EXPECT_NEAR(g.y, 1.0, 1e-12);
  // Beyond the end the box face z = 4.25 is the tighter limit (the capsule's round end reaches
  // z = 5.25); off the axis near the box's edges the capsule is.
  EXPECT_NEAR(boundDistance(b, {0.0, 0.0, 5.0}, g), 0.75, 1e-12);
  EXPECT_NEAR(g.z, 1.0, 1e-12);
  EXPECT_NEAR(boundDistance(b, {1.2, 1.2, 2.0}, g), std::hypot(1.2, 1.2) - 1.25, 1e-12);
  EXPECT_LT(boundDistance(b, {0.0, 0.0, 2.0}, g), -1.0);
  EXPECT_NEAR(glm::length(g), 1.0, 1e-12);
}

TEST(FieldBound, BoundedDistanceIsTheHrbfAwayFromTheBoundAndC1AtIt) {
  const FieldBound b = cylinderBound(0.25);
  const double blend = 0.1;
  glm::dvec3 g;
  // Well inside: d wins and is returned unchanged with its gradient.
  const glm::dvec3 gd(0.3, -0.2, 0.9);
  EXPECT_DOUBLE_EQ(boundedDistance(b, {0.5, 0.0, 2.0}, -0.4, gd, blend, g), -0.4);
  EXPECT_EQ(g, gd);
  // A phantom: the HRBF says "deep inside" far from the samples; the bound wins there.
  const double far = boundedDistance(b, {3.0, 0.0, 2.0}, -1.0, gd, blend, g);
  EXPECT_NEAR(far, 3.0 - 1.25, 1e-12);
  EXPECT_NEAR(g.x, 1.0, 1e-12);
  // Across the seam d = s (s = 0.25 at x = 1.5): value and gradient are continuous (finite
  // differences of the value match the returned gradient).
  const glm::dvec3 dir(1.0, 0.0, 0.0);
  auto value = [&](double x) {
    glm::dvec3 q(x, 0.0, 2.0), gq;
    const double d = 0.25 + 0.5 * (1.5 - x);  // a field that decreases outward, d = s at 1.5
    return boundedDistance(b, q, d, -0.5 * dir, blend, gq);
  };
  for (double x = 1.40; x <= 1.60; x += 0.01) {
    glm::dvec3 q(x, 0.0, 2.0), gq;
    boundedDistance(b, q, 0.25 + 0.5 * (1.5 - x), -0.5 * dir, blend, gq);
    const double h = 1e-6;
    EXPECT_NEAR((value(x + h) - value(x - h)) / (2 * h), gq.x, 1e-5) << x;
  }
  EXPECT_GE(value(1.5), 0.25);  // the smooth maximum never undercuts either argument
}

}  // namespace
}  // namespace isoskin
