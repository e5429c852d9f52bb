#include "isoskin/fields/rest_fit.h"

#include <cmath>
#include <cstdio>
#include <filesystem>

#include <gtest/gtest.h>

#include "isoskin/fields/field_bake.h"
#include "isoskin/fields/field_io.h"
#include "isoskin/rig/default_rig.h"
#include "isoskin/rig/rig_import.h"
#include "test_models.h"

namespace isoskin {
namespace {

TEST(Quantile, NearestRank) {
  EXPECT_EQ(quantile({}, 0.5), 0.0);
  EXPECT_EQ(quantile({3.0, 1.0, 2.0}, 0.0), 1.0);
  EXPECT_EQ(quantile({3.0, 1.0, 2.0}, 0.5), 2.0);
  EXPECT_EQ(quantile({3.0, 1.0, 2.0}, 1.0), 3.0);
  EXPECT_EQ(quantile({4.0, 1.0, 3.0, 2.0}, 0.5), 2.0);
}

struct ModelCase {
  const char* name;
  const char* path;  // relative to the models folder; "" for the built-in arm
};

class RestFitOnModels : public ::testing::TestWithParam<ModelCase> {};

// Bakes the model's fields with the default parameters and checks that every field is finite
// and that each bone's kept vertices lie near its own iso-surface at rest.
TEST_P(RestFitOnModels, FieldsAreFiniteAndVerticesLieNearTheirOwnSurface) {
  const ModelCase& c = GetParam();
  Rig rig;
  if (*c.path == '\0') {
    rig = makeArmRig();
  } else {
    ISOSKIN_REQUIRE_MODELS();
    ImportReport report;
    rig = importRig(test::modelPath(c.path), report);
  }
  const ImplicitSkinningParams params;
  std::vector<std::string> warnings;
  const std::vector<BoneSamples> samples = selectSamples(rig, params.sampling, warnings);
  const BakedFields fields = bakeFields(rig, samples, params, noProgress());
  ASSERT_EQ(fields.bones.size(), samples.size());

  size_t voxels = 0, bytes = 0;
  for (const BoneField& f : fields.bones) {
    ASSERT_FALSE(f.empty()) << f.info().bone;
    voxels += f.info().activeVoxels;
    bytes += f.info().memoryBytes;
    // Finite everywhere the deformer looks: at every rest vertex.
    FieldSampler sampler(f);
    for (const glm::vec3& p : rig.restPositions) {
      const FieldSample s = sampler.sample(glm::dvec3(p));
      ASSERT_TRUE(std::isfinite(s.value) && std::isfinite(s.gradient.x) &&
                  std::isfinite(s.gradient.y) && std::isfinite(s.gradient.z))
          << f.info().bone;
      ASSERT_GE(s.value, 0.0);
      ASSERT_LE(s.value, 1.0 + 1e-6);
    }
  }

  std::vector<double> kept, culled;
  for (const RestFit& fit : measureRestFit(rig, samples, fields))
    for (size_t k = 0; k < fit.distance.size(); ++k)
      (fit.culled[k] ? culled : kept).push_back(fit.distance[k]);
  std::printf(
      "%s: %zu fields, %zu voxels, %.1f MB; distance to own surface / r:\n"
      "  kept   %5zu: median %.4f p90 %.4f p99 %.4f max %.3f\n"
      "  culled %5zu: median %.4f p90 %.4f p99 %.4f\n",
      c.name, fields.bones.size(), voxels, bytes / 1e6, kept.size(), quantile(kept, 0.5),
      quantile(kept, 0.9), quantile(kept, 0.99), quantile(kept, 1.0), culled.size(),
      quantile(culled, 0.5), quantile(culled, 0.9), quantile(culled, 0.99));
  // Half the kept vertices within 2% of r and nine in ten within 20% (r is the bone's
  // thickness): the 50-sample fit smooths fine detail and sharp ends, no more.
  EXPECT_LT(quantile(kept, 0.5), 0.02);
  EXPECT_LT(quantile(kept, 0.9), 0.2);

  // What was baked also loads back (the loader refuses values outside [0, 1]).
  const std::string path = (std::filesystem::temp_directory_path() /
                            (std::string("isoskin_rest_fit_") + c.name + ".vdb"))
                               .string();
  saveFields(path, fields);
  const BakedFields back = loadFields(path);
  std::filesystem::remove(path);
  EXPECT_EQ(back.bones.size(), fields.bones.size());
}

INSTANTIATE_TEST_SUITE_P(Models, RestFitOnModels,
                         ::testing::Values(ModelCase{"arm", ""},
                                           ModelCase{"cesium_man", "cesium_man/cesium_man.gltf"},
                                           ModelCase{"fox", "fox/Fox.glb"},
                                           ModelCase{"mannequiny", "mannequiny/mannequiny.glb"}),
                         [](const auto& p) { return std::string(p.param.name); });

}  // namespace
}  // namespace isoskin
