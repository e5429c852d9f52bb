#pragma once
// Skin that folds through itself is smoothed out of the fold (DESIGN.md "Do no harm"). Where a
// joint bends far, the base skinning folds a sheet of skin into itself (the back of a shoulder
// when the arm swings back, the inside of a knee) and the fields cannot undo it: the vertices
// lie deep inside their own bones' fields, where the gradient is flat and the march runs out of
// steps, and whatever it moves the intersection guard takes back. Delta Mush has no such fold,
// because it smooths. This stage smooths only where a piece of skin crosses itself, and keeps
// each smoothing only as far as it adds no crossing.

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "isoskin/implicit/new_crossings.h"
#include "isoskin/implicit/rest_edges.h"
#include "isoskin/quality/triangle_bvh.h"
#include "isoskin/rig/rest_mesh.h"
#include "isoskin/rig/rig.h"

namespace isoskin {

class FoldRelaxation {
 public:
  /// Keeps the welded triangles of `mesh`, the one-rings, the rest one-ring details and a
  /// finder of the pairs that cross where they did not at rest (pairs crossing at rest are the
  /// model's, never a fold; `crossings` when given, built for the same mesh, else one of its
  /// own). `rig` is kept by reference and must outlive the relaxation.
  FoldRelaxation(const Rig& rig, const RestMesh& mesh);
  FoldRelaxation(const Rig& rig, const RestMesh& mesh, NewCrossings crossings);

  /// One entry per welded vertex in `positions` and `relaxed` (posed, model frame); one
  /// skinning matrix per joint (pose.h). A fold is a pair of triangles that share no welded
  /// vertex, lie within `span` edges of each other on the mesh (so of one piece), intersect at
  /// `positions` (trianglesIntersect on float positions, as the quality metrics test) and did
  /// not at rest. In up to `rounds` rounds, while folds are left: the vertices of the folded
  /// triangles get weight w = 1, spread `rings` rings out at half per ring (round k: rings + k),
  /// and iterations x 2^k Jacobi steps of p += w/2 (mean of the one-ring - p - R d) smooth them,
  /// d the vertex's rest one-ring mean minus itself and R its DQS transform's linear part (so
  /// the fixed point is the rest shape moved rigidly, and a limb does not shrink); then every
  /// vertex of a pair the smoothing made cross (any pair, folds or not, that did not cross
  /// before it) goes back to where the round found it and stays, until no such pair is left.
  /// Last, each connected piece of moved vertices in which, or next to which, a fold is left, or
  /// with an edge distortion |l / l0 - 1| over `stretchLimit` (RestEdges), goes back to `positions`
  /// as given (and any piece that this makes cross, too), and each piece kept gets back the volume
  /// its smoothing took (keepVolume, under the same edge bound). So the crossings after are a
  /// subset of those before. Sets relaxed[w] to true for the vertices it moved (and leaves the
  /// other entries as they were); returns the number of folds it found at the start. With
  /// `crossing`, fills it with the pairs that cross at `positions` after (sorted; folds or not),
  /// for the stage after it. Throws std::invalid_argument when a size does not match.
  size_t apply(const std::vector<glm::mat4>& skinning, int span, int rings, int iterations,
               int rounds, double stretchLimit, std::vector<glm::dvec3>& positions,
               std::vector<bool>& relaxed, std::vector<TrianglePair>* crossing = nullptr);

 private:
  /// The smoothing takes volume (the one-ring means pull a crease in): each kept piece of it
  /// (cluster[w] >= 0, one id per connected piece of moved vertices; -1 not moved) gives it
  /// back. Its vertices move by s m, m along the normal of the smoothed skin (area-weighted,
  /// model frame) as long as the smoothing moved the vertex from `input`, and s in [-1, 1] makes
  /// the volume between the piece and `input` 0 (divergence theorem over the piece's triangles,
  /// which share their border with `input`). A vertex of a pair this makes cross that did not
  /// at `positions` as given, or with an edge distortion over `worst` (and its neighbours),
  /// stays where it was, and its piece finds its s again.
  void keepVolume(const std::vector<glm::dvec3>& input, const std::vector<int>& cluster,
                  double worst, std::vector<glm::dvec3>& positions);

  /// Whether a corner of the pair's second triangle is within `span` edges of the first's.
  bool near(const TrianglePair& pair, int span);

  const Rig& rig_;
  std::vector<uint32_t> representative_;  // per welded vertex, its first file vertex
  RestEdges edges_;
  std::vector<glm::vec3> restDetail_;  // per welded vertex: one-ring mean - itself, at rest
  std::vector<glm::uvec3> triangles_;  // welded ids
  VertexRows neighbours_;              // welded one-rings
  std::vector<uint32_t> stamp_, front_, grown_;  // scratch of near()
  uint32_t stampNow_ = 0;
  NewCrossings crossings_;
};

}  // namespace isoskin
