// What the import keeps for export (Rig::surface): normals, UVs, materials, textures, copyright.
#include "isoskin/rig/source_surface.h"

#include <gtest/gtest.h>

#include "isoskin/rig/rig_import.h"
#include "test_models.h"

namespace isoskin {
namespace {

TEST(SourceSurface, CesiumManKeepsItsUvsNormalsAndJpegTexture) {
  ISOSKIN_REQUIRE_MODELS();
  ImportReport report;
  const Rig rig = importRig(test::modelPath("cesium_man/cesium_man.gltf"), report);
  const SourceSurface& s = rig.surface;
  ASSERT_EQ(s.normals.size(), rig.vertexCount());
  ASSERT_EQ(s.uvs.size(), rig.vertexCount());
  EXPECT_NEAR(glm::length(s.normals[100]), 1.0f, 1e-5f);
  for (const glm::vec2& uv : s.uvs) {  // the texture atlas: glTF's v in [0, 1]
    ASSERT_GE(uv.y, -1e-4f);
    ASSERT_LE(uv.y, 1.0001f);
  }
  ASSERT_EQ(s.meshMaterial, std::vector<int>{0});
  ASSERT_EQ(s.materials.size(), 1u);
  EXPECT_EQ(s.materials[0].imageMime, "image/jpeg");
  EXPECT_GT(s.materials[0].image.size(), 100000u);
}

TEST(SourceSurface, FoxHasNoNormalsAndKeepsItsCopyright) {
  ISOSKIN_REQUIRE_MODELS();
  ImportReport report;
  const Rig rig = importRig(test::modelPath("fox/Fox.glb"), report);
  EXPECT_TRUE(rig.surface.normals.empty());
  EXPECT_EQ(rig.surface.uvs.size(), rig.vertexCount());
  EXPECT_NE(rig.surface.copyright.find("PixelMannen"), std::string::npos);
  ASSERT_EQ(rig.surface.materials.size(), 1u);
  EXPECT_EQ(rig.surface.materials[0].imageMime, "image/png");
}

TEST(SourceSurface, TheMaleHasSixColouredMaterialsOnePerMesh) {
  ISOSKIN_REQUIRE_MODELS();
  ImportReport report;
  const Rig rig =
      importRig(test::modelPath("quaternius_smooth_male/Smooth_Male_Casual.fbx"), report);
  ASSERT_EQ(rig.surface.meshMaterial.size(), rig.meshes.size());
  EXPECT_EQ(rig.surface.materials.size(), 6u);
  EXPECT_EQ(rig.surface.materials[0].name, "Shirt");
  EXPECT_TRUE(rig.surface.materials[0].image.empty());
  EXPECT_LT(rig.surface.materials[0].baseColor.r, 0.5f);
  EXPECT_EQ(rig.surface.normals.size(), rig.vertexCount());
}

}  // namespace
}  // namespace isoskin
