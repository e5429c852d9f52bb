// The glTF writer read back with the glTF reader of rig/ (gltf_file.h): targets, sparse deltas,
// the STEP weights animation, the skinned corrective deltas, atomic output.
#include "isoskin/io/gltf_writer.h"

#include <filesystem>

#include <gtest/gtest.h>

#include "isoskin/base/error.h"
#include "isoskin/rig/default_rig.h"
#include "isoskin/rig/gltf_file.h"
#include "isoskin/skinning/skinning.h"

namespace isoskin {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

fs::path freshDir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("isoskin_gltf_test_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

Pose bent(const Rig& rig, float degrees) {
  Pose pose = restPose(rig);
  applyRotations(
      rig, {{rig.findJoint("elbow"), glm::angleAxis(glm::radians(degrees), glm::vec3(1, 0, 0))}},
      pose);
  return pose;
}

std::vector<glm::vec3> lbs(const Rig& rig, const Pose& pose) {
  std::vector<glm::vec3> out;
  skinLbs(rig, skinningMatrices(rig, pose), out);
  return out;
}

std::vector<glm::vec3> vec3s(const GltfFile& f, size_t accessor) {
  size_t n = 0;
  const std::vector<float> flat = readAccessor(f, accessor, n);
  EXPECT_EQ(n, 3u);
  std::vector<glm::vec3> out(flat.size() / 3);
  for (size_t i = 0; i < out.size(); ++i)
    out[i] = glm::vec3(flat[3 * i], flat[3 * i + 1], flat[3 * i + 2]);
  return out;
}

/// Exports `frames` (frame numbers at 30 fps) of `positions` and reads the file back.
GltfFile exportFrames(const Rig& rig, const std::string& path, GltfMode mode,
                      const std::vector<int>& frames,
                      const std::vector<std::vector<glm::vec3>>& positions,
                      const std::function<Pose(int)>& poseAt) {
  ExportOptions o;
  o.gltf = mode;
  o.poseAt = poseAt;
  o.clipName = "bend";
  auto sink = makeFrameSink(path, rig, o);
  sink->begin(rig.vertexCount(), frames, 30.0);
  for (size_t k = 0; k < frames.size(); ++k)
    sink->write(frames[k], positions[k]);
  EXPECT_FALSE(fs::exists(path)) << "visible before commit";
  sink->commit();
  return readGltfFile(path);
}

TEST(GltfWriter, BakedTargetsPlayEachFrameWithAStepWeightsAnimation) {
  const Rig rig = makeArmRig();
  const std::vector<int> frames{0, 15, 30};
  std::vector<std::vector<glm::vec3>> positions;
  for (int f : frames)
    positions.push_back(lbs(rig, bent(rig, 3.0f * f)));
  const std::string path = (freshDir("baked") / "arm.glb").string();
  const GltfFile f = exportFrames(rig, path, GltfMode::Baked, frames, positions, {});
  const json& prim = f.doc["meshes"][0]["primitives"][0];
  ASSERT_EQ(prim["targets"].size(), 3u);
  EXPECT_FALSE(f.doc.contains("skins"));
  const std::vector<glm::vec3> base = vec3s(f, prim["attributes"]["POSITION"]);
  for (size_t k = 0; k < frames.size(); ++k) {
    const std::vector<glm::vec3> d = vec3s(f, prim["targets"][k]["POSITION"]);
    float worst = 0.0f;
    for (size_t v = 0; v < base.size(); ++v)
      worst = std::max(worst, glm::length(base[v] + d[v] - positions[k][v]));
    EXPECT_LT(worst, 1e-6f * rig.boundingDiagonal()) << "frame " << frames[k];
  }
  // Frame 0 is the rest pose: its deltas are all zero and need no buffer.
  EXPECT_FALSE(
      f.doc["accessors"][prim["targets"][0]["POSITION"].get<size_t>()].contains("bufferView"));
  const json& sampler = f.doc["animations"][0]["samplers"][0];
  EXPECT_EQ(sampler["interpolation"], "STEP");
  size_t n = 0;
  const std::vector<float> switches = readAccessor(f, sampler["input"], n);
  ASSERT_EQ(switches.size(), 3u);
  EXPECT_FLOAT_EQ(switches[0], 0.0f);
  EXPECT_FLOAT_EQ(switches[1], 14.5f / 30.0f);  // half a frame before frame 15's time
  const std::vector<float> weights = readAccessor(f, sampler["output"], n);
  EXPECT_EQ(weights, std::vector<float>({1, 0, 0, 0, 1, 0, 0, 0, 1}));
  EXPECT_EQ(f.doc["meshes"][0]["extras"]["targetNames"][1], "frame 0015");
  EXPECT_EQ(f.doc["animations"][0]["name"], "bend");
}

TEST(GltfWriter, SkinnedCorrectionsAreSparseBindSpaceDeltas) {
  const Rig rig = makeArmRig();
  const std::vector<int> frames{0, 30};
  const auto poseAt = [&](int frame) { return bent(rig, 3.0f * frame); };
  std::vector<std::vector<glm::vec3>> positions;
  for (int fr : frames)
    positions.push_back(lbs(rig, poseAt(fr)));
  const glm::vec3 push(0.0f, 0.3f, 0.0f);
  for (size_t v = 0; v < 40; ++v)  // a correction on 40 vertices of frame 30, in posed space
    positions[1][v] += push;
  const std::string path = (freshDir("skinned") / "arm.gltf").string();
  const GltfFile f = exportFrames(rig, path, GltfMode::Skinned, frames, positions, poseAt);
  ASSERT_TRUE(f.doc.contains("skins"));
  const json& prim = f.doc["meshes"][0]["primitives"][0];
  EXPECT_TRUE(prim["attributes"].contains("JOINTS_0"));
  const json& target = f.doc["accessors"][prim["targets"][1]["POSITION"].get<size_t>()];
  ASSERT_TRUE(target.contains("sparse"));
  EXPECT_EQ(target["sparse"]["count"], 40u);
  // Vertices 0..39 sit on the unbent upper arm, whose skinning is the identity: d = push.
  const std::vector<glm::vec3> d = vec3s(f, prim["targets"][1]["POSITION"]);
  EXPECT_LT(glm::length(d[7] - push), 1e-5f);
  EXPECT_EQ(d[100], glm::vec3(0.0f));
  // The joint animation turns the elbow; the weights animation is the last channel.
  const json& channels = f.doc["animations"][0]["channels"];
  EXPECT_EQ(channels.back()["target"]["path"], "weights");
  EXPECT_EQ(channels.front()["target"]["path"], "rotation");
}

TEST(GltfWriter, ANeverCommittedExportLeavesNothingAndBadFoldersAreNamed) {
  const Rig rig = makeArmRig();
  const fs::path dir = freshDir("abort");
  {
    auto sink = makeFrameSink((dir / "arm.glb").string(), rig);
    sink->begin(rig.vertexCount(), {0}, 30.0);
    sink->write(0, rig.restPositions);
  }
  EXPECT_TRUE(fs::is_empty(dir));
  auto sink = makeFrameSink((dir / "no" / "such" / "arm.glb").string(), rig);
  EXPECT_THROW(sink->begin(rig.vertexCount(), {0}, 30.0), InputError);  // before any work
  ExportOptions skinned;
  skinned.gltf = GltfMode::Skinned;
  EXPECT_THROW(makeFrameSink((dir / "arm.glb").string(), rig, skinned), InputError);  // no poses
}

}  // namespace
}  // namespace isoskin
