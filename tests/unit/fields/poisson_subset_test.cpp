#include "isoskin/fields/poisson_subset.h"

#include <cmath>

#include <gtest/gtest.h>

namespace isoskin {
namespace {

// A 40 x 40 grid of points on a cylinder of radius 1 and length 4.
std::vector<glm::dvec3> cylinder() {
  std::vector<glm::dvec3> p;
  for (int i = 0; i < 40; ++i)
    for (int k = 0; k < 40; ++k) {
      const double a = 2.0 * M_PI * k / 40.0;
      p.emplace_back(std::cos(a), std::sin(a), 0.1 * i);
    }
  return p;
}

double minimumDistance(const std::vector<glm::dvec3>& p, const std::vector<size_t>& idx) {
  double best = 1e300;
  for (size_t a = 0; a < idx.size(); ++a)
    for (size_t b = a + 1; b < idx.size(); ++b)
      best = std::min(best, glm::distance(p[idx[a]], p[idx[b]]));
  return best;
}

TEST(PoissonSubset, HitsTheTargetAndSpreadsThePoints) {
  const std::vector<glm::dvec3> p = cylinder();
  const std::vector<size_t> s = poissonDiskSubset(p, 50);
  EXPECT_GE(s.size(), 50u);
  EXPECT_LE(s.size(), 56u);
  // 50 disks over the area 8 pi: the spacing of a hexagonal packing is about 0.76; a random
  // subset of 50 would have neighbours at grid spacing (0.1).
  const double spacing = minimumDistance(p, s);
  std::printf("poisson subset: %zu points, minimum distance %.3f\n", s.size(), spacing);
  EXPECT_GT(spacing, 0.4);
  for (size_t i = 1; i < s.size(); ++i)
    EXPECT_LT(s[i - 1], s[i]);
}

TEST(PoissonSubset, IsDeterministicAndKeepsSmallSets) {
  const std::vector<glm::dvec3> p = cylinder();
  EXPECT_EQ(poissonDiskSubset(p, 30), poissonDiskSubset(p, 30));
  EXPECT_NE(poissonDiskSubset(p, 30, 1), poissonDiskSubset(p, 30, 2));
  const std::vector<glm::dvec3> few(p.begin(), p.begin() + 10);
  EXPECT_EQ(poissonDiskSubset(few, 50).size(), 10u);
  EXPECT_TRUE(poissonDiskSubset(p, 0).empty());
  // Coincident points cannot be spread: one of them is kept.
  const std::vector<glm::dvec3> same(100, glm::dvec3(1.0, 2.0, 3.0));
  EXPECT_EQ(poissonDiskSubset(same, 10), std::vector<size_t>{0});
  std::vector<glm::dvec3> doubled = few;
  doubled.insert(doubled.end(), few.begin(), few.end());
  EXPECT_EQ(poissonDiskSubset(doubled, 50).size(), 10u);
}

}  // namespace
}  // namespace isoskin
