#pragma once
// HRBF samples per bone (DESIGN.md "Samples"): the welded rest vertices partitioned by dominant
// weight, culled near the joints with the parameter h, thinned to a Poisson-disk subset (or all
// kept, as the seed did), plus end-cap samples that close each bone's piece.

#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "isoskin/base/params.h"
#include "isoskin/fields/bones.h"
#include "isoskin/rig/rig.h"

namespace isoskin {

struct BoneSamples {
  Bone bone;
  /// Sample positions, model rest frame: the vertex centres first, then the end caps.
  std::vector<glm::dvec3> points;
  /// Unit outward normals, one per point (end caps: -axis at the start, +axis at the end; a cap
  /// lies on the axis SamplingParams::capOffset x farthest beyond where the bone's vertices end).
  std::vector<glm::dvec3> normals;
  size_t endCaps = 0;
  /// Welded ids of the vertices this bone dominates, of those the culling removed, and of those
  /// that became centres (points[0 .. centres.size())).
  std::vector<uint32_t> vertices;
  std::vector<uint32_t> culled;
  std::vector<uint32_t> centres;
  /// Largest distance from the bone segment to a vertex centre (model units): r's default.
  double farthest = 0.0;
  /// True when culling left fewer than SamplingParams::minSamples and all vertices were used.
  bool cullingSkipped = false;
};

/// Vertices per bone below which a bone gets no field: fewer than this cannot describe a
/// closed piece, so such vertices are left to the neighbouring bones' fields.
constexpr size_t kMinBoneVertices = 4;

/// Samples for every bone of computeBones(rig) that carries at least kMinBoneVertices welded
/// vertices. What was repaired or skipped is appended to `warnings` (bones without a field,
/// culling fallbacks, large `all`-mode bones, inward-wound meshes whose normals were flipped).
/// Deterministic.
std::vector<BoneSamples> selectSamples(const Rig& rig, const SamplingParams& params,
                                       std::vector<std::string>& warnings);

}  // namespace isoskin
