#include "isoskin/implicit/fold_relaxation.h"

#include <algorithm>
#include <stdexcept>
#include <utility>

#include "isoskin/skinning/skinning.h"
#include "solve_monotone.h"

namespace isoskin {

FoldRelaxation::FoldRelaxation(const Rig& rig, const RestMesh& mesh)
    : FoldRelaxation(rig, mesh, NewCrossings(mesh)) {}

FoldRelaxation::FoldRelaxation(const Rig& rig, const RestMesh& mesh, NewCrossings crossings)
    : rig_(rig),
      representative_(mesh.representative),
      edges_(mesh),
      triangles_(mesh.triangles),
      neighbours_(mesh.neighbours),
      crossings_(std::move(crossings)) {
  restDetail_.resize(mesh.positions.size());
  for (size_t w = 0; w < restDetail_.size(); ++w) {
    const uint32_t b = neighbours_.offsets[w], e = neighbours_.offsets[w + 1];
    if (b == e) continue;
    glm::dvec3 mean(0.0);
    for (uint32_t k = b; k < e; ++k)
      mean += glm::dvec3(mesh.positions[neighbours_.ids[k]]);
    restDetail_[w] = glm::vec3(mean / static_cast<double>(e - b) - glm::dvec3(mesh.positions[w]));
  }
}

bool FoldRelaxation::near(const TrianglePair& pair, int span) {
  if (stamp_.size() != neighbours_.vertexCount()) stamp_.assign(neighbours_.vertexCount(), 0);
  if (++stampNow_ == 0) {  // wrapped (after 2^32 calls): old stamps would read as this call's
    std::fill(stamp_.begin(), stamp_.end(), 0);
    stampNow_ = 1;
  }
  const glm::uvec3& a = triangles_[pair.first];
  const glm::uvec3& b = triangles_[pair.second];
  std::vector<uint32_t>& front = front_;
  front.assign({a.x, a.y, a.z});
  for (const uint32_t w : front)
    stamp_[w] = stampNow_;
  std::vector<uint32_t>& grown = grown_;
  for (int ring = 0; ring < span && !front.empty(); ++ring) {
    grown.clear();
    for (const uint32_t w : front)
      for (uint32_t k = neighbours_.offsets[w]; k < neighbours_.offsets[w + 1]; ++k) {
        const uint32_t u = neighbours_.ids[k];
        if (stamp_[u] == stampNow_) continue;
        if (u == b.x || u == b.y || u == b.z) return true;
        stamp_[u] = stampNow_;
        grown.push_back(u);
      }
    front.swap(grown);
  }
  return false;
}

size_t FoldRelaxation::apply(const std::vector<glm::mat4>& skinning, int span, int rings,
                             int iterations, int rounds, double stretchLimit,
                             std::vector<glm::dvec3>& positions, std::vector<bool>& relaxed,
                             std::vector<TrianglePair>* crossing) {
  const size_t n = positions.size();
  if (relaxed.size() != n || neighbours_.vertexCount() != n)
    throw std::invalid_argument("FoldRelaxation::apply: one entry per welded vertex");
  if (skinning.size() != rig_.joints.size())
    throw std::invalid_argument("FoldRelaxation::apply: one skinning matrix per joint");
  const std::vector<glm::dvec3> input = positions;
  std::vector<glm::vec3> now(n);
  for (size_t w = 0; w < n; ++w)
    now[w] = glm::vec3(positions[w]);
  // Every crossing counts for the rule that the smoothing adds none; only folds are smoothed.
  std::vector<TrianglePair> pairs = crossings_.find(now, {});
  auto isFold = [&](const TrianglePair& p) { return near(p, span); };
  const size_t found = static_cast<size_t>(std::count_if(pairs.begin(), pairs.end(), isFold));
  const std::vector<TrianglePair> initial = pairs;
  std::vector<float> weight(n), next(n);
  std::vector<glm::dvec3> before(n), scratch(n), detail;
  std::vector<bool> tested(triangles_.size());
  for (int round = 0; round < rounds && !pairs.empty(); ++round) {
    std::fill(weight.begin(), weight.end(), 0.0f);
    size_t folded = 0;
    for (const TrianglePair& p : pairs) {
      if (!isFold(p)) continue;
      ++folded;
      for (const uint32_t t : {p.first, p.second})
        for (int k = 0; k < 3; ++k)
          weight[triangles_[t][k]] = 1.0f;
    }
    if (folded == 0) break;
    for (int ring = 0; ring < rings + round; ++ring) {
      for (size_t w = 0; w < n; ++w) {
        float m = weight[w];
        for (uint32_t k = neighbours_.offsets[w]; k < neighbours_.offsets[w + 1]; ++k)
          m = std::max(m, 0.5f * weight[neighbours_.ids[k]]);
        next[w] = m;
      }
      weight.swap(next);
    }
    before = positions;
    if (detail.empty()) {
      std::vector<BlendedTransform> transforms;
      dqsTransforms(rig_, skinning, transforms);
      detail.resize(n);
      for (size_t w = 0; w < n; ++w) {
        const BlendedTransform& t = transforms[representative_[w]];
        const glm::vec3 d = t.rigid ? restDetail_[w] : t.scaleShear * restDetail_[w];
        detail[w] = glm::dvec3(t.rotation * d);
      }
    }
    std::vector<uint32_t> active;  // the smoothing is local: its steps visit only these
    for (size_t w = 0; w < n; ++w)
      if (weight[w] > 0.0f && neighbours_.size(w) > 0) active.push_back(static_cast<uint32_t>(w));
    for (int it = 0; it < (iterations << round); ++it) {
      for (const uint32_t w : active) {
        const uint32_t b = neighbours_.offsets[w], e = neighbours_.offsets[w + 1];
        glm::dvec3 mean(0.0);
        for (uint32_t k = b; k < e; ++k)
          mean += positions[neighbours_.ids[k]];
        mean /= static_cast<double>(e - b);
        scratch[w] =
            positions[w] + 0.5 * static_cast<double>(weight[w]) * (mean - positions[w] - detail[w]);
      }
      for (const uint32_t w : active)
        positions[w] = scratch[w];
    }
    for (size_t t = 0; t < triangles_.size(); ++t) {
      const glm::uvec3& tri = triangles_[t];
      tested[t] = weight[tri.x] > 0.0f || weight[tri.y] > 0.0f || weight[tri.z] > 0.0f;
    }
    // What the smoothing made cross goes back, and stays back, until nothing new crosses.
    for (;;) {
      for (size_t w = 0; w < n; ++w)
        now[w] = glm::vec3(positions[w]);
      std::vector<TrianglePair> after = crossings_.find(now, tested);
      bool restored = false;
      for (const TrianglePair& p : after) {
        if (std::binary_search(pairs.begin(), pairs.end(), p)) continue;
        for (const uint32_t t : {p.first, p.second})
          for (int k = 0; k < 3; ++k) {
            const uint32_t w = triangles_[t][k];
            if (positions[w] == before[w]) continue;  // back already, and stays
            positions[w] = before[w];
            restored = true;
          }
      }
      if (!restored) {
        // The pairs of untested triangles did not move: only the tested ones are new.
        std::vector<TrianglePair> kept;
        for (const TrianglePair& p : pairs)
          if (!tested[p.first] && !tested[p.second]) kept.push_back(p);
        kept.insert(kept.end(), after.begin(), after.end());
        std::sort(kept.begin(), kept.end());
        kept.erase(std::unique(kept.begin(), kept.end()), kept.end());
        pairs.swap(kept);
        break;
      }
    }
  }
  // A piece of smoothing is kept only where it took every fold of it apart: a fold too deep to
  // come apart (a leg folded under a lying horse) would only lose volume to it.
  std::vector<int> cluster(n, -1);
  int clusters = 0;
  for (size_t seed = 0; seed < n; ++seed) {
    if (cluster[seed] >= 0 || positions[seed] == input[seed]) continue;
    std::vector<uint32_t> stack{static_cast<uint32_t>(seed)};
    cluster[seed] = clusters;
    while (!stack.empty()) {
      const uint32_t w = stack.back();
      stack.pop_back();
      for (uint32_t k = neighbours_.offsets[w]; k < neighbours_.offsets[w + 1]; ++k) {
        const uint32_t u = neighbours_.ids[k];
        if (cluster[u] < 0 && positions[u] != input[u]) {
          cluster[u] = clusters;
          stack.push_back(u);
        }
      }
    }
    ++clusters;
  }
  std::vector<bool> undo(static_cast<size_t>(clusters), false);
  auto touch = [&](const TrianglePair& p, auto&& f) {
    for (const uint32_t t : {p.first, p.second})
      for (int k = 0; k < 3; ++k)
        if (cluster[triangles_[t][k]] >= 0) f(static_cast<size_t>(cluster[triangles_[t][k]]));
  };
  // The fold's corners may have gone back while the rings around them stayed smoothed.
  for (const TrianglePair& p : pairs)
    if (isFold(p))
      for (const uint32_t t : {p.first, p.second})
        for (int k = 0; k < 3; ++k) {
          const uint32_t w = triangles_[t][k];
          if (cluster[w] >= 0) undo[static_cast<size_t>(cluster[w])] = true;
          for (uint32_t j = neighbours_.offsets[w]; j < neighbours_.offsets[w + 1]; ++j)
            if (cluster[neighbours_.ids[j]] >= 0)
              undo[static_cast<size_t>(cluster[neighbours_.ids[j]])] = true;
        }
  // Nor where it stretched or squeezed an edge past the limit: a fold smoothed apart at that
  // price is a spike.
  for (size_t w = 0; w < n; ++w)
    if (cluster[w] >= 0 && edges_.around(w, positions) > stretchLimit)
      undo[static_cast<size_t>(cluster[w])] = true;
  std::vector<bool> reverted(n);
  for (;;) {
    bool any = false;
    std::fill(reverted.begin(), reverted.end(), false);
    for (size_t w = 0; w < n; ++w)
      if (cluster[w] >= 0 && undo[static_cast<size_t>(cluster[w])]) {
        positions[w] = input[w];
        cluster[w] = -1;
        reverted[w] = true;
        any = true;
      }
    if (!any) break;
    // Taking a piece back can cross it with a piece kept: that one goes back too. (Before, the
    // crossings were among the initial ones; a new one has a triangle that went back.)
    for (size_t w = 0; w < n; ++w)
      now[w] = glm::vec3(positions[w]);
    for (size_t t = 0; t < triangles_.size(); ++t) {
      const glm::uvec3& tri = triangles_[t];
      tested[t] = reverted[tri.x] || reverted[tri.y] || reverted[tri.z];
    }
    for (const TrianglePair& p : crossings_.find(now, tested))
      if (!std::binary_search(initial.begin(), initial.end(), p))
        touch(p, [&](size_t c) { undo[c] = true; });
  }
  keepVolume(input, cluster, stretchLimit, positions);
  for (size_t w = 0; w < n; ++w)
    if (positions[w] != input[w]) relaxed[w] = true;
  if (crossing) *crossing = crossings_.stillCrossing(initial, input, positions);
  return found;
}

void FoldRelaxation::keepVolume(const std::vector<glm::dvec3>& input,
                                const std::vector<int>& cluster, double worst,
                                std::vector<glm::dvec3>& positions) {
  const size_t n = positions.size();
  const int clusters = cluster.empty() ? 0 : *std::max_element(cluster.begin(), cluster.end()) + 1;
  if (clusters <= 0) return;
  // A triangle's moved corners are one-ring neighbours, so of one piece; every triangle around
  // a moved vertex is in its piece's list.
  // The piece and its input share their border: the volume between them is the difference of
  // the signed volumes under the piece's triangles.
  std::vector<std::vector<glm::uvec3>> pieceTriangles(static_cast<size_t>(clusters));
  std::vector<bool> tested(triangles_.size(), false);
  for (size_t t = 0; t < triangles_.size(); ++t)
    for (int k = 0; k < 3; ++k)
      if (cluster[triangles_[t][k]] >= 0) {
        pieceTriangles[static_cast<size_t>(cluster[triangles_[t][k]])].push_back(triangles_[t]);
        tested[t] = true;
        break;
      }
  const std::vector<glm::dvec3> relaxed = positions;
  // Along the smoothed skin's normal, as far as the smoothing moved the vertex: the volume goes
  // back where it was taken, and nothing moves at the piece's border.
  std::vector<glm::dvec3> move(n, glm::dvec3(0.0));
  for (const std::vector<glm::uvec3>& tris : pieceTriangles)
    for (const glm::uvec3& c : tris) {
      const glm::dvec3 a = glm::cross(relaxed[c.y] - relaxed[c.x], relaxed[c.z] - relaxed[c.x]);
      for (int k = 0; k < 3; ++k)
        move[c[k]] += a;
    }
  for (size_t w = 0; w < n; ++w) {
    const double len = glm::length(move[w]);
    move[w] = cluster[w] < 0 || len == 0.0 ? glm::dvec3(0.0)
                                           : move[w] * (glm::length(relaxed[w] - input[w]) / len);
  }
  std::vector<glm::vec3> now(relaxed.begin(), relaxed.end());
  const std::vector<TrianglePair> kept =
      crossings_.find(now, tested);  // a subset of the initial ones
  // A vertex of a pair that the volume step makes cross (and the relaxed skin did not) stays
  // relaxed, and its piece finds its step again without it, until nothing new crosses.
  std::vector<bool> pending(pieceTriangles.size(), true);
  for (;;) {
    for (size_t c = 0; c < pieceTriangles.size(); ++c) {
      if (!pending[c]) continue;
      const std::vector<glm::uvec3>& tris = pieceTriangles[c];
      auto volumeAt = [&](double s) {
        for (const glm::uvec3& t : tris)
          for (int k = 0; k < 3; ++k)
            positions[t[k]] = relaxed[t[k]] + s * move[t[k]];
        return signedVolume(tris, positions);
      };
      const double goal = signedVolume(tris, input), start = signedVolume(tris, relaxed);
      // Out when the smoothing took volume, in when it gave some, at most by its own moves.
      const double end = start < goal ? 1.0 : -1.0;
      solveMonotone(volumeAt, 0.0, start, end, volumeAt(end), goal);
    }
    for (size_t w = 0; w < n; ++w)
      now[w] = glm::vec3(positions[w]);
    for (size_t t = 0; t < triangles_.size(); ++t) {
      const glm::uvec3& c = triangles_[t];
      tested[t] = positions[c.x] != relaxed[c.x] || positions[c.y] != relaxed[c.y] ||
                  positions[c.z] != relaxed[c.z];
    }
    std::fill(pending.begin(), pending.end(), false);
    bool any = false;
    auto pin = [&](uint32_t w) {
      if (cluster[w] < 0 || move[w] == glm::dvec3(0.0)) return;
      move[w] = glm::dvec3(0.0);
      positions[w] = relaxed[w];
      pending[static_cast<size_t>(cluster[w])] = any = true;
    };
    for (const TrianglePair& p : crossings_.find(now, tested)) {
      if (std::binary_search(kept.begin(), kept.end(), p)) continue;
      for (const uint32_t t : {p.first, p.second})
        for (int k = 0; k < 3; ++k)
          pin(triangles_[t][k]);
    }
    for (size_t w = 0; w < n; ++w)
      if (positions[w] != relaxed[w] && edges_.around(w, positions) > worst) {
        pin(static_cast<uint32_t>(w));
        for (uint32_t k = neighbours_.offsets[w]; k < neighbours_.offsets[w + 1]; ++k)
          pin(neighbours_.ids[k]);
      }
    if (!any) break;
  }
}

}  // namespace isoskin
