// The import sandbox's compact form: a rig and its report come back exactly, and bytes that
// are cut off or inconsistent are refused without a crash or a large allocation.

#include <cstring>

#include <gtest/gtest.h>

#include "isoskin/base/error.h"
#include "isoskin/rig/default_rig.h"
#include "isoskin/rig/rig_serial.h"

namespace isoskin {
namespace {

ImportReport sampleReport() {
  ImportReport r;
  r.warnings = {"first warning", "", "third"};
  r.renormalisedVertices = 7;
  r.lowestWeightSum = 0.25f;
  r.maxInfluences = 9;
  r.verticesOverFourInfluences = 3;
  r.jointsWithoutVertices = 2;
  r.skippedMeshes = 1;
  r.ignoredChannels = 5;
  return r;
}

TEST(RigSerial, RoundTripIsExact) {
  Rig rig = makeArmRig();
  rig.sourcePath = "/models/arm.glb";
  rig.meshes.push_back({"second", 10, 5, 2, 1});
  const ImportReport report = sampleReport();
  const std::string bytes = encodeImport(rig, report);

  Rig back;
  ImportReport backReport;
  decodeImport(bytes, "arm", back, backReport);
  EXPECT_EQ(back.name, rig.name);
  EXPECT_EQ(back.sourcePath, rig.sourcePath);
  EXPECT_EQ(back.restPositions, rig.restPositions);
  EXPECT_EQ(back.triangles, rig.triangles);
  ASSERT_EQ(back.nodes.size(), rig.nodes.size());
  for (size_t i = 0; i < rig.nodes.size(); ++i) {
    EXPECT_EQ(back.nodes[i].name, rig.nodes[i].name);
    EXPECT_EQ(back.nodes[i].parent, rig.nodes[i].parent);
    EXPECT_EQ(back.nodes[i].restLocal.matrix(), rig.nodes[i].restLocal.matrix());
  }
  ASSERT_EQ(back.joints.size(), rig.joints.size());
  for (size_t j = 0; j < rig.joints.size(); ++j) {
    EXPECT_EQ(back.joints[j].name, rig.joints[j].name);
    EXPECT_EQ(back.joints[j].node, rig.joints[j].node);
    EXPECT_EQ(back.joints[j].parent, rig.joints[j].parent);
    EXPECT_EQ(back.joints[j].inverseBind, rig.joints[j].inverseBind);
  }
  EXPECT_EQ(back.weights.offsets, rig.weights.offsets);
  EXPECT_EQ(back.weights.joints, rig.weights.joints);
  EXPECT_EQ(back.weights.weights, rig.weights.weights);
  ASSERT_EQ(back.clips.size(), rig.clips.size());
  ASSERT_FALSE(rig.clips.empty());
  for (size_t c = 0; c < rig.clips.size(); ++c) {
    EXPECT_EQ(back.clips[c].name, rig.clips[c].name);
    EXPECT_EQ(back.clips[c].duration, rig.clips[c].duration);
    ASSERT_EQ(back.clips[c].channels.size(), rig.clips[c].channels.size());
    for (size_t k = 0; k < rig.clips[c].channels.size(); ++k) {
      const NodeChannel& a = rig.clips[c].channels[k];
      const NodeChannel& b = back.clips[c].channels[k];
      EXPECT_EQ(b.node, a.node);
      EXPECT_EQ(b.translation.times, a.translation.times);
      EXPECT_EQ(b.translation.values, a.translation.values);
      EXPECT_EQ(b.rotation.times, a.rotation.times);
      EXPECT_EQ(b.rotation.values, a.rotation.values);
      EXPECT_EQ(b.scale.values, a.scale.values);
    }
  }
  ASSERT_EQ(back.meshes.size(), rig.meshes.size());
  EXPECT_EQ(back.meshes.back().name, "second");
  EXPECT_EQ(back.meshes.back().firstVertex, 10u);
  EXPECT_EQ(back.meshes.back().triangleCount, 1u);
  EXPECT_EQ(back.welding.toWelded, rig.welding.toWelded);
  EXPECT_EQ(back.welding.weldedCount, rig.welding.weldedCount);

  EXPECT_EQ(backReport.warnings, report.warnings);
  EXPECT_EQ(backReport.renormalisedVertices, 7u);
  EXPECT_EQ(backReport.lowestWeightSum, 0.25f);
  EXPECT_EQ(backReport.maxInfluences, 9u);
  EXPECT_EQ(backReport.verticesOverFourInfluences, 3u);
  EXPECT_EQ(backReport.jointsWithoutVertices, 2u);
  EXPECT_EQ(backReport.skippedMeshes, 1u);
  EXPECT_EQ(backReport.ignoredChannels, 5u);
}

void expectRefused(const std::string& bytes, const char* what) {
  Rig rig;
  ImportReport report;
  try {
    decodeImport(bytes, "model.glb", rig, report);
    ADD_FAILURE() << "accepted " << what;
  } catch (const InputError& e) {
    EXPECT_EQ(e.source(), "model.glb");
  }
}

TEST(RigSerial, EveryCutIsRefused) {
  const std::string bytes = encodeImport(makeArmRig(), sampleReport());
  for (size_t n = 0; n < bytes.size(); n += 1 + n / 64)
    expectRefused(bytes.substr(0, n), "a cut-off answer");
  expectRefused(bytes + "x", "trailing bytes");
}

TEST(RigSerial, HugeCountIsRefusedBeforeAllocating) {
  std::string bytes = encodeImport(makeArmRig(), sampleReport());
  // The name's length follows the 4-byte magic and the 4-byte version.
  const uint64_t huge = ~uint64_t{0} / 2;
  std::memcpy(&bytes[8], &huge, sizeof huge);
  expectRefused(bytes, "a count past the end");
}

TEST(RigSerial, InconsistentRigIsRefused) {
  Rig rig = makeArmRig();
  rig.triangles.front().x = static_cast<uint32_t>(rig.vertexCount());  // a missing vertex
  expectRefused(encodeImport(rig, {}), "a triangle of a missing vertex");
  Rig welded = makeArmRig();
  welded.welding.toWelded.front() = welded.welding.weldedCount;
  expectRefused(encodeImport(welded, {}), "a weld to a missing vertex");
  Rig mesh = makeArmRig();
  mesh.meshes.push_back({"outside", 0, static_cast<uint32_t>(mesh.vertexCount()) + 1, 0, 0});
  expectRefused(encodeImport(mesh, {}), "a mesh outside the vertices");
}

}  // namespace
}  // namespace isoskin
