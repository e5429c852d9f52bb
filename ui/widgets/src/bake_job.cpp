#include "bake_job.h"

#include <chrono>

#include "isoskin/base/error.h"
#include "isoskin/fields/field_bake.h"
#include "isoskin/fields/iso_surface.h"

namespace isoskin::ui {

bool sameFieldParams(const ImplicitSkinningParams& a, const ImplicitSkinningParams& b) {
  const SamplingParams &s = a.sampling, &t = b.sampling;
  return s.mode == t.mode && s.perBone == t.perBone && s.h == t.h && s.minSamples == t.minSamples &&
         s.endCaps == t.endCaps && a.field.radiusScale == b.field.radiusScale &&
         a.field.resolution == b.field.resolution;
}

BakeResult runBake(std::shared_ptr<const Rig> rig, ImplicitSkinningParams params,
                   std::shared_ptr<const BakedFields> reuse, RigFields reuseGeometry,
                   std::shared_ptr<BakeProgress> progress) {
  BakeResult result;
  result.rig = rig;
  result.params = params;
  const auto t0 = std::chrono::steady_clock::now();
  try {
    validateParams(params, "parameters");
    if (reuse != nullptr && sameFieldParams(reuse->params, params)) {
      result.fields = reuse;
      result.geometry = std::move(reuseGeometry);
    } else {
      progress->stage = 0;
      result.geometry = makeRigFields(*rig, params.sampling, result.warnings);
      if (progress->wasInterrupted(0)) throw Cancelled();
      progress->stage = 1;
      result.fields = std::make_shared<const BakedFields>(
          bakeFields(*rig, result.geometry.samples, params, *progress));
      progress->stage = 2;
      result.geometry.surfaces.clear();
      const size_t n = result.fields->bones.size();
      for (size_t b = 0; b < n; ++b) {
        if (progress->wasInterrupted(static_cast<int>(100 * b / std::max<size_t>(1, n))))
          throw Cancelled();
        const BoneField& field = result.fields->bones[b];
        if (!field.empty())
          result.geometry.surfaces.push_back({field.info().joint, isoSurface(field, 0.5)});
      }
    }
    progress->stage = 3;
    if (progress->wasInterrupted(100)) throw Cancelled();
    if (result.fields->bones.empty())
      result.warnings.push_back("no bone has enough vertices for a field: no implicit skinning");
    else
      result.deformer = std::make_shared<ImplicitDeformer>(*rig, *result.fields, params);
    result.status = BakeResult::Status::Done;
  } catch (const Cancelled&) {
    result.status = BakeResult::Status::Cancelled;
  } catch (const std::exception& e) {
    result.status = BakeResult::Status::Failed;
    result.error = e.what();
  }
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return result;
}

}  // namespace isoskin::ui
