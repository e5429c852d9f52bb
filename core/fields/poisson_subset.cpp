#include "isoskin/fields/poisson_subset.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>
#include <unordered_map>

namespace isoskin {
namespace {

// Greedy dart throwing: keeps a point when no kept point lies within `radius`. A hash grid of
// cell size `radius` limits each test to the 27 neighbouring cells.
std::vector<size_t> throwDarts(const std::vector<glm::dvec3>& points,
                               const std::vector<size_t>& order, double radius) {
  std::vector<size_t> kept;
  std::unordered_map<int64_t, std::vector<size_t>> grid;
  const auto cellOf = [radius](const glm::dvec3& p) {
    return glm::i64vec3(glm::floor(p / radius));
  };
  const auto key = [](const glm::i64vec3& c) {
    return (c.x & 0x1FFFFF) | ((c.y & 0x1FFFFF) << 21) | ((c.z & 0x1FFFFF) << 42);
  };
  const double r2 = radius * radius;
  for (size_t i : order) {
    const glm::i64vec3 c = cellOf(points[i]);
    bool free = true;
    for (int64_t dz = -1; dz <= 1 && free; ++dz)
      for (int64_t dy = -1; dy <= 1 && free; ++dy)
        for (int64_t dx = -1; dx <= 1 && free; ++dx) {
          const auto it = grid.find(key(c + glm::i64vec3(dx, dy, dz)));
          if (it == grid.end()) continue;
          for (size_t j : it->second) {
            const glm::dvec3 d = points[i] - points[j];
            if (glm::dot(d, d) < r2) {
              free = false;
              break;
            }
          }
        }
    if (!free) continue;
    kept.push_back(i);
    grid[key(c)].push_back(i);
  }
  return kept;
}

}  // namespace

std::vector<size_t> poissonDiskSubset(const std::vector<glm::dvec3>& points, size_t target,
                                      uint32_t seed) {
  std::vector<size_t> order(points.size());
  std::iota(order.begin(), order.end(), size_t{0});
  if (points.empty() || target == 0) return {};
  // Fisher-Yates on raw mt19937 output: std::shuffle's distribution is implementation-defined.
  std::mt19937 random(seed);
  for (size_t i = order.size() - 1; i > 0; --i)
    std::swap(order[i], order[random() % (i + 1)]);

  glm::dvec3 lo(points.front()), hi(points.front());
  for (const glm::dvec3& p : points) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  const double extent = glm::length(hi - lo);
  if (!(extent > 0.0)) return {0};  // all coincide: one of them
  // Coincident points are never both kept (a radius of 1e-9 of the extent merges them).
  double small = 1e-9 * extent, large = extent;  // counts: the distinct points, and 1
  std::vector<size_t> best = throwDarts(points, order, small);
  for (int iteration = 0; iteration < 40 && best.size() > target; ++iteration) {
    const double radius = 0.5 * (small + large);
    if (radius <= 0.0) break;
    std::vector<size_t> kept = throwDarts(points, order, radius);
    if (kept.size() >= target) {
      small = radius;
      best = std::move(kept);
    } else {
      large = radius;
    }
  }
  std::sort(best.begin(), best.end());
  return best;
}

}  // namespace isoskin
