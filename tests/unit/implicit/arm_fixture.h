#pragma once
// The default arm (radius 1, length 10, elbow at z = 5), its fields baked once with the default
// parameters, and its quality rest state: shared by the implicit tests.

#include "isoskin/fields/fit_and_bake.h"
#include "isoskin/quality/quality_metrics.h"
#include "isoskin/rig/default_rig.h"

namespace isoskin::test {

struct Arm {
  Rig rig = makeArmRig();
  BakedFields fields = fitAndBakeFields(rig, ImplicitSkinningParams{});
  QualityRest rest = makeQualityRest(rig);
};

inline const Arm& arm() {
  static const Arm a;
  return a;
}

}  // namespace isoskin::test
