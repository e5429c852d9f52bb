#pragma once
// Field-by-field equality of two rigs, for tests of code that carries a rig somewhere and back.

#include <gtest/gtest.h>

#include "isoskin/rig/rest_mesh.h"
#include "isoskin/rig/rig.h"

namespace isoskin::test {

/// Every field of `b` equals that of `a`, bit for bit.
inline void expectSameRig(const Rig& a, const Rig& b) {
  EXPECT_EQ(b.name, a.name);
  EXPECT_EQ(b.sourcePath, a.sourcePath);
  EXPECT_EQ(b.restPositions, a.restPositions);
  EXPECT_EQ(b.triangles, a.triangles);
  ASSERT_EQ(b.nodes.size(), a.nodes.size());
  for (size_t i = 0; i < a.nodes.size(); ++i) {
    EXPECT_EQ(b.nodes[i].name, a.nodes[i].name);
    EXPECT_EQ(b.nodes[i].parent, a.nodes[i].parent);
    EXPECT_EQ(b.nodes[i].restLocal.matrix(), a.nodes[i].restLocal.matrix());
  }
  ASSERT_EQ(b.joints.size(), a.joints.size());
  for (size_t j = 0; j < a.joints.size(); ++j) {
    EXPECT_EQ(b.joints[j].name, a.joints[j].name);
    EXPECT_EQ(b.joints[j].node, a.joints[j].node);
    EXPECT_EQ(b.joints[j].parent, a.joints[j].parent);
    EXPECT_EQ(b.joints[j].inverseBind, a.joints[j].inverseBind);
  }
  EXPECT_EQ(b.weights.offsets, a.weights.offsets);
  EXPECT_EQ(b.weights.joints, a.weights.joints);
  EXPECT_EQ(b.weights.weights, a.weights.weights);
  ASSERT_EQ(b.clips.size(), a.clips.size());
  for (size_t c = 0; c < a.clips.size(); ++c) {
    EXPECT_EQ(b.clips[c].name, a.clips[c].name);
    EXPECT_EQ(b.clips[c].duration, a.clips[c].duration);
    ASSERT_EQ(b.clips[c].channels.size(), a.clips[c].channels.size());
    for (size_t k = 0; k < a.clips[c].channels.size(); ++k) {
      const NodeChannel& x = a.clips[c].channels[k];
      const NodeChannel& y = b.clips[c].channels[k];
      EXPECT_EQ(y.node, x.node);
      EXPECT_EQ(y.translation.times, x.translation.times);
      EXPECT_EQ(y.translation.values, x.translation.values);
      EXPECT_EQ(y.rotation.times, x.rotation.times);
      EXPECT_EQ(y.rotation.values, x.rotation.values);
      EXPECT_EQ(y.scale.times, x.scale.times);
      EXPECT_EQ(y.scale.values, x.scale.values);
      EXPECT_EQ(y.translation.interpolation, x.translation.interpolation);
      EXPECT_EQ(y.rotation.interpolation, x.rotation.interpolation);
      EXPECT_EQ(y.scale.interpolation, x.scale.interpolation);
      EXPECT_EQ(y.translation.outTangents, x.translation.outTangents);
      EXPECT_EQ(y.rotation.inTangents, x.rotation.inTangents);
    }
  }
  ASSERT_EQ(b.meshes.size(), a.meshes.size());
  for (size_t m = 0; m < a.meshes.size(); ++m) {
    EXPECT_EQ(b.meshes[m].name, a.meshes[m].name);
    EXPECT_EQ(b.meshes[m].firstVertex, a.meshes[m].firstVertex);
    EXPECT_EQ(b.meshes[m].vertexCount, a.meshes[m].vertexCount);
    EXPECT_EQ(b.meshes[m].firstTriangle, a.meshes[m].firstTriangle);
    EXPECT_EQ(b.meshes[m].triangleCount, a.meshes[m].triangleCount);
  }
  EXPECT_EQ(b.welding.toWelded, a.welding.toWelded);
  EXPECT_EQ(b.welding.weldedCount, a.welding.weldedCount);
  EXPECT_EQ(b.surface.normals, a.surface.normals);
  EXPECT_EQ(b.surface.uvs, a.surface.uvs);
  EXPECT_EQ(b.surface.meshMaterial, a.surface.meshMaterial);
  EXPECT_EQ(b.surface.copyright, a.surface.copyright);
  ASSERT_EQ(b.surface.materials.size(), a.surface.materials.size());
  for (size_t m = 0; m < a.surface.materials.size(); ++m) {
    EXPECT_EQ(b.surface.materials[m].name, a.surface.materials[m].name);
    EXPECT_EQ(b.surface.materials[m].baseColor, a.surface.materials[m].baseColor);
    EXPECT_EQ(b.surface.materials[m].image, a.surface.materials[m].image);
  }
  // The rest mesh comes back built, with the same topology.
  ASSERT_NE(b.mesh, nullptr);
  if (a.mesh != nullptr) {
    EXPECT_EQ(b.mesh->triangles, a.mesh->triangles);
    EXPECT_EQ(b.mesh->neighbours.ids, a.mesh->neighbours.ids);
    EXPECT_EQ(b.mesh->componentClosed, a.mesh->componentClosed);
  }
}

}  // namespace isoskin::test
