#include "isoskin/fields/fit_and_bake.h"

#include "isoskin/fields/bone_samples.h"
#include "isoskin/fields/field_bake.h"

namespace isoskin {

BakedFields fitAndBakeFields(const Rig& rig, const ImplicitSkinningParams& params,
                             Progress& progress, std::vector<std::string>* warnings) {
  std::vector<std::string> local;
  const std::vector<BoneSamples> samples =
      selectSamples(rig, params.sampling, warnings != nullptr ? *warnings : local);
  return bakeFields(rig, samples, params, progress);
}

}  // namespace isoskin
