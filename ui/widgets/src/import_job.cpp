#include "import_job.h"

#include <QtConcurrent/QtConcurrentRun>

#include "isoskin/base/error.h"
#include "isoskin/rig/rig.h"

namespace isoskin::ui {

ImportResult runImport(const ImportRequest& request, Progress& progress) {
  ImportResult result;
  result.path = request.path;
  result.anims = request.anims;
  try {
    const std::string file = request.path.toStdString();
    std::vector<std::string> anims;
    for (const QString& a : request.anims)
      anims.push_back(a.toStdString());
    ImportReport report;
    auto rig =
        std::make_shared<Rig>(loadRigIsolated(file, anims, report, request.limits, progress));
    validateRig(*rig, file);
    if (rig->vertexCount() == 0 || rig->triangles.empty())
      throw InputError(file, "the model has no triangles to show");
    result.rig = std::move(rig);
    result.warnings = std::move(report.warnings);
    result.status = ImportResult::Status::Done;
  } catch (const Cancelled&) {
    result.status = ImportResult::Status::Cancelled;
  } catch (const std::exception& e) {
    result.status = ImportResult::Status::Failed;
    result.error = e.what();
  }
  return result;
}

ImportJob::ImportJob(QObject* parent) : QObject(parent) {
  connect(&watcher_, &QFutureWatcher<ImportResult>::finished, this, [this]() {
    if (next_.has_value()) {
      const ImportRequest next = std::move(*next_);
      next_.reset();
      launch(next);
      return;
    }
    running_ = false;
    emit finished(watcher_.result());
  });
}

ImportJob::~ImportJob() {
  if (watcher_.isRunning()) {
    progress_->cancel = true;
    watcher_.waitForFinished();
  }
}

void ImportJob::start(const ImportRequest& request) {
  running_ = true;
  if (watcher_.isRunning()) {
    progress_->cancel = true;
    next_ = request;
  } else {
    launch(request);
  }
}

void ImportJob::launch(const ImportRequest& request) {
  progress_ = std::make_shared<JobProgress>();
  // The progress is shared with the worker, which may outlive a cancel by one poll.
  watcher_.setFuture(QtConcurrent::run(
      [request, progress = progress_]() { return runImport(request, *progress); }));
}

void ImportJob::cancel() {
  next_.reset();
  if (running_) progress_->cancel = true;
}

}  // namespace isoskin::ui
