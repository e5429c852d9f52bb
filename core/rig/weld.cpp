#include "isoskin/rig/weld.h"

#include <cmath>
#include <unordered_map>

namespace isoskin {
namespace {

struct CellHash {
  size_t operator()(const glm::i64vec3& c) const {
    // Unsigned: the products wrap instead of overflowing.
    const auto u = [](int64_t v) { return static_cast<uint64_t>(v); };
    return static_cast<size_t>(u(c.x) * 73856093ULL ^ u(c.y) * 19349663ULL ^ u(c.z) * 83492791ULL);
  }
};

}  // namespace

Welding weldByPosition(const std::vector<glm::vec3>& positions, float tolerance) {
  // Quantise to cells of the tolerance: identical positions always share a cell; positions
  // closer than the tolerance but across a cell border stay apart, which is harmless here.
  const double cell = tolerance > 0.0f ? tolerance : 1e-12;
  std::unordered_map<glm::i64vec3, uint32_t, CellHash> firstInCell;
  firstInCell.reserve(positions.size());
  Welding w;
  w.toWelded.resize(positions.size());
  for (size_t i = 0; i < positions.size(); ++i) {
    const glm::dvec3 p(positions[i]);
    const glm::i64vec3 key(std::llround(p.x / cell), std::llround(p.y / cell),
                           std::llround(p.z / cell));
    const auto [it, inserted] = firstInCell.emplace(key, w.weldedCount);
    if (inserted) ++w.weldedCount;
    w.toWelded[i] = it->second;
  }
  return w;
}

}  // namespace isoskin
