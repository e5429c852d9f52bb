#pragma once
// Quality metrics of a deformed mesh, computed the same way for every method (LBS, DQS, Delta
// Mush, implicit skinning): enclosed volume relative to rest, self-intersecting triangle pairs
// that are new since rest, edge-length distortion, displacement from a reference (LBS), and
// over a sequence, the jitter: how far the skin departs from moving smoothly between frames.
//
// Inputs are posed positions in the model frame (rig.h), one per rest position in the file's
// order; the geometry is the rig's triangles over those positions and the topology is the
// welded one (Rig::welding), so vertices duplicated for seams count as one. Lengths and volumes
// are in model units (cubed for volumes); ratios are plain numbers (1 = as at rest).
//
// Use: QualityRest rest = makeQualityRest(rig); then measureQuality(rest, posed, lbs) per frame.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include <glm/glm.hpp>

#include "isoskin/base/progress.h"
#include "isoskin/quality/triangle_bvh.h"
#include "isoskin/rig/rig.h"
#include "isoskin/skinning/deform_sequence.h"
#include "isoskin/skinning/deformer.h"

namespace isoskin {

/// What the metrics need from the rest pose, computed once per rig. The topology (welded
/// triangles, edges, components and which are closed) is the rig's rest mesh (rest_mesh.h).
struct QualityRest {
  size_t vertexCount = 0;                   // the rig's vertex count (file order)
  float diagonal = 0.0f;                    // rest bounding-box diagonal (model units)
  std::vector<glm::uvec3> triangles;        // the rig's triangles (file vertex ids)
  std::vector<glm::uvec3> weldedTriangles;  // the same rows re-indexed to welded ids
  std::vector<uint32_t> representative;     // per welded id: the first file vertex welded to it
  std::vector<glm::uvec2> edges;            // welded edges (x < y), sorted, each once
  std::vector<double> restEdgeLengths;      // per edge, model units
  /// Per triangle, its component: the triangles connected through shared welded vertices,
  /// numbered in the order of their first triangle.
  std::vector<uint32_t> triangleComponent;
  /// Per component: closed (every welded edge of it is shared by exactly two triangles of it,
  /// used once in each direction, so the surface is closed and consistently wound).
  std::vector<bool> componentClosed;
  std::vector<double> restComponentVolume;      // per component (model units^3; see signedVolume)
  double restClosedVolume = 0.0;                // sum over the closed components
  std::vector<TrianglePair> restIntersections;  // pairs already intersecting at rest, sorted

