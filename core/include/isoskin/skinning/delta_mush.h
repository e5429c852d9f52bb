#pragma once
// Delta Mush (Mancewicz, Derksen, Rijpkema, Wilson, "Delta Mush: smoothing deformations while
// preserving detail", DigiPro 2014), a comparison method for the quality metrics.
//
// Rest: smooth the rest mesh with `iterations` steps of uniform Laplacian smoothing on the
// welded topology (the rig's rest mesh, rest_mesh.h), p <- p + step (mean of the one-ring - p),
// and store each vertex's offset from its smoothed position (the "delta") in a local frame of
// the smoothed mesh: the area-weighted vertex normal, a tangent toward the first one-ring
// neighbour projected on the tangent plane, and their cross product. Per frame: skin with LBS,
// smooth the skinned mesh the same way, rebuild the frames on it and add the deltas back,
// rotated into them. Smoothing alone shrinks the mesh; the deltas put the detail (and the
// volume the smoothing took) back, so the rest pose is a fixed point. All work is on welded ids
// and scattered back to the file's vertices, so seam duplicates move identically.

#include <cstdint>
#include <memory>
#include <vector>

#include <glm/glm.hpp>

#include "isoskin/rig/rest_mesh.h"
#include "isoskin/rig/rig.h"
#include "isoskin/skinning/deformer.h"

namespace isoskin {

struct DeltaMushParams {
  /// Smoothing steps. 10 is Maya's deltaMush default; more spreads the smoothing over more
  /// rings (about sqrt(iterations * step) edges) at a linear cost.
  int iterations = 10;
  /// Laplacian step lambda in (0, 1]: each step moves a vertex this fraction of the way to
  /// the mean of its neighbours. 0.5 is Maya's default.
  float step = 0.5f;
};

/// `iterations` steps of uniform Laplacian smoothing with step `step` (Jacobi: each step reads
/// the previous one's positions, so the result does not depend on vertex order or threads).
/// Vertices without neighbours stay. `positions` has neighbours.vertexCount() entries (the rest
/// mesh's one-rings: RestMesh::neighbours).
void smoothUniform(const VertexRows& neighbours, int iterations, float step,
                   std::vector<glm::dvec3>& positions);

/// The Delta Mush deformer over LBS. Throws InputError for parameters out of range
/// (iterations < 0 or > 10000, step not in (0, 1]). The rig must outlive the deformer.
class DeltaMushDeformer : public Deformer {
 public:
  DeltaMushDeformer(const Rig& rig, const DeltaMushParams& params = {});
  std::string name() const override { return "deltamush"; }
  void deform(const Pose& pose, std::vector<glm::vec3>& out) override;

 private:
  /// Smooths welded positions in place and returns the local frames (columns: tangent,
  /// bitangent, normal) of the smoothed mesh.
  std::vector<glm::dmat3> smoothAndFrame(std::vector<glm::dvec3>& welded) const;

  const Rig& rig_;
  DeltaMushParams params_;
  std::shared_ptr<const RestMesh> mesh_;  // welded triangles, one-rings, representatives
  std::vector<glm::dvec3> deltas_;        // per welded id, in its rest frame
  std::vector<glm::vec3> skinned_;        // scratch
};

}  // namespace isoskin
