#pragma once
// Paths between poses, for deformers whose result depends on how a pose was reached (implicit
// skinning in tracking mode): the bind pose as local transforms, how far two poses are apart,
// and the poses between them.

#include "isoskin/rig/pose.h"
#include "isoskin/rig/rig.h"

namespace isoskin {

/// The pose whose skinning matrices are the identity (up to rounding): each joint's node at its
/// bind transform (bindTransforms), every other node at its rest transform; as local
/// transforms relative to the parent node, so it interpolates like any other pose.
Pose bindPose(const Rig& rig);

/// The largest angle (degrees, in [0, 180]) by which a node's local rotation differs between
/// `a` and `b` (same node count).
double largestTurnDegrees(const Pose& a, const Pose& b);

/// Node by node: rotations slerped (shortest arc), translations and scales lerped; t in [0, 1],
/// t = 0 gives `a` and t = 1 gives `b` exactly.
Pose interpolatePose(const Pose& a, const Pose& b, double t);

}  // namespace isoskin
