// The import sandbox's compact form: a rig and its report come back exactly, and bytes that
// are cut off or inconsistent are refused without a crash or a large allocation.

#include <cstring>

#include <gtest/gtest.h>

#include "isoskin/base/error.h"
#include "isoskin/rig/default_rig.h"
#include "isoskin/rig/rig_serial.h"
#include "rig_compare.h"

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
  ASSERT_FALSE(rig.clips.empty());
  test::expectSameRig(rig, back);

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
