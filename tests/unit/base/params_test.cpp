#include "isoskin/base/params.h"

#include <gtest/gtest.h>

#include <cmath>

#include "isoskin/base/error.h"

namespace isoskin {
namespace {

// The message of the InputError that `text` raises, or "" when it loads.
std::string refusal(const std::string& text) {
  try {
    paramsFromJson(text, "p.json");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(Params, DefaultsRoundTripThroughJson) {
  ImplicitSkinningParams p;
  p.sampling.mode = SamplingMode::All;
  p.sampling.h = 0.125;
  p.field.resolution = 96;
  const ImplicitSkinningParams back = paramsFromJson(paramsToJson(p), "p.json");
  EXPECT_EQ(back.sampling.mode, SamplingMode::All);
  EXPECT_EQ(back.sampling.h, 0.125);
  EXPECT_EQ(back.field.resolution, 96);
  EXPECT_EQ(paramsToJson(back), paramsToJson(p));
}

TEST(Params, MissingKeysKeepTheirDefaults) {
  const ImplicitSkinningParams p = paramsFromJson(R"({"sampling": {"per_bone": 80}})", "p.json");
  EXPECT_EQ(p.sampling.perBone, 80);
  EXPECT_EQ(p.sampling.h, ImplicitSkinningParams{}.sampling.h);
  EXPECT_EQ(p.field.resolution, 64);
}

TEST(Params, BadValuesAreRefusedWithTheKeyNamed) {
  EXPECT_NE(refusal(R"({"sampling": {"hh": 0.1}})").find("sampling.hh"), std::string::npos);
  EXPECT_NE(refusal(R"({"sampler": {}})").find("sampler"), std::string::npos);
  EXPECT_NE(refusal(R"({"field": {"resolution": 512}})").find("field.resolution"),
            std::string::npos);
  EXPECT_NE(refusal(R"({"field": {"resolution": 6.5}})").find("integer"), std::string::npos);
  EXPECT_NE(refusal(R"({"sampling": {"h": 0.5}})").find("sampling.h"), std::string::npos);
  EXPECT_NE(refusal(R"({"sampling": {"mode": "some"}})").find("sampling.mode"), std::string::npos);
  EXPECT_NE(refusal(R"({"sampling": {"end_caps": 1}})").find("end_caps"), std::string::npos);
  EXPECT_NE(refusal(R"({"sampling": )").find("p.json: not valid JSON"), std::string::npos);
  EXPECT_NE(refusal("[1, 2]").find("object"), std::string::npos);
  EXPECT_EQ(refusal(R"({"sampling": {"h": 0.0}})"), "");
}

TEST(Params, ValidateNamesTheKeyAndRefusesNaN) {
  ImplicitSkinningParams p;
  p.field.radiusScale = std::nan("");
  try {
    validateParams(p, "--radius-scale");
    FAIL() << "NaN accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("field.radius_scale"), std::string::npos);
  }
}

TEST(Params, MissingFileIsNamed) {
  try {
    loadParams("/nonexistent/params.json");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.source(), "/nonexistent/params.json");
  }
}

TEST(Params, CompositionAndCorrectionSections) {
  ImplicitSkinningParams p;
  p.composition.jointOperator = CompositionOperator::Max;
  p.composition.bulge = false;
  p.correction.base = BaseMethod::Lbs;
  p.correction.sigma = 0.5;
  p.correction.rounds = 7;
  const std::string json = paramsToJson(p);
  EXPECT_NE(json.find("\"joint_operator\": \"max\""), std::string::npos);
  EXPECT_NE(json.find("\"base\": \"lbs\""), std::string::npos);
  const ImplicitSkinningParams back = paramsFromJson(json, "p.json");
  EXPECT_EQ(back.composition.jointOperator, CompositionOperator::Max);
  EXPECT_FALSE(back.composition.bulge);
  EXPECT_EQ(back.correction.base, BaseMethod::Lbs);
  EXPECT_EQ(back.correction.sigma, 0.5);
  EXPECT_EQ(back.correction.rounds, 7);
  EXPECT_EQ(paramsToJson(back), json);
  // Documented defaults.
  const ImplicitSkinningParams d;
  EXPECT_EQ(d.correction.base, BaseMethod::Dqs);
  EXPECT_EQ(d.correction.sigma, 0.35);
  EXPECT_EQ(d.correction.contactDegrees, 55.0);
  EXPECT_EQ(d.composition.jointOperator, CompositionOperator::Blend);
  EXPECT_EQ(paramsFromJson(R"({"correction": {"sigma": 0.2}})", "p.json").correction.rounds,
            d.correction.rounds);
}

TEST(Params, CompositionAndCorrectionRefusalsNameTheKey) {
  EXPECT_NE(refusal(R"({"correction": {"sigmaa": 0.3}})").find("correction.sigmaa"),
            std::string::npos);
  EXPECT_NE(refusal(R"({"correction": {"sigma": 0}})").find("correction.sigma"), std::string::npos);
  EXPECT_NE(refusal(R"({"correction": {"rounds": 0}})").find("correction.rounds"),
            std::string::npos);
  EXPECT_NE(
      refusal(R"({"correction": {"contact_degrees": 200}})").find("correction.contact_degrees"),
      std::string::npos);
  EXPECT_NE(refusal(R"({"correction": {"base": "xyz"}})").find("correction.base"),
            std::string::npos);
  EXPECT_NE(refusal(R"({"correction": {"relaxation": "yes"}})").find("correction.relaxation"),
            std::string::npos);
  EXPECT_NE(
      refusal(R"({"composition": {"joint_operator": "min"}})").find("composition.joint_operator"),
      std::string::npos);
  EXPECT_NE(refusal(R"({"composition": {"bulge_height": 0.9}})").find("composition.bulge_height"),
            std::string::npos);
  EXPECT_NE(refusal(R"({"composition": {"blend_degrees": 95}})").find("composition.blend_degrees"),
            std::string::npos);
  EXPECT_NE(refusal(R"({"sampling": {"cap_offset": -1}})").find("sampling.cap_offset"),
            std::string::npos);
  EXPECT_EQ(refusal(R"({"composition": {"joint_operator": "max"}, "correction": {"base": "lbs"}})"),
            "");
}

TEST(Params, EdgeRestoration) {
  const ImplicitSkinningParams d;
  EXPECT_EQ(d.correction.edgeRestorationIterations, 30);  // documented defaults
  EXPECT_EQ(d.correction.edgeRestorationNormalHold, 10.0);
  const ImplicitSkinningParams t = paramsFromJson(
      R"({"correction": {"edge_restoration_iterations": 0, "edge_restoration_normal_hold": 3}})",
      "p.json");
  EXPECT_EQ(t.correction.edgeRestorationIterations, 0);
  EXPECT_EQ(t.correction.edgeRestorationNormalHold, 3.0);
  EXPECT_EQ(paramsFromJson(paramsToJson(t), "p.json").correction.edgeRestorationNormalHold, 3.0);
  EXPECT_NE(refusal(R"({"correction": {"edge_restoration_iterations": -1}})")
                .find("correction.edge_restoration_iterations"),
            std::string::npos);
  EXPECT_NE(refusal(R"({"correction": {"edge_restoration_normal_hold": -2}})")
                .find("correction.edge_restoration_normal_hold"),
            std::string::npos);
}

TEST(Params, CorrectionModeAndTracking) {
  const ImplicitSkinningParams d;
  EXPECT_EQ(d.correction.mode, CorrectionMode::Tracking);  // documented default
  EXPECT_EQ(d.tracking.maxStepDegrees, 10.0);
  EXPECT_EQ(d.tracking.bindStepDegrees, 2.5);
  EXPECT_NE(paramsToJson(d).find("\"mode\": \"tracking\""), std::string::npos);
  const ImplicitSkinningParams t = paramsFromJson(
      R"({"correction": {"mode": "stateless"},
          "tracking": {"max_step_degrees": 5, "bind_step_degrees": 1}})",
      "p.json");
  EXPECT_EQ(t.correction.mode, CorrectionMode::Stateless);
  EXPECT_EQ(t.tracking.maxStepDegrees, 5.0);
  EXPECT_EQ(t.tracking.bindStepDegrees, 1.0);
  EXPECT_EQ(paramsFromJson(paramsToJson(t), "p.json").correction.mode, CorrectionMode::Stateless);
  EXPECT_STREQ(correctionModeName(CorrectionMode::Stateless), "stateless");
  const std::string bad = refusal(R"({"correction": {"mode": "history"}})");
  EXPECT_NE(bad.find("correction.mode"), std::string::npos);
  EXPECT_NE(bad.find("\"stateless\" or \"tracking\""), std::string::npos);
  EXPECT_NE(refusal(R"({"tracking": {"max_step_degrees": 0}})").find("tracking.max_step_degrees"),
            std::string::npos);
  EXPECT_NE(
      refusal(R"({"tracking": {"bind_step_degrees": 91}})").find("tracking.bind_step_degrees"),
      std::string::npos);
  EXPECT_NE(
      refusal(R"({"tracking": {"rest_blend_degrees": -1}})").find("tracking.rest_blend_degrees"),
      std::string::npos);
  EXPECT_NE(refusal(R"({"tracking": {"side_lead": 1.5}})").find("tracking.side_lead"),
            std::string::npos);
  EXPECT_NE(refusal(R"({"tracking": {"max_splits": 9}})").find("tracking.max_splits"),
            std::string::npos);
  EXPECT_NE(refusal(R"({"tracking": {"split_share": 1.5}})").find("tracking.split_share"),
            std::string::npos);
  EXPECT_NE(refusal(R"({"tracking": {"steps": 3}})").find("tracking.steps"), std::string::npos);
}

}  // namespace
}  // namespace isoskin
