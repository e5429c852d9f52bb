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

/// Whether vertices a and b have the same influences, each weight within the tolerance (rows
/// in any joint order, repeated joints summed).
bool sameSkin(const SparseWeights& w, size_t a, size_t b) {
  auto weightOf = [&](size_t v, uint32_t joint) {
    float s = 0.0f;
    for (uint32_t k = w.offsets[v]; k < w.offsets[v + 1]; ++k)
      if (w.joints[k] == joint) s += w.weights[k];
    return s;
  };
  for (const auto& [v, u] : {std::pair<size_t, size_t>{a, b}, std::pair<size_t, size_t>{b, a}})
    for (uint32_t k = w.offsets[v]; k < w.offsets[v + 1]; ++k)
      if (std::abs(weightOf(v, w.joints[k]) - weightOf(u, w.joints[k])) > kSeamWeightTolerance)
        return false;
  return true;
}

}  // namespace

Welding weldByPosition(const std::vector<glm::vec3>& positions, float tolerance,
                       const SparseWeights* weights) {
  // Quantise to cells of the tolerance: identical positions always share a cell; positions
  // closer than the tolerance but across a cell border stay apart, which is harmless here.
  const double cell = tolerance > 0.0f ? tolerance : 1e-12;
  std::unordered_map<glm::i64vec3, uint32_t, CellHash> firstInCell;
  firstInCell.reserve(positions.size());
  // Per welded vertex: its first position, and the next welded vertex of its cell (or none).
  std::vector<uint32_t> first, nextInCell;
  constexpr uint32_t kNone = ~0u;
  Welding w;
  w.toWelded.resize(positions.size());
  for (size_t i = 0; i < positions.size(); ++i) {
    const glm::dvec3 p(positions[i]);
    const glm::i64vec3 key(std::llround(p.x / cell), std::llround(p.y / cell),
                           std::llround(p.z / cell));
    auto [it, inserted] = firstInCell.emplace(key, w.weldedCount);
    uint32_t id = it->second;
    if (!inserted && weights) {
      uint32_t last = id;
      while (id != kNone && !sameSkin(*weights, first[id], i)) {
        last = id;
        id = nextInCell[id];
      }
      if (id == kNone) {
        nextInCell[last] = w.weldedCount;
        inserted = true;
      }
    }
    if (inserted) {
      id = w.weldedCount++;
      first.push_back(static_cast<uint32_t>(i));
      nextInCell.push_back(kNone);
    }
    w.toWelded[i] = id;
  }
  return w;
}

}  // namespace isoskin
