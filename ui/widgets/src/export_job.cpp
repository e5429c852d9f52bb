#include "export_job.h"

#include <chrono>

#include <QtConcurrent/QtConcurrentRun>

#include "isoskin/base/error.h"
#include "isoskin/fields/bone_field.h"
#include "isoskin/implicit/implicit_deformer.h"
#include "isoskin/io/frame_range.h"
#include "isoskin/skinning/deform_sequence.h"
#include "isoskin/ui/rig_document.h"

namespace isoskin::ui {

ExportRequest makeExportRequest(const RigDocument& doc, const AnimationExport& what) {
  ExportRequest r;
  r.rig = doc.rig();
  r.path = what.path.toStdString();
  r.method = what.method.toStdString();
  if (r.rig == nullptr) throw InputError(r.path, "no model is open");
  if (r.path.empty()) throw InputError("export", "no output file given");
  if (!isKnownOutput(r.path))
    throw InputError(r.path, std::string("not an output format: use ") + kOutputFormats);
  if (r.method == "implicit") {
    r.fields = doc.fields();
    if (r.fields == nullptr)
      throw InputError(r.path, "the implicit method has no fields for this model yet (" +
                                   doc.bakeStatus().toStdString() +
                                   "): wait for the bake, or export lbs, dqs or deltamush");
    r.params = doc.params();
  } else if (r.method != "lbs" && r.method != "dqs" && r.method != "deltamush") {
    throw InputError(r.path,
                     "unknown method '" + r.method + "': use implicit, lbs, dqs or deltamush");
  }
  const int count = doc.frameCount();
  if (what.first < 0 || what.first > what.last || what.last >= count || what.step < 1)
    throw InputError(r.path, "frames " + std::to_string(what.first) + " to " +
                                 std::to_string(what.last) + " step " + std::to_string(what.step) +
                                 " are not in the clip's frames 0 to " + std::to_string(count - 1));
  r.frames = FrameRange{what.first, what.last, what.step}.frames();
  r.pose = DocumentPose{doc.clip(), doc.fps(), doc.jointRotations()};
  r.options.gltf = what.gltfSkinned ? GltfMode::Skinned : GltfMode::Baked;
  r.options.cacheAxes = what.blenderAxes ? CacheAxes::Blender : CacheAxes::Model;
  if (doc.clip() >= 0) r.options.clipName = doc.clips().at(doc.clip()).toStdString();
  return r;
}

ExportResult runExport(const ExportRequest& request, std::shared_ptr<JobProgress> progress) {
  ExportResult result;
  result.path = request.path;
  result.method = request.method;
  result.clip = request.options.clipName;
  result.frames = request.frames.size();
  const auto t0 = std::chrono::steady_clock::now();
  try {
    const Rig& rig = *request.rig;
    result.vertices = rig.vertexCount();
    std::unique_ptr<Deformer> deformer;
    if (request.method == "implicit")
      deformer = std::make_unique<ImplicitDeformer>(rig, *request.fields, request.params);
    else
      deformer = makeBaseDeformer(rig, request.method);
    ExportOptions options = request.options;
    options.poseAt = [&](int frame) { return request.pose.at(rig, frame); };
    std::unique_ptr<FrameSink> sink = makeFrameSink(request.path, rig, options);
    deformSequence(request.frames, request.pose.fps, options.poseAt, *deformer, *sink, *progress);
    result.written = sink->describe();
    result.notes = sink->notes();
    result.warnings = sink->warnings();
    // The glTF writer reports its size; the point caches do not. OBJ frames are many files.
    if (result.notes.empty() && request.path.find("{frame}") == std::string::npos)
      result.notes.push_back(fileSizeNote(request.path));
    result.status = ExportResult::Status::Done;
  } catch (const Cancelled&) {
    result.status = ExportResult::Status::Cancelled;
  } catch (const std::exception& e) {
    result.status = ExportResult::Status::Failed;
    result.error = e.what();
    if (result.error.find(request.path) == std::string::npos)
      result.error = request.path + ": " + result.error;
  }
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return result;
}

QString exportSummary(const ExportResult& r) {
  const QString path = QString::fromStdString(r.path);
  if (r.status == ExportResult::Status::Cancelled)
    return QString("export cancelled: %1 not written").arg(path);
  if (r.status == ExportResult::Status::Failed) return QString::fromStdString(r.error);
  QString line =
      QString("exported %1 frame%2 of %3 vertices (%4, %5) to %6 in %7 s")
          .arg(r.frames)
          .arg(r.frames == 1 ? "" : "s")
          .arg(r.vertices)
          .arg(QString::fromStdString(r.method))
          .arg(r.clip.empty() ? QString("rest pose") : "clip " + QString::fromStdString(r.clip))
          .arg(QString::fromStdString(r.written))
          .arg(r.seconds, 0, 'f', 1);
  // The writers' lines start with the file's name, said once already.
  const std::string prefix = r.path + ": ";
  auto shorter = [&](const std::string& text) {
    return QString::fromStdString(text.rfind(prefix, 0) == 0 ? text.substr(prefix.size()) : text);
  };
  for (const std::string& note : r.notes)
    line += "; " + shorter(note);
  for (const std::string& warning : r.warnings)
    line += "; warning: " + shorter(warning);
  return line;
}

ExportJob::ExportJob(QObject* parent) : QObject(parent) {
  timer_.setInterval(100);
  connect(&timer_, &QTimer::timeout, this, [this]() { emit progressChanged(percent()); });
  connect(&watcher_, &QFutureWatcher<ExportResult>::finished, this, [this]() {
    timer_.stop();
    running_ = false;
    emit finished(watcher_.result());
  });
}

ExportJob::~ExportJob() {
  if (watcher_.isRunning()) {
    progress_->cancel = true;
    watcher_.waitForFinished();
  }
}

bool ExportJob::start(const ExportRequest& request) {
  if (running_) return false;
  progress_ = std::make_shared<JobProgress>();
  running_ = true;
  watcher_.setFuture(QtConcurrent::run(runExport, request, progress_));
  timer_.start();
  emit started();
  emit progressChanged(0);
  return true;
}

void ExportJob::cancel() {
  if (running_) progress_->cancel = true;
}

bool ExportJob::isCancelling() const {
  return running_ && progress_->cancel.load();
}

int ExportJob::percent() const {
  return progress_ != nullptr ? progress_->percent.load() : 0;
}

}  // namespace isoskin::ui
