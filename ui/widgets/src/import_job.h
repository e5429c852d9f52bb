#pragma once
// Opening a model in the background: loadRigIsolated (isoskin/rig/import_sandbox.h) reads the
// file in the isoskin-import worker process under the import limits, called from a worker
// thread (QtConcurrent) so that the UI keeps repainting meanwhile. Cancel sets the JobProgress
// flag, which loadRigIsolated polls every 20 ms: it kills the worker process and throws
// Cancelled. The rig reaches the UI thread whole, or not at all.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <QFutureWatcher>
#include <QObject>
#include <QString>
#include <QStringList>

#include "isoskin/rig/import_sandbox.h"
#include "job_progress.h"

namespace isoskin::ui {

/// A model file (or "default", the built-in arm) and animation files bound to it by joint name.
struct ImportRequest {
  QString path;
  QStringList anims;
  ImportLimits limits;
};

struct ImportResult {
  enum class Status { Done, Cancelled, Failed } status = Status::Failed;
  QString path;
  QStringList anims;
  std::shared_ptr<const Rig> rig;     // Done: valid, with at least one triangle
  std::vector<std::string> warnings;  // what the import repaired or noticed
  std::string error;                  // Failed: names the file
};

/// Reads the request's model (the built-in arm in this process, files in the worker) and checks
/// that the document can show it (validateRig, at least one triangle). Never throws: failures
/// and cancellation are in the result's status.
ImportResult runImport(const ImportRequest& request, Progress& progress);

/// Runs one import at a time in the background.
class ImportJob : public QObject {
  Q_OBJECT

 public:
  explicit ImportJob(QObject* parent = nullptr);
  /// Cancels a running import (its worker process is killed) and waits for it.
  ~ImportJob() override;

  /// Starts reading `request`. An import running is cancelled and replaced: this one starts
  /// once that one has stopped, and finished() is emitted for this one only.
  void start(const ImportRequest& request);
  /// Stops the running import (finished() says Cancelled) and drops a replacement waiting.
  void cancel();
  /// From start() until finished() is emitted.
  bool isRunning() const { return running_; }

 signals:
  void finished(const ImportResult& result);

 private:
  void launch(const ImportRequest& request);

  QFutureWatcher<ImportResult> watcher_;
  std::shared_ptr<JobProgress> progress_;
  std::optional<ImportRequest> next_;  // started when the cancelled one has stopped
  bool running_ = false;
};

}  // namespace isoskin::ui
