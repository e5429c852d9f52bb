#include "rig_document_impl.h"

#include <algorithm>
#include <stdexcept>

#include <QtConcurrent/QtConcurrentRun>

namespace isoskin::ui {

void RigDocument::Impl::startBake() {
  if (rig == nullptr) return;
  if (watcher.isRunning()) {
    progress->cancel = true;
    restartWhenDone = true;
    return;
  }
  restartWhenDone = false;
  progress = std::make_shared<BakeProgress>();
  std::shared_ptr<const BakedFields> reuse = deformerRig == rig ? fields : nullptr;
  RigFields reuseGeometry = reuse != nullptr ? geometry : RigFields{};
  baking = true;
  watcher.setFuture(QtConcurrent::run(runBake, rig, params, reuse, reuseGeometry, progress));
  bakeStatus = "baking";
  bakeProgress = 0;
  bakeMessage = "baking...";
  progressTimer.start();
  emit self->bakeStateChanged();
}

void RigDocument::Impl::pollProgress() {
  if (progress == nullptr) return;
  static const char* stages[] = {"sampling", "baking", "iso-surfaces", "deformer"};
  const int stage = std::clamp(progress->stage.load(), 0, 3);
  const int pct = std::clamp(progress->percent.load(), 0, 100);
  bakeProgress = stage == 1 ? pct : stage == 0 ? 0 : 100;
  bakeStatus = QString("%1 %2%").arg(stages[stage]).arg(pct);
  bakeMessage = progress->cancel ? "cancelling..." : bakeStatus;
  emit self->bakeStateChanged();
}

void RigDocument::Impl::bakeDone() {
  progressTimer.stop();
  BakeResult r = watcher.result();
  const bool current = r.rig == rig;
  bool ok = false;
  QString error;
  if (r.status == BakeResult::Status::Done && current) {
    fields = r.fields;
    geometry = std::move(r.geometry);
    haveGeometry = true;
    setDeformer(r.deformer);
    deformerRig = r.rig;
    bakeStatus = QString("baked in %1 s").arg(r.seconds, 0, 'f', 2);
    bakeProgress = 100;
    ok = true;
    bakeMessage = bakeStatus;
    if (!r.warnings.empty())
      bakeMessage += QString("; %1 warning(s): %2")
                         .arg(r.warnings.size())
                         .arg(QString::fromStdString(r.warnings.front()));
  } else if (r.status == BakeResult::Status::Cancelled) {
    bakeStatus = "cancelled";
    bakeProgress = 0;
    bakeMessage = "cancelled: the previous fields are kept";
  } else if (r.status == BakeResult::Status::Failed) {
    bakeStatus = "failed: " + QString::fromStdString(r.error);
    bakeMessage = bakeStatus;
    if (current) error = QString::fromStdString(r.error);
  }
  baking = false;
  trimSoon.start();  // the fields replaced, or the cancelled bake's buffers
  emit self->bakeStateChanged();
  if (!error.isEmpty()) emit self->errorOccurred("The bake failed", error);
  if (restartWhenDone) {
    startBake();
    return;
  }
  if (ok) updateScene();
  emit self->bakeFinished(ok);
}

bool RigDocument::setParams(const ImplicitSkinningParams& params) {
  try {
    validateParams(params, "parameters");
  } catch (const std::exception& e) {
    emit errorOccurred("Invalid parameters", QString::fromStdString(e.what()));
    emit paramsChanged(impl_->params);
    return false;
  }
  impl_->params = params;
  emit paramsChanged(params);
  impl_->startBake();
  return true;
}

ImplicitSkinningParams RigDocument::params() const {
  return impl_->params;
}

void RigDocument::rebake() {
  impl_->fields.reset();  // a re-bake from scratch
  impl_->startBake();
}

void RigDocument::cancelBake() {
  impl_->restartWhenDone = false;
  if (impl_->watcher.isRunning()) impl_->progress->cancel = true;
}

bool RigDocument::isBaking() const {
  return impl_->baking;
}

bool RigDocument::hasFields() const {
  return impl_->deformer != nullptr && impl_->deformerRig == impl_->rig;
}

std::shared_ptr<const BakedFields> RigDocument::fields() const {
  return hasFields() ? impl_->fields : nullptr;
}

QString RigDocument::bakeStatus() const {
  return impl_->bakeStatus;
}

QString RigDocument::bakeMessage() const {
  return impl_->bakeMessage;
}

int RigDocument::bakeProgress() const {
  return impl_->bakeProgress;
}

}  // namespace isoskin::ui
