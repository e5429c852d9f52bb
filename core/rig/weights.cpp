#include "isoskin/rig/weights.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace isoskin {

WeightRepair normaliseWeights(SparseWeights& w) {
  WeightRepair repair;
  SparseWeights out;
  out.joints.reserve(w.joints.size());
  out.weights.reserve(w.weights.size());
  const size_t n = w.vertexCount();
  out.offsets.reserve(n + 1);
  std::vector<std::pair<uint32_t, float>> row;
  for (size_t v = 0; v < n; ++v) {
    row.clear();
    for (uint32_t k = w.offsets[v]; k < w.offsets[v + 1]; ++k) {
      if (!(w.weights[k] > 0.0f)) {
        ++repair.droppedNonPositive;
        continue;
      }
      row.emplace_back(w.joints[k], w.weights[k]);
    }
    std::sort(row.begin(), row.end());
    // Merge repeated joints (some exporters split one influence in two).
    size_t m = 0;
    for (size_t i = 0; i < row.size(); ++i) {
      if (m > 0 && row[m - 1].first == row[i].first)
        row[m - 1].second += row[i].second;
      else
        row[m++] = row[i];
    }
    row.resize(m);
    const double sum = std::accumulate(row.begin(), row.end(), 0.0,
                                       [](double s, const auto& e) { return s + e.second; });
    if (row.empty()) {
      if (repair.verticesWithoutWeight++ == 0) repair.firstVertexWithoutWeight = v;
    } else {
      repair.lowestSum = std::min(repair.lowestSum, static_cast<float>(sum));
      if (std::abs(sum - 1.0) > 1e-4) ++repair.renormalised;
    }
    for (const auto& [joint, weight] : row) {
      out.joints.push_back(joint);
      out.weights.push_back(static_cast<float>(weight / sum));
    }
    out.offsets.push_back(static_cast<uint32_t>(out.joints.size()));
  }
  w = std::move(out);
  return repair;
}

}  // namespace isoskin
