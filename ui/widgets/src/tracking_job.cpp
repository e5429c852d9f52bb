#include "tracking_job.h"

#include <QtConcurrent/QtConcurrentRun>

#include "isoskin/base/error.h"
#include "isoskin/implicit/implicit_deformer.h"

namespace isoskin::ui {

TrackedFrame runTracking(const TrackingRequest& request, std::shared_ptr<JobProgress> progress) {
  TrackedFrame result;
  result.request = request;
  try {
    const Rig& rig = *request.rig;
    const PoseAtFrame poseAt = [&](int frame) { return request.pose.at(rig, frame); };
    request.deformer->deformFrame(request.frame, poseAt, result.positions, *progress);
    result.corrections = request.deformer->lastCorrections();
    result.status = TrackedFrame::Status::Done;
  } catch (const Cancelled&) {
    result.status = TrackedFrame::Status::Cancelled;
  } catch (const std::exception& e) {
    result.status = TrackedFrame::Status::Failed;
    result.error = e.what();
  }
  return result;
}

TrackingJob::TrackingJob(QObject* parent) : QObject(parent) {
  timer_.setInterval(100);
  connect(&timer_, &QTimer::timeout, this,
          [this]() { emit progressChanged(runningFrame(), percent()); });
  connect(&watcher_, &QFutureWatcher<TrackedFrame>::finished, this, [this]() {
    timer_.stop();
    running_.reset();
    const TrackedFrame result = watcher_.result();
    if (waiting_) {
      const TrackingRequest next = *waiting_;
      waiting_.reset();
      launch(next);
    }
    emit finished(result);
  });
}

TrackingJob::~TrackingJob() {
  if (watcher_.isRunning()) {
    progress_->cancel = true;
    watcher_.waitForFinished();
  }
}

void TrackingJob::request(const TrackingRequest& request) {
  if (!running_) return launch(request);
  if (*running_ == request) {
    // Asked again after something else cancelled it: it runs again once it has stopped.
    if (progress_->cancel)
      waiting_ = request;
    else
      waiting_.reset();
    return;
  }
  waiting_ = request;
  if (!request.sameSequence(*running_) || request.frame < running_->frame) progress_->cancel = true;
}

void TrackingJob::cancel() {
  waiting_.reset();
  if (running_) progress_->cancel = true;
}

int TrackingJob::percent() const {
  return running_ && progress_ != nullptr ? progress_->percent.load() : 0;
}

void TrackingJob::launch(const TrackingRequest& request) {
  progress_ = std::make_shared<JobProgress>();
  running_ = request;
  watcher_.setFuture(QtConcurrent::run(runTracking, request, progress_));
  timer_.start();
}

}  // namespace isoskin::ui
