#include <QFileInfo>

#include "rig_document_impl.h"

namespace isoskin::ui {

void RigDocument::open(const QString& file, const QStringList& animFiles) {
  Impl& d = *impl_;
  const ImportRequest request{file, animFiles, d.importLimits};
  if (file == kDefaultModel && animFiles.isEmpty()) {
    // Built in this process in a few milliseconds: no worker, no wait.
    d.importJob.cancel();
    d.importDone(runImport(request, noProgress()));
    return;
  }
  d.importJob.start(request);
  emit importStarted(file);
}

void RigDocument::Impl::importDone(const ImportResult& r) {
  if (r.status == ImportResult::Status::Done) {
    for (const std::string& w : r.warnings)
      emit self->warning(QString::fromStdString(w));
    install(r);
    trimSoon.start();  // the model replaced
  } else if (r.status == ImportResult::Status::Failed) {
    emit self->errorOccurred("Cannot open " + QFileInfo(r.path).fileName(),
                             QString::fromStdString(r.error));
  } else {
    emit self->importCancelled(r.path);
  }
  if (r.path != kDefaultModel || !r.anims.isEmpty())
    emit self->importFinished(r.status == ImportResult::Status::Done);
}

void RigDocument::Impl::install(const ImportResult& r) {
  if (watcher.isRunning()) {
    progress->cancel = true;
    restartWhenDone = true;
  }
  rig = r.rig;
  baseDeformers.clear();
  path = r.path;
  clip = rig->clips.empty() ? -1 : 0;
  frame = 0;
  rotations.clear();
  selectedBone = -1;
  highlighted = -1;
  fields.reset();
  setDeformer(nullptr);
  geometry = RigFields{};
  haveGeometry = false;
  newModel = true;
  bakeStatus = "not baked";
  emit self->bakeStateChanged();
  emit self->poseChanged();
  updateScene();
  emit self->timelineChanged();
  if (!restartWhenDone) startBake();
  emit self->modelLoaded(path);
}

bool RigDocument::isImporting() const {
  return impl_->importJob.isRunning();
}

void RigDocument::cancelImport() {
  impl_->importJob.cancel();
}

void RigDocument::setImportLimits(const ImportLimits& limits) {
  impl_->importLimits = limits;
}

ImportLimits RigDocument::importLimits() const {
  return impl_->importLimits;
}

}  // namespace isoskin::ui