  size_t componentCount() const { return componentClosed.size(); }
  size_t closedComponentCount() const;
};

/// Precomputes the rest data of `rig` (rest positions, triangles, welding).
QualityRest makeQualityRest(const Rig& rig);

/// Signed volume enclosed by `triangles` over `positions` by the divergence theorem: the sum
/// of the signed tetrahedra (origin, a, b, c) / 6, with the origin at the first triangle's
/// first vertex. Positive for a closed surface wound counter-clockwise seen from outside.
double signedVolume(const std::vector<glm::vec3>& positions,
                    const std::vector<glm::uvec3>& triangles);

/// Distance of posed positions from reference positions, over the file's vertices.
struct DisplacementStats {
  double max = 0.0;           // max_v |p_v - r_v|, model units
  double mean = 0.0;          // mean_v |p_v - r_v|, model units
  double maxRelative = 0.0;   // max / rest bounding diagonal
  double meanRelative = 0.0;  // mean / rest bounding diagonal
};

/// `posed` and `reference` have one position per vertex (same size); `diagonal` > 0.
DisplacementStats measureDisplacement(const std::vector<glm::vec3>& posed,
                                      const std::vector<glm::vec3>& reference, float diagonal);

/// The metrics of one posed frame.
struct QualityMetrics {
  /// Volume enclosed by the closed components divided by their rest volume (summed over the
  /// closed components); empty ("n/a") when the mesh has no closed component.
  std::optional<double> volumeRatio;
  double closedVolume = 0.0;  // model units^3, summed over the closed components
  /// Pairs of triangles that intersect now, share no welded vertex and did not intersect at
  /// rest (trianglesIntersect: touching counts).
  size_t selfIntersections = 0;
  /// Edge-length distortion over the welded edges of non-zero rest length: the mean and the
  /// maximum of |l / l0 - 1|, l the posed length and l0 the rest length (0 = unchanged).
  double meanEdgeDistortion = 0.0;
  double maxEdgeDistortion = 0.0;
  /// Displacement from the reference positions, when some were given.
  std::optional<DisplacementStats> displacement;
  /// The jitter (frameJitter) from the two frames before this one in a sequence; empty for the
  /// first two frames and for a frame measured alone.
  std::optional<double> jitter;
};

/// Measures `posed` (rest.vertexCount positions, model frame). `reference`: empty, or one
/// position per vertex (typically the LBS positions of the same pose) to fill `displacement`.
/// Throws std::invalid_argument when a size does not match.
QualityMetrics measureQuality(const QualityRest& rest, const std::vector<glm::vec3>& posed,
                              const std::vector<glm::vec3>& reference = {});

/// The pairs of triangles (indices into rest.triangles) that intersect in `posed`, share no
/// welded vertex and did not intersect at rest: what QualityMetrics::selfIntersections counts.
/// Sorted.
std::vector<TrianglePair> newIntersectingPairs(const QualityRest& rest,
                                               const std::vector<glm::vec3>& posed);

/// The jitter of three consecutive frames (positions as for measureQuality, or displacements
/// from a reference, `rest.vertexCount` each, frames evenly spaced): max over welded vertices of
/// |x2 - 2 x1 + x0| over the rest bounding diagonal, the second difference. Skin in smooth motion
/// has little (its acceleration times the frame step squared); skin that alternates between two
/// positions while the pose holds has 4 times the half-distance between them, which a stateless
/// method never does. Throws std::invalid_argument when a size does not match.
double frameJitter(const QualityRest& rest, const std::vector<glm::vec3>& x0,
                   const std::vector<glm::vec3>& x1, const std::vector<glm::vec3>& x2);

/// Statistics over the frames of a sequence.
struct QualitySummary {
  size_t frames = 0;
  std::optional<double> meanVolumeRatio;   // mean over frames; empty when n/a
  std::optional<double> worstVolumeRatio;  // the frame's ratio farthest from 1
  /// Mean over frames of |ratio - 1|: a clip that gains 4% in some frames and loses 4% in
  /// others has a mean ratio of 1 but an error of 4%.
  std::optional<double> meanVolumeError;
  double meanSelfIntersections = 0.0;  // mean over frames
  size_t maxSelfIntersections = 0;     // max over frames
  double meanEdgeDistortion = 0.0;     // mean over frames of each frame's mean
  double maxEdgeDistortion = 0.0;      // max over frames of each frame's max
  /// max: max over frames of each frame's max; mean: mean over frames of each frame's mean.
  std::optional<DisplacementStats> displacement;
  /// Max and mean over the frames that have one of each frame's jitter; empty without any.
  std::optional<double> maxJitter, meanJitter;
};

QualitySummary summariseQuality(const std::vector<QualityMetrics>& frames);

/// Deforms each frame with `method` and measures it; when `reference` is not null it deforms
/// the same pose with it too and measures the displacement from it. From the third frame on,
/// the jitter over the frame and its two before it in `frames`: of the positions, or with a
/// reference, of the displacement from it (the correction's, not the animation's acceleration).
/// Reports progress as "quality NAME" and throws Cancelled when asked to stop.
std::vector<QualityMetrics> measureSequence(const QualityRest& rest, const std::vector<int>& frames,
                                            const PoseAtFrame& poseAt, Deformer& method,
                                            Deformer* reference, Progress& progress = noProgress());

}  // namespace isoskin
