#pragma once
// File > Export animation in the background: the document's model, clip, frame rate and posing
// deformed frame by frame (isoskin/skinning/deform_sequence.h) into a FrameSink
// (isoskin/io/frame_sink.h) in a worker thread (QtConcurrent). The UI polls its JobProgress
// and sets the cancel flag, as for the bake (bake_job.h); a cancelled or failed export leaves no
// file (the sinks write atomically).
//
// The worker makes its own deformer instead of borrowing the document's: ImplicitDeformer::deform
// changes the deformer (the last frame's base and corrections, the posed global field, its
// per-thread samplers), and the document's one serves the viewport on the UI thread at every
// frame of playback, scrub or pose change, so sharing it would need a lock that stalls the UI
// for a frame's correction at a time. The worker's copy shares the baked grids (read-only), so it
// costs the skin binding and per-vertex buffers, not another bake; and it keeps the fields it was
// started with when the document re-bakes or opens another model meanwhile.

#include <memory>
#include <string>
#include <vector>

#include <QFutureWatcher>
#include <QObject>
#include <QString>
#include <QTimer>

#include "document_pose.h"
#include "isoskin/base/params.h"
#include "isoskin/io/frame_sink.h"
#include "isoskin/ui/animation_export.h"
#include "job_progress.h"

namespace isoskin {
struct BakedFields;
}

namespace isoskin::ui {

class RigDocument;

/// Everything the worker needs, taken from the document when the export starts.
struct ExportRequest {
  std::shared_ptr<const Rig> rig;
  std::shared_ptr<const BakedFields> fields;  // implicit only
  ImplicitSkinningParams params;              // implicit: its composition and correction
  std::string method;                         // implicit, lbs, dqs or deltamush
  std::string path;
  ExportOptions options;  // glTF mode, cache axes, clip name (poseAt is set by runExport)
  DocumentPose pose;
  std::vector<int> frames;
};

/// The request for `what` on the document as it is now. Throws InputError naming the file or
/// the choice: an unknown format, an unknown method, implicit without fields, frames outside
/// the clip.
ExportRequest makeExportRequest(const RigDocument& doc, const AnimationExport& what);

struct ExportResult {
  enum class Status { Done, Cancelled, Failed } status = Status::Failed;
  std::string error;  // names the file
  std::string path;
  std::string written;  // the sink's description of the files
  std::string method, clip;
  size_t frames = 0, vertices = 0;
  std::vector<std::string> notes, warnings;  // the sink's, and the file size
  double seconds = 0.0;
};

/// Makes the deformer and writes every frame. Never throws: failures and cancellation are in the
/// result's status.
ExportResult runExport(const ExportRequest& request, std::shared_ptr<JobProgress> progress);

/// One line for the status bar or the error dialog: what was written (files, frames, size, notes,
/// warnings), that it was cancelled, or why it failed.
QString exportSummary(const ExportResult& result);

/// Runs one export at a time in the background.
class ExportJob : public QObject {
  Q_OBJECT

 public:
  explicit ExportJob(QObject* parent = nullptr);
  /// Cancels a running export and waits for it.
  ~ExportJob() override;

  /// Starts `request`; false when an export is running.
  bool start(const ExportRequest& request);
  /// Asks the running export to stop at its next frame.
  void cancel();
  /// From start() until finished() is emitted.
  bool isRunning() const { return running_; }
  bool isCancelling() const;
  /// 0 to 100.
  int percent() const;

 signals:
  void started();
  /// About ten times a second while running.
  void progressChanged(int percent);
  void finished(const ExportResult& result);

 private:
  QFutureWatcher<ExportResult> watcher_;
  std::shared_ptr<JobProgress> progress_;
  QTimer timer_;
  bool running_ = false;
};

}  // namespace isoskin::ui
