#pragma once
// Implicit skinning in tracking mode for the viewport (correction.mode = tracking,
// core/implicit/README.md "Tracking"): the frame shown is tracked along the document's sequence
// (DocumentPose) by the document's deformer in a worker thread (QtConcurrent), so playback,
// scrubbing and posing never block the UI. The deformer's cache of states (iso_tracker.h) makes
// the next frame of playback one step and a jump resume from the nearest checkpoint.
//
// One job at a time, and the deformer is used by that job alone (the document does not deform
// with a tracking deformer on the UI thread). A request on the running job's way (the same
// deformer and sequence, a later frame) waits for it; any other cancels it at its next sub-step,
// and the states it reached stay cached. Only the newest waiting request is kept, so playback
// drops the frames it cannot track in time instead of queueing them.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <QFutureWatcher>
#include <QObject>
#include <QTimer>
#include <glm/glm.hpp>

#include "document_pose.h"
#include "isoskin/implicit/correction.h"
#include "isoskin/rig/rig.h"
#include "job_progress.h"

namespace isoskin {
class ImplicitDeformer;
}

namespace isoskin::ui {

struct TrackingRequest {
  std::shared_ptr<ImplicitDeformer> deformer;  // in tracking mode, made for `rig`
  std::shared_ptr<const Rig> rig;
  DocumentPose pose;
  int frame = 0;

  /// The same deformer, rig and sequence of poses (frames of it resume from each other's states).
  bool sameSequence(const TrackingRequest& o) const {
    return deformer == o.deformer && rig == o.rig && pose.clip == o.pose.clip &&
           pose.fps == o.pose.fps && pose.rotations == o.pose.rotations;
  }
  bool operator==(const TrackingRequest& o) const { return sameSequence(o) && frame == o.frame; }
};

struct TrackedFrame {
  enum class Status { Done, Cancelled, Failed } status = Status::Failed;
  TrackingRequest request;
  std::vector<glm::vec3> positions;     // per file vertex, posed model frame
  std::vector<Correction> corrections;  // the deformer's records of the frame
  std::string error;
};

/// Tracks request.frame of the request's sequence. Never throws: failures and cancellation are
/// in the result's status.
TrackedFrame runTracking(const TrackingRequest& request, std::shared_ptr<JobProgress> progress);

class TrackingJob : public QObject {
  Q_OBJECT

 public:
  explicit TrackingJob(QObject* parent = nullptr);
  /// Cancels the running job and waits for it.
  ~TrackingJob() override;

  /// Tracks `request` now, after the running job (when it is on its way), or instead of it.
  /// Nothing when it is running or waiting already.
  void request(const TrackingRequest& request);
  /// Drops the waiting request and stops the running one at its next sub-step.
  void cancel();
  bool isRunning() const { return running_.has_value(); }
  /// The frame the running job tracks to, or -1.
  int runningFrame() const { return running_ ? running_->frame : -1; }
  /// 0 to 100 of the running job's frames.
  int percent() const;

 signals:
  /// About ten times a second while a job runs (a job shorter than that says nothing).
  void progressChanged(int frame, int percent);
  /// Every job's end, cancelled ones too; the next waiting one has started by then.
  void finished(const TrackedFrame& result);

 private:
  void launch(const TrackingRequest& request);

  QFutureWatcher<TrackedFrame> watcher_;
  std::shared_ptr<JobProgress> progress_;
  std::optional<TrackingRequest> running_, waiting_;
  QTimer timer_;
};

}  // namespace isoskin::ui
