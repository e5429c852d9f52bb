#include "isoskin/implicit/field_composition.h"
#include "isoskin/fields/fit_and_bake.h"

#include <cmath>

#include <gtest/gtest.h>

#include "isoskin/implicit/global_field.h"
#include "isoskin/implicit/implicit_deformer.h"
#include "isoskin/rig/default_rig.h"

namespace isoskin {
namespace {

FieldSample sample(double value, const glm::dvec3& gradient) {
  FieldSample s;
  s.value = value;
  s.gradient = gradient;
  return s;
}

CompositionParams noBulge() {
  CompositionParams p;
  p.bulge = false;
  return p;
}

TEST(FieldComposition, MaxTakesTheLargerField) {
  const FieldSample a = sample(0.3, {1, 0, 0}), b = sample(0.6, {0, 1, 0});
  EXPECT_EQ(composeMax(a, b).value, 0.6);
  EXPECT_EQ(composeMax(a, b).gradient, glm::dvec3(0, 1, 0));
  EXPECT_EQ(composeMax(b, a).gradient, glm::dvec3(0, 1, 0));
}

TEST(FieldComposition, ControllerCurve) {
  const CompositionParams p;  // blend up to 35 degrees, union from 90
  EXPECT_EQ(blendController(0.0, p), 1.0);
  EXPECT_EQ(blendController(glm::radians(35.0), p), 1.0);
  EXPECT_EQ(blendController(glm::radians(90.0), p), 0.0);
  EXPECT_EQ(blendController(glm::radians(170.0), p), 0.0);
  EXPECT_NEAR(blendController(glm::radians(62.5), p), 0.5, 1e-12);
  double last = 1.0;
  for (double deg = 0.0; deg <= 180.0; deg += 1.0) {
    const double k = blendController(glm::radians(deg), p);
    EXPECT_LE(k, last + 1e-15);  // decreasing
    last = k;
  }
  EXPECT_NEAR(gradientAngle({1, 0, 0}, {0, 2, 0}), 0.5 * 3.14159265358979, 1e-12);
  EXPECT_EQ(gradientAngle({1, 0, 0}, {0, 0, 0}), 0.0);
}

// Far from a joint one of the two fields is 0 (compact support): every operator is max there,
// value and gradient, and also where one field is 1 (deep inside).
TEST(FieldComposition, FallsBackToMaxWhereAFieldVanishes) {
  for (const bool bulge : {false, true}) {
    CompositionParams p;
    p.bulge = bulge;
    for (double f = 0.0; f <= 1.0; f += 0.05)
      for (double k : {0.0, 0.5, 1.0}) {
        const FieldSample a = sample(f, {0.3, -0.2, 0.9}), zero = sample(0.0, {0, 0, 0});
        const FieldSample one = sample(1.0, {0, 0, 0});
        EXPECT_DOUBLE_EQ(composeBlendAt(a, zero, k, p).value, f);
        EXPECT_DOUBLE_EQ(composeBlendAt(zero, a, k, p).value, f);
        if (f > 0.0) {
          EXPECT_EQ(composeBlendAt(zero, a, k, p).gradient, a.gradient);
        }
        EXPECT_DOUBLE_EQ(composeBlendAt(a, one, k, p).value, 1.0);
      }
  }
}

TEST(FieldComposition, BlendIsAboveMaxBoundedAndContinuous) {
  for (const bool bulge : {false, true}) {
    CompositionParams p;
    p.bulge = bulge;
    const double h = 1e-4;
    for (double k : {0.0, 0.3, 1.0})
      for (double f1 = 0.0; f1 <= 1.0; f1 += 0.01)
        for (double f2 = 0.0; f2 <= 1.0; f2 += 0.01) {
          const FieldSample a = sample(f1, {1, 0, 0}), b = sample(f2, {0, 1, 0});
          const double g = composeBlendAt(a, b, k, p).value;
          EXPECT_GE(g, std::max(f1, f2) - 1e-15);
          EXPECT_LE(g, 1.0);
          // Continuity: a small change of either field changes g by at most about as much.
          const double g1 = composeBlendAt(sample(f1 + h, a.gradient), b, k, p).value;
          const double g2 = composeBlendAt(a, sample(f2 + h, b.gradient), k, p).value;
          EXPECT_LT(std::abs(g1 - g), 3.0 * h);
          EXPECT_LT(std::abs(g2 - g), 3.0 * h);
        }
  }
}

// The gradient is dg/df1 grad f1 + dg/df2 grad f2 with the controller held constant: compare
// the partial derivatives with finite differences (grad f1 = x, grad f2 = y isolates them).
TEST(FieldComposition, GradientIsTheChainRuleAtFixedController) {
  const CompositionParams p;
  const double h = 1e-6;
  for (double k : {0.0, 0.4, 1.0})
    for (double f1 = 0.05; f1 < 1.0; f1 += 0.1)
      for (double f2 = 0.03; f2 < 1.0; f2 += 0.1) {
        if (std::abs(f1 - f2) < 1e-3) continue;  // the union's crease
        const FieldSample a = sample(f1, {1, 0, 0}), b = sample(f2, {0, 1, 0});
        const glm::dvec3 g = composeBlendAt(a, b, k, p).gradient;
        const double d1 = (composeBlendAt(sample(f1 + h, a.gradient), b, k, p).value -
                           composeBlendAt(sample(f1 - h, a.gradient), b, k, p).value) /
                          (2 * h);
        const double d2 = (composeBlendAt(a, sample(f2 + h, b.gradient), k, p).value -
                           composeBlendAt(a, sample(f2 - h, b.gradient), k, p).value) /
                          (2 * h);
        EXPECT_NEAR(g.x, d1, 1e-5) << f1 << " " << f2 << " k " << k;
        EXPECT_NEAR(g.y, d2, 1e-5) << f1 << " " << f2 << " k " << k;
      }
}

// Where the gradients agree the blend fills the joint (above max); where they oppose it is
// union (plus the bulge when asked).
TEST(FieldComposition, BlendsWhereGradientsAgreeAndUnitesWhereTheyOppose) {
  const CompositionParams flat = noBulge();
  const FieldSample a = sample(0.45, {1, 0, 0});
  const FieldSample agree = sample(0.45, {0.95, 0.31, 0}), oppose = sample(0.45, {-1, 0, 0});
  EXPECT_GT(composeBlend(a, agree, flat).value, 0.5);
  EXPECT_DOUBLE_EQ(composeBlend(a, oppose, flat).value, 0.45);
  const CompositionParams withBulge;
  EXPECT_GT(composeBlend(a, oppose, withBulge).value, 0.45 + 0.5 * withBulge.bulgeHeight);
  EXPECT_DOUBLE_EQ(compose(CompositionOperator::Max, a, agree, flat).value, 0.45);
}

// The bulge is a contact's: where the other field is far from its surface it adds next to
// nothing, so skin far from any contact does not move when the gradients' angle changes.
TEST(FieldComposition, TheBulgeStaysNearTheOtherSurface) {
  const CompositionParams withBulge;
  const FieldSample own = sample(0.48, {1, 0, 0});
  const double far = composeBlend(own, sample(0.07, {-1, 0, 0}), withBulge).value - 0.48;
  const double near = composeBlend(own, sample(0.4, {-1, 0, 0}), withBulge).value - 0.48;
  EXPECT_LT(far, 0.1 * withBulge.bulgeHeight);
  EXPECT_GT(near, 0.75 * withBulge.bulgeHeight);
}

// The angle (degrees) between the composed gradients on the two sides of the crease where two
// fields, gradients (1, 0, 0) and `b`, are equal, on the iso-surface g = iso (g(m, m) grows
// with m over the range searched).
double creaseTurn(const glm::dvec3& b, double iso, const CompositionParams& p) {
  double lo = 0.01, hi = 0.99;
  for (int k = 0; k < 60; ++k) {
    const double m = 0.5 * (lo + hi);
    (composeBlend(sample(m, {1, 0, 0}), sample(m, b), p).value < iso ? lo : hi) = m;
  }
  const double m = 0.5 * (lo + hi), e = 1e-6;
  const glm::dvec3 one = composeBlend(sample(m + e, {1, 0, 0}), sample(m, b), p).gradient;
  const glm::dvec3 two = composeBlend(sample(m, {1, 0, 0}), sample(m + e, b), p).gradient;
  return glm::degrees(gradientAngle(one, two));
}

// A vertex tracks its own rest iso value, which is not always 1/2, so the contact crease must be
// on every iso-surface the vertices track: where two bones' fields are equal, the composed
// gradient jumps by more than the march's contact angle between the two sides, at the iso values
// 0.3, 0.5 and 0.7. Where the gradients agree, the blend is smooth across: no crease, no contact.
// (Without the bulge; with it, see the next test.)
TEST(FieldComposition, TheUnionCreaseIsOnEveryIsoSurface) {
  const CorrectionParams correction;  // contact_degrees
  const glm::dvec3 opposed(std::cos(glm::radians(130.0)), std::sin(glm::radians(130.0)), 0);
  const glm::dvec3 agreeing(std::cos(glm::radians(20.0)), std::sin(glm::radians(20.0)), 0);
  for (const double iso : {0.3, 0.5, 0.7}) {
    EXPECT_GT(creaseTurn(opposed, iso, noBulge()), correction.contactDegrees) << iso;
    EXPECT_LT(creaseTurn(agreeing, iso, noBulge()), 1.0) << iso;
  }
}

// With the bulge (the default operator) the crease is softer than the union's, most on the low
// iso-surfaces, but a vertex is corrected only while its rest iso value is within
// confidence_iso_zero of 1/2 (skin_binding.h): over that range, for gradients 110 degrees apart
// or more (a limb folding onto another), the crease still turns by more than the contact angle.
// Measured: 55 to 73 degrees at 110, 76 to 96 at 130, 108 to 125 at 150 (at 90 degrees apart,
// 40 to 54: there the penetration rule, at 45 degrees, declares the contact).
TEST(FieldComposition, TheBulgedCreaseIsOnEveryIsoSurfaceThatIsCorrected) {
  const CorrectionParams correction;
  const CompositionParams withBulge;
  for (const double degrees : {110.0, 130.0, 150.0}) {
    const glm::dvec3 b(std::cos(glm::radians(degrees)), std::sin(glm::radians(degrees)), 0);
    for (int i = 1; i < 20; ++i) {  // inside the range, whose ends have confidence 0
      const double iso = 0.5 + correction.confidenceIsoZero * (i / 10.0 - 1.0);
      EXPECT_GT(creaseTurn(b, iso, withBulge), correction.contactDegrees)
          << "gradients " << degrees << " degrees apart, iso " << iso;
    }
  }
}

TEST(GlobalField, PairsAreNeighbouringBonesAndFarFromTheJointItIsMax) {
  const Rig arm = makeArmRig();
  const BakedFields fields = fitAndBakeFields(arm, ImplicitSkinningParams{});
  GlobalField field(arm, fields, CompositionParams{});
  ASSERT_EQ(field.boneCount(), 2u);
  EXPECT_EQ(field.parentBone(0), -1);
  EXPECT_EQ(field.parentBone(1), 0);
  EXPECT_EQ(field.boneOfJoint(2), 1);  // the wrist has no field: its forearm's
  EXPECT_EQ(field.pairOperator(1), CompositionOperator::Blend);
  GlobalField::Evaluator eval(field);
  // Near the shoulder and near the wrist only one field reaches: the global field is it.
  for (const glm::dvec3 p : {glm::dvec3(1.0, 0.0, 1.0), glm::dvec3(0.0, 0.9, 9.0)}) {
    const GlobalSample g = eval.evaluate(p);
    const FieldSample own = eval.boneField(p.z < 5.0 ? 0 : 1, p);
    const FieldSample other = eval.boneField(p.z < 5.0 ? 1 : 0, p);
    EXPECT_EQ(other.value, 0.0);
    EXPECT_EQ(g.value, own.value);
    EXPECT_EQ(g.gradient, own.gradient);
  }
  // At the elbow both reach and the blend is at least max.
  const glm::dvec3 elbow(1.0, 0.0, 5.0);
  EXPECT_GE(eval.evaluate(elbow).value,
            std::max(eval.boneField(0, elbow).value, eval.boneField(1, elbow).value));
  field.setJointOperator(arm, "elbow", CompositionOperator::Max);
  EXPECT_EQ(field.pairOperator(1), CompositionOperator::Max);
  GlobalField::Evaluator maxEval(field);
  EXPECT_EQ(maxEval.evaluate(elbow).value,
            std::max(eval.boneField(0, elbow).value, eval.boneField(1, elbow).value));
  // Posed: the forearm's field moves with the elbow's skinning matrix.
  const glm::dvec3 rest(0.0, 1.0, 8.0);
  const FieldSample atRest = eval.boneField(1, rest);
  EXPECT_NEAR(atRest.value, 0.5, 0.02);
  Pose pose = restPose(arm);
  applyRotations(arm, {{1, glm::angleAxis(glm::radians(90.0f), glm::vec3(1, 0, 0))}}, pose);
  const std::vector<glm::mat4> skinning = skinningMatrices(arm, pose);
  field.setPose(skinning);
  GlobalField::Evaluator posed(field);
  const glm::dvec3 moved(glm::dmat4(skinning[1]) * glm::dvec4(rest, 1.0));
  EXPECT_NEAR(posed.boneField(1, moved).value, atRest.value, 1e-6);
  const glm::dvec3 turned = glm::dmat3(skinning[1]) * atRest.gradient;
  EXPECT_LT(glm::length(posed.boneField(1, moved).gradient - turned), 1e-6);
}

// The sampler reads a stencil inside one leaf straight from the leaf and falls back to the
// accessor across leaf borders: along a line through many borders the trilinear field has no
// jump, and the index-space entry points agree with sample().
TEST(FieldSampler, LeafFastPathIsContinuousAcrossLeafBorders) {
  const Rig arm = makeArmRig();
  const BakedFields fields = fitAndBakeFields(arm, ImplicitSkinningParams{});
  FieldSampler sampler(fields.bones[0]);
  const int n = 4000;
  double last = -1.0, worstJump = 0.0;
  for (int i = 0; i <= n; ++i) {
    const glm::dvec3 p(-1.6 + 3.2 * i / n, 0.37, 2.0 + 0.5 * i / n);
    const FieldSample s = sampler.sample(p);
    const glm::dvec3 ijk(sampler.modelToIndex() * glm::dvec4(p, 1.0));
    EXPECT_EQ(sampler.sampleValueIndex(ijk), s.value);
    EXPECT_EQ(sampler.sampleGradientIndex(ijk), s.gradient);
    if (last >= 0.0) worstJump = std::max(worstJump, std::abs(s.value - last));
    last = s.value;
  }
  // 3.2 units in 4000 steps: |grad f| <= 1.2 / r moves f by at most about 1e-3 a step.
  EXPECT_LT(worstJump, 2e-3);
}

}  // namespace
}  // namespace isoskin
