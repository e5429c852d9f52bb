#include "isoskin/rig/subdivide.h"

#include <algorithm>
#include <cstdint>
#include <unordered_map>
#include <utility>

#include "isoskin/rig/rest_mesh.h"

namespace isoskin {
namespace {

/// Appends the row of vertex v of `from` to `to`, scaled by s, merging joints already present
/// in the row being built (which starts at to.joints[begin]).
void addRow(const SparseWeights& from, size_t v, float s, SparseWeights& to, size_t begin) {
  for (uint32_t k = from.offsets[v]; k < from.offsets[v + 1]; ++k) {
    const uint32_t j = from.joints[k];
    const float w = s * from.weights[k];
    bool merged = false;
    for (size_t q = begin; q < to.joints.size(); ++q)
      if (to.joints[q] == j) {
        to.weights[q] += w;
        merged = true;
        break;
      }
    if (!merged) {
      to.joints.push_back(j);
      to.weights.push_back(w);
    }
  }
}

}  // namespace

Rig subdivideRig(const Rig& rig) {
  Rig out;
  out.name = rig.name;
  out.sourcePath = rig.sourcePath;
  out.nodes = rig.nodes;
  out.joints = rig.joints;
  out.clips = rig.clips;

  // Rigs built in code may have no mesh list: treat them as one mesh.
  std::vector<SourceMesh> meshes = rig.meshes;
  if (meshes.empty()) {
    SourceMesh all;
    all.name = rig.name;
    all.vertexCount = static_cast<uint32_t>(rig.vertexCount());
    all.triangleCount = static_cast<uint32_t>(rig.triangles.size());
    meshes.push_back(all);
  }

  const SparseWeights& w = rig.weights;
  out.weights.offsets.assign(1, 0);
  auto copyVertex = [&](uint32_t v) {
    out.restPositions.push_back(rig.restPositions[v]);
    const size_t begin = out.weights.joints.size();
    addRow(w, v, 1.0f, out.weights, begin);
    out.weights.offsets.push_back(static_cast<uint32_t>(out.weights.joints.size()));
  };

  for (const SourceMesh& mesh : meshes) {
    SourceMesh m = mesh;
    m.firstVertex = static_cast<uint32_t>(out.restPositions.size());
    m.firstTriangle = static_cast<uint32_t>(out.triangles.size());
    // The mesh's own vertices first, then its midpoints.
    std::unordered_map<uint32_t, uint32_t> newId;  // original vertex -> id in `out`
    auto vertexId = [&](uint32_t v) {
      auto [it, inserted] = newId.emplace(v, 0u);
      if (inserted) {
        it->second = static_cast<uint32_t>(out.restPositions.size());
        copyVertex(v);
      }
      return it->second;
    };
    for (uint32_t v = mesh.firstVertex; v < mesh.firstVertex + mesh.vertexCount; ++v)
      vertexId(v);
    std::unordered_map<uint64_t, uint32_t> midpoint;  // (lo, hi) original ids -> id in `out`
    auto mid = [&](uint32_t a, uint32_t b) {
      const uint64_t key = (static_cast<uint64_t>(std::min(a, b)) << 32) | std::max(a, b);
      auto [it, inserted] = midpoint.emplace(key, 0u);
      if (inserted) {
        it->second = static_cast<uint32_t>(out.restPositions.size());
        // 0.5 (a + b) is the same bits for (a, b) and (b, a): seam duplicates weld again.
        out.restPositions.push_back(0.5f * (rig.restPositions[a] + rig.restPositions[b]));
        const size_t begin = out.weights.joints.size();
        addRow(w, std::min(a, b), 0.5f, out.weights, begin);
        addRow(w, std::max(a, b), 0.5f, out.weights, begin);
        out.weights.offsets.push_back(static_cast<uint32_t>(out.weights.joints.size()));
      }
      return it->second;
    };
    for (uint32_t t = mesh.firstTriangle; t < mesh.firstTriangle + mesh.triangleCount; ++t) {
      const glm::uvec3 tri = rig.triangles[t];
      const uint32_t a = vertexId(tri.x), b = vertexId(tri.y), c = vertexId(tri.z);
      const uint32_t ab = mid(tri.x, tri.y), bc = mid(tri.y, tri.z), ca = mid(tri.z, tri.x);
      out.triangles.emplace_back(a, ab, ca);
      out.triangles.emplace_back(ab, b, bc);
      out.triangles.emplace_back(ca, bc, c);
      out.triangles.emplace_back(ab, bc, ca);
    }
    m.vertexCount = static_cast<uint32_t>(out.restPositions.size()) - m.firstVertex;
    m.triangleCount = static_cast<uint32_t>(out.triangles.size()) - m.firstTriangle;
    if (!rig.meshes.empty()) out.meshes.push_back(m);
  }
  std::vector<std::string> known;  // the input's problems, reported when it was loaded
  weldAndBuildMesh(out, known);
  return out;
}

}  // namespace isoskin
