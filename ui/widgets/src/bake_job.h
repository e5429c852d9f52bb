#pragma once
// The background (re-)fit and bake of the inspector: samples, fields, iso-surfaces and the
// implicit deformer, made in a worker thread (QtConcurrent) while the UI goes on. The UI polls
// BakeProgress and sets its cancel flag; the job stops at the next check (core throws Cancelled).

#include <atomic>
#include <memory>
#include <string>
#include <vector>

#include "isoskin/base/params.h"
#include "isoskin/fields/bone_field.h"
#include "isoskin/implicit/implicit_deformer.h"
#include "isoskin/rig/rig.h"
#include "isoskin/ui/rig_scene.h"
#include "job_progress.h"

namespace isoskin::ui {

class BakeProgress : public JobProgress {
 public:
  std::atomic<int> stage{0};  // 0 sampling, 1 baking, 2 iso-surfaces, 3 deformer
};

struct BakeResult {
  enum class Status { Done, Cancelled, Failed } status = Status::Failed;
  std::string error;
  std::vector<std::string> warnings;
  std::shared_ptr<const Rig> rig;  // the rig it was made for (the deformer refers to it)
  ImplicitSkinningParams params;
  std::shared_ptr<const BakedFields> fields;
  RigFields geometry;
  std::shared_ptr<ImplicitDeformer> deformer;
  double seconds = 0.0;
};

/// Runs the whole job. Fields in `reuse` are kept when they were made with the same sampling
/// and field parameters (a change of composition or correction only re-makes the deformer).
/// Never throws: failures and cancellation are in the result's status.
BakeResult runBake(std::shared_ptr<const Rig> rig, ImplicitSkinningParams params,
                   std::shared_ptr<const BakedFields> reuse, RigFields reuseGeometry,
                   std::shared_ptr<BakeProgress> progress);

/// True when fields made with `a` can serve `b` (same sampling and field parameters).
bool sameFieldParams(const ImplicitSkinningParams& a, const ImplicitSkinningParams& b);

}  // namespace isoskin::ui
