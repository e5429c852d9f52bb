// The importer refuses what it cannot use with a message naming the file and the problem, and
// never crashes.

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <random>

#include <gtest/gtest.h>

#include "isoskin/base/error.h"
#include "isoskin/rig/rig_import.h"
#include "scratch_dir.h"
#include "synthetic_gltf.h"
#include "test_models.h"

namespace isoskin {
namespace {

namespace fs = std::filesystem;

fs::path scratch() {
  return test::scratchDir("isoskin_bad_input");
}

/// Imports `path` and returns the error message; fails the test when no InputError comes.
std::string importError(const std::string& path) {
  ImportReport report;
  try {
    importRig(path, report);
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos)
        << "message lacks the file: " << e.what();
    return e.what();
  }
  ADD_FAILURE() << "imported " << path << " without an error";
  return {};
}

TEST(RigImportBadInput, MissingFile) {
  EXPECT_NE(importError((scratch() / "does_not_exist.glb").string()).find("no such file"),
            std::string::npos);
}

TEST(RigImportBadInput, EmptyFile) {
  const fs::path p = scratch() / "empty.glb";
  std::ofstream(p).close();
  EXPECT_NE(importError(p.string()).find("empty"), std::string::npos);
}

TEST(RigImportBadInput, Directory) {
  EXPECT_NE(importError(scratch().string()).find("not a regular file"), std::string::npos);
}

TEST(RigImportBadInput, RandomBytes) {
  std::mt19937 rng(7);
  for (const char* ext : {".glb", ".gltf", ".fbx", ".dae", ".bin"}) {
    const fs::path p = scratch() / (std::string("random") + ext);
    std::ofstream out(p, std::ios::binary);
    for (int i = 0; i < 4096; ++i)
      out.put(static_cast<char>(rng() & 0xff));
    out.close();
    EXPECT_NE(importError(p.string()).find("cannot read"), std::string::npos) << ext;
  }
}

TEST(RigImportBadInput, TruncatedGlb) {
  ISOSKIN_REQUIRE_MODELS();
  const std::string src = test::modelPath("fox/Fox.glb");
  const uintmax_t size = fs::file_size(src);
  for (uintmax_t keep : {uintmax_t{11}, uintmax_t{40}, size / 3, size / 2, size - 100}) {
    const fs::path p = scratch() / ("truncated_" + std::to_string(keep) + ".glb");
    std::ifstream in(src, std::ios::binary);
    std::vector<char> bytes(static_cast<size_t>(keep));
    in.read(bytes.data(), static_cast<std::streamsize>(keep));
    std::ofstream(p, std::ios::binary).write(bytes.data(), static_cast<std::streamsize>(keep));
    EXPECT_NE(importError(p.string()).find("cannot read"), std::string::npos) << keep << " bytes";
  }
}

TEST(RigImportBadInput, SyntheticFileImportsWhenSound) {
  const std::string p = test::writeSyntheticGltf((scratch() / "sound.gltf").string(), {});
  ImportReport report;
  const Rig rig = importRig(p, report);
  EXPECT_EQ(rig.vertexCount(), 3u);
  EXPECT_EQ(rig.joints.size(), 2u);
}

TEST(RigImportBadInput, SyntheticDefectsAreRefusedWithTheirCause) {
  struct Case {
    const char* file;
    void (*defect)(test::SyntheticGltf&);
    const char* message;
  };
  const Case cases[] = {
      {"nan.gltf", [](test::SyntheticGltf& o) { o.nanPosition = true; }, "NaN"},
      {"noskin.gltf", [](test::SyntheticGltf& o) { o.noSkin = true; }, "no skin"},
      {"noweight.gltf", [](test::SyntheticGltf& o) { o.zeroWeightVertex = true; },
       "no skin weight"},
      {"badjoint.gltf", [](test::SyntheticGltf& o) { o.badJointNode = true; }, "cannot read"},
      // Valid glTF that Assimp 5.2 would crash on (no matrices) or misread (integer weights).
      {"noibm.gltf", [](test::SyntheticGltf& o) { o.noInverseBind = true; },
       "no inverseBindMatrices"},
      {"byteweights.gltf", [](test::SyntheticGltf& o) { o.byteWeights = true; },
       "normalised integers"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.file);
    test::SyntheticGltf o;
    c.defect(o);
    const std::string p = test::writeSyntheticGltf((scratch() / c.file).string(), o);
    EXPECT_NE(importError(p).find(c.message), std::string::npos);
  }
}

TEST(RigImportBadInput, MalformedJson) {
  const fs::path p = scratch() / "malformed.gltf";
  std::ofstream(p) << R"({"asset": {"version": "2.0"}, "meshes": [)";
  EXPECT_NE(importError(p.string()).find("malformed"), std::string::npos);
}

TEST(RigImportBadInput, AnimationFileWithoutMatchingJoints) {
  ISOSKIN_REQUIRE_MODELS();
  ImportReport report;
  try {
    loadRig("default", {test::modelPath("fox/Fox.glb")}, report);
    ADD_FAILURE() << "bound Fox's clips to the arm";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("no animation channel names a joint"), std::string::npos)
        << e.what();
  }
}

TEST(RigImportBadInput, FileWithoutMesh) {
  ISOSKIN_REQUIRE_MODELS();
  EXPECT_NE(importError(test::modelPath("pab_generic_man/crossarms.fbx")).find("no mesh"),
            std::string::npos);
}

}  // namespace
}  // namespace isoskin
