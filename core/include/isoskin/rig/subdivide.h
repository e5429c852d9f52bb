#pragma once
// Midpoint subdivision of a rig's mesh: every triangle becomes four, with a new vertex at each
// edge's midpoint. Used to make larger versions of the shared models (the benchmark's 50k-vertex
// mannequiny) with the same skeleton, clips and skinning.

#include "isoskin/rig/rig.h"

namespace isoskin {

/// One midpoint subdivision of `rig`: the original vertices keep their ids and data within
/// each source mesh, each edge of a triangle gets a vertex at its midpoint whose weights are
/// the average of the two endpoints' weights, and each triangle (a, b, c) becomes (a, ab, ca),
/// (ab, b, bc), (ca, bc, c) and (ab, bc, ca), keeping its winding. Edges are keyed by the file's
/// (unwelded) vertices, so a seam edge gets one midpoint on each side at the same position, and
/// the result is welded by position again (as the importer does): the welded topology stays
/// closed where the input's was. Vertices stay grouped by source mesh (each mesh's original
/// vertices, then its midpoints); skeleton, nodes and clips are copied.
Rig subdivideRig(const Rig& rig);

}  // namespace isoskin
