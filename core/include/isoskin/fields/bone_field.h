#pragma once
// A bone's baked field (DESIGN.md "Baking"): f = t_r(d) and grad f sampled on OpenVDB grids over
// the bone's support box. The grids are hidden here so that only the few files that build or
// read them see OpenVDB's headers.

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "isoskin/base/params.h"
#include "isoskin/fields/compact_support.h"
#include "isoskin/fields/field_bound.h"
#include "isoskin/fields/hrbf.h"

namespace isoskin {

/// Everything known about one bone's field besides its voxels.
struct BoneFieldInfo {
  std::string bone;                     ///< joint name
  int joint = -1;                       ///< Rig::joints index
  glm::dvec3 start{0.0}, end{0.0};      ///< the bone segment, model rest frame
  glm::dmat4 restFrame{1.0};            ///< bone-local to model rest frame (rigid; boneRestFrame)
  double radius = 0.0;                  ///< r of t_r, model units
  glm::dvec3 boxMin{0.0}, boxMax{0.0};  ///< support box, bone-local; f = 0 outside it
  FieldBound bound;                     ///< where the HRBF is trusted (field_bound.h)
  double voxelSize = 0.0;               ///< model units
  size_t samples = 0;                   ///< HRBF centres, end caps included
  size_t endCaps = 0;
  HrbfFitReport fit;
  size_t activeVoxels = 0;  ///< voxels stored in the value grid (tiles not counted)
  size_t activeTiles = 0;   ///< constant tiles in the value grid
  size_t memoryBytes = 0;   ///< both grids
  double fitSeconds = 0.0, bakeSeconds = 0.0;
};

class BoneField {
 public:
  struct Grids;  // defined in core/fields/bone_field_grids.h (OpenVDB)

  BoneField() = default;
  BoneField(BoneFieldInfo info, std::shared_ptr<const Grids> grids);

  const BoneFieldInfo& info() const { return info_; }
  const std::shared_ptr<const Grids>& grids() const { return grids_; }
  bool empty() const { return grids_ == nullptr; }

  /// True when `p` (model rest frame) lies in the support box, where f can be non-zero.
  bool inSupport(const glm::dvec3& p) const;

 private:
  BoneFieldInfo info_;
  std::shared_ptr<const Grids> grids_;
  glm::dmat4 modelToLocal_{1.0};
};

/// Trilinear sampling of one field. Not thread-safe: make one per thread (it owns OpenVDB value
/// accessors, whose caches make repeated nearby lookups cheap). The field must outlive it.
class FieldSampler {
 public:
  explicit FieldSampler(const BoneField& field);
  ~FieldSampler();
  FieldSampler(FieldSampler&&) noexcept;
  FieldSampler& operator=(FieldSampler&&) noexcept;

  /// f and grad f at `p`, both in the model rest frame (grad f points inward); f = 0 and
  /// grad f = 0 outside the support box.
  FieldSample sample(const glm::dvec3& p);

  /// The map from the model rest frame to the grids' index space (voxel units), and the
  /// support box there: sample(p) is sampleIndex(modelToIndex() * p). Callers that move the
  /// field (a posed bone) fold their own transform into it once per pose.
  const glm::dmat4& modelToIndex() const;
  const glm::dvec3& indexBoxMin() const;
  const glm::dvec3& indexBoxMax() const;
  /// f and grad f (model rest frame) at the index-space point `ijk`; zero outside the box.
  FieldSample sampleIndex(const glm::dvec3& ijk);
  /// The same, f alone or grad f alone (half the lookups each).
  double sampleValueIndex(const glm::dvec3& ijk);
  glm::dvec3 sampleGradientIndex(const glm::dvec3& ijk);
  bool inIndexBox(const glm::dvec3& ijk) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// All bones' fields for one rig, with the parameters that made them.
struct BakedFields {
  std::string model;  ///< the rig's name
  ImplicitSkinningParams params;
  std::vector<BoneField> bones;
  /// The field of joint `joint`, or nullptr when it has none.
  const BoneField* findJoint(int joint) const;
  /// The field of the bone named `name`, or nullptr.
  const BoneField* findBone(const std::string& name) const;
};

}  // namespace isoskin
