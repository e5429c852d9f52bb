#pragma once
// The global field of a posed rig (DESIGN.md "Composition"): every bone's baked field carried by
// its joint's skinning matrix and the fields combined by the composition operators.
//
// Frames. The bones' fields are baked in the model rest frame. For a pose with skinning matrix
// S_j (model rest -> posed model frame, pose.h), the field of bone j at a posed point p is
// f_j(S_j^-1 p) and its gradient S_j^-T grad f_j (for a rigid S_j: the rest gradient rotated
// by S_j). Values are dimensionless (1/2 on the surface, 1 inside), gradients in 1 / model
// units, pointing inward.
//
// Composition. Bones meet at joints: the bone of a joint and the bone of its nearest ancestor
// joint that has a field are a pair, combined by the pair's operator (default: the gradient-based
// blend of field_composition.h). Everything else combines by max, so bones that are not
// neighbours (two thighs, an arm and the chest) meet in contact. The global value is the max over
// the single fields and the pairs; the blend never lowers max(f1, f2), so far from every joint the
// global field is plain max.

#include <cstdint>
#include <utility>
#include <vector>

#include <glm/glm.hpp>

#include "isoskin/base/params.h"
#include "isoskin/fields/bone_field.h"
#include "isoskin/fields/compact_support.h"
#include "isoskin/implicit/field_composition.h"
#include "isoskin/rig/rig.h"

namespace isoskin {

/// One evaluation of the global field: value, gradient (posed model frame) and the bone (index
/// into BakedFields::bones) whose field gave the value (for a pair, the one of the two with the
/// larger field), or -1 outside every field.
struct GlobalSample {
  double value = 0.0;
  glm::dvec3 gradient{0.0};
  int bone = -1;
};

class GlobalField {
 public:
  /// `fields` must outlive the global field. Pairs take params.jointOperator.
  GlobalField(const Rig& rig, const BakedFields& fields, const CompositionParams& params);

  size_t boneCount() const { return fields_.bones.size(); }
  const BakedFields& fields() const { return fields_; }
  const CompositionParams& params() const { return params_; }

  /// The bone paired with bone `bone` (its parent bone), or -1.
  int parentBone(size_t bone) const { return parent_[bone]; }
  /// The operator between bone `bone` and its parent bone. Per-joint choice: set it by the
  /// joint's name (Rig::joints) or bone index. Throws InputError for an unknown joint.
  CompositionOperator pairOperator(size_t bone) const { return operators_[bone]; }
  void setPairOperator(size_t bone, CompositionOperator op) { operators_[bone] = op; }
  void setJointOperator(const Rig& rig, const std::string& joint, CompositionOperator op);

  /// The bone of joint `joint` (Rig::joints index) or of its nearest ancestor joint with a
  /// field; -1 when none.
  int boneOfJoint(int joint) const { return jointBone_[static_cast<size_t>(joint)]; }

  /// Poses the fields: one skinning matrix per joint (skinningMatrices), affine and invertible.
  /// An empty vector is the rest pose (every matrix the identity).
  void setPose(const std::vector<glm::mat4>& skinning);

  /// Bones whose posed support box, grown by `margin` (model units), may hold `p` (posed);
  /// written to `out` (cleared first), in bone order. Tests the axis-aligned bounds, then the
  /// oriented box in index space (conservatively grown), so the list holds about the bones
  /// that evaluate() will sample.
  void candidates(const glm::dvec3& p, double margin, std::vector<uint16_t>& out) const;

  /// Sampling state of one thread: one FieldSampler per bone. Not thread-safe; the global field
  /// must outlive it and must not be re-posed while it evaluates.
  class Evaluator {
   public:
    explicit Evaluator(const GlobalField& field);
    /// The global field at posed `p`, looking only at the bones in `bones` (a list from
    /// candidates(); bones whose box does not hold p contribute 0 anyway).
    GlobalSample evaluate(const glm::dvec3& p, const std::vector<uint16_t>& bones);
    /// The same over every bone.
    GlobalSample evaluate(const glm::dvec3& p);
    /// evaluate(p, bones).value (the same bits), without the gradient's lookups where the
    /// value does not need them (a single field wins; pairs need both gradients for the blend's
    /// controller).
    double value(const glm::dvec3& p, const std::vector<uint16_t>& bones);
    double value(const glm::dvec3& p);
    /// Bone `bone`'s own field at posed `p` (value and posed gradient).
    FieldSample boneField(size_t bone, const glm::dvec3& p);
    /// boneField(bone, p).value (the same bits), without the gradient's lookups.
    double boneValue(size_t bone, const glm::dvec3& p);

   private:
    const GlobalField& field_;
    std::vector<FieldSampler> samplers_;
    std::vector<uint16_t> all_;
    // A field that is non-zero at the point: its value, and its gradient once it is needed.
    struct Hit {
      uint16_t bone;
      glm::dvec3 ijk;
      FieldSample sample;
      bool hasGradient;
    };
    const FieldSample& withGradient(Hit& h);
    GlobalSample compose(const glm::dvec3& p, const std::vector<uint16_t>& bones,
                         bool wantGradient);
    std::vector<Hit> hits_;
  };

 private:
  struct PosedBone {
    glm::dmat4 toRest{1.0};               // posed model -> rest model (S_j^-1)
    glm::dmat3 gradientMap{1.0};          // rest gradient -> posed gradient (S_j^-T)
    glm::dvec3 boxMin{0.0}, boxMax{0.0};  // posed support box's axis-aligned bounds
    // Posed model -> the grids' index space (FieldSampler::modelToIndex after S_j^-1), and
    // the support box there: the exact (oriented) box test before a point is sampled.
    glm::dmat4 toIndex{1.0};
    glm::dvec3 indexMin{0.0}, indexMax{0.0};
    double indexScale = 1.0;  // bound on toIndex's stretch of a model-space length
  };

  const BakedFields& fields_;
  CompositionParams params_;
  BlendController controller_;
  std::vector<int> parent_;
  std::vector<CompositionOperator> operators_;
  std::vector<int> jointBone_;
  std::vector<glm::dmat4> modelToIndex_;                     // per bone
  std::vector<std::pair<glm::dvec3, glm::dvec3>> indexBox_;  // per bone
  std::vector<PosedBone> posed_;
};

/// The rest iso value of each point (model rest frame): the global field at rest (DESIGN.md
/// "Correction"): what the correction pulls each vertex back to. Parallel, deterministic.
std::vector<double> restIsoValues(const GlobalField& field,
                                  const std::vector<glm::dvec3>& restPoints);

}  // namespace isoskin
