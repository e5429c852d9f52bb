#pragma once
// The procedural arm: the built-in default rig and the basis of the analytic tests.
// A capped cylinder along +z with three joints and a smoothstep weight blend over the elbow,
// built exactly as DESIGN.md ("Test data") specifies so its figures compare with the Blender
// peer measured on the same arm.

#include "isoskin/rig/rig.h"

namespace isoskin {

struct ArmRigParams {
  float radius = 1.0f;
  float length = 10.0f;         // shoulder at z = 0, elbow at z = length/2, wrist at z = length
  int rings = 81;               // ring k at z = length * k / (rings - 1)
  int segments = 32;            // vertices per ring
  float blendWidth = 2.0f;      // weights blend by smoothstep over z in elbow -+ blendWidth/2
  float bendDegrees = 120.0f;   // clip "bend": elbow about +x from 0 to this
  float twistDegrees = 180.0f;  // clip "twist": forearm about its own axis (+z) from 0 to this
  float foldDegrees = 165.0f;   // clip "fold": elbow about +x from 0 to this (self-contact)
  float clipSeconds = 2.0f;     // duration of each clip; keys every tenth of it
};

/// Vertices: ring k, segment i at index k * segments + i (angle 2 pi i / segments), then the
/// shoulder-end centre, then the wrist-end centre: rings * segments + 2 in all (2,594).
/// Joints: 0 shoulder, 1 elbow, 2 wrist (the wrist carries no vertex; it ends the forearm).
Rig makeArmRig(const ArmRigParams& params = {});

}  // namespace isoskin
