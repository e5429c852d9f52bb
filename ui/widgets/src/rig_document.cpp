#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>

#include <QSettings>

#include "document_pose.h"
#include "freed_memory.h"
#include "import_limits_settings.h"
#include "rig_document_impl.h"

namespace isoskin::ui {

const char* const RigDocument::kDefaultModel = "default";

std::vector<glm::vec3> RigDocument::Impl::baseSkinned(const Pose& pose, const std::string& name) {
  std::unique_ptr<Deformer>& d = baseDeformers[name];
  if (d == nullptr) d = makeBaseDeformer(*rig, name);
  std::vector<glm::vec3> out;
  d->deform(pose, out);
  return out;
}

int RigDocument::Impl::frames() const {
  if (rig == nullptr || clip < 0 || static_cast<size_t>(clip) >= rig->clips.size()) return 1;
  return static_cast<int>(std::lround(rig->clips[static_cast<size_t>(clip)].duration * fps)) + 1;
}

Pose RigDocument::Impl::currentPose() const {
  return DocumentPose{clip, fps, rotations}.at(*rig, frame);
}

void RigDocument::Impl::setDeformer(std::shared_ptr<ImplicitDeformer> d) {
  tracking.cancel();
  tracked.reset();
  trackingFailed.reset();
  trackingCancelled.reset();
  deformer = std::move(d);
}

bool RigDocument::Impl::tracks() const {
  return deformer != nullptr && deformerRig == rig &&
         deformer->params().correction.mode == CorrectionMode::Tracking &&
         method.split('|').contains("implicit");
}

TrackingRequest RigDocument::Impl::wanted() const {
  return TrackingRequest{deformer, rig, DocumentPose{clip, fps, rotations}, frame};
}

void RigDocument::Impl::updateScene() {
  if (rig == nullptr) return;
  if (!tracks()) {
    trackingCancelled.reset();  // shown again later, the implicit mesh is asked for again
    return showScene(currentPose(), nullptr);
  }
  const TrackingRequest want = wanted();
  if (trackingCancelled && !(*trackingCancelled == want)) trackingCancelled.reset();
  if (tracked != nullptr && tracked->request == want) {
    note.clear();
    return showScene(currentPose(), tracked.get());
  }
  if (trackingFailed && *trackingFailed == want) {
    note = "implicit failed: " + trackingError;
    return showScene(currentPose(), nullptr);
  }
  // A cancelled frame is not asked again (a job on the way to it may finish as the cancel
  // comes): the cancel stands until the frame, the pose, the deformer or the method changes.
  QString what = QString("implicit: tracking frame %1").arg(frame);
  if (trackingCancelled)
    what += " cancelled";
  else
    tracking.request(want);
  if (tracked == nullptr) {
    note = what + ", showing its base skinning";
    return showScene(currentPose(), nullptr);
  }
  note = what + QString(", showing frame %1").arg(tracked->request.frame);
  showScene(tracked->request.pose.at(*rig, tracked->request.frame), tracked.get());
}

void RigDocument::Impl::trackingDone(const TrackedFrame& r) {
  if (r.request.deformer == deformer && r.request.rig == rig) {  // else replaced meanwhile
    if (r.status == TrackedFrame::Status::Done) {
      tracked = std::make_shared<const TrackedFrame>(r);
      updateScene();
    } else if (r.status == TrackedFrame::Status::Failed) {
      trackingFailed = r.request;
      trackingError = QString::fromStdString(r.error);
      updateScene();
    } else if (trackingCancelled) {
      updateScene();                     // says which frame the user cancelled, and asks nothing
    } else if (!tracking.isRunning()) {  // cancelled, and not for another request
      note = QString("implicit: tracking frame %1 cancelled").arg(r.request.frame);
      emit self->sceneChanged(false);
    }
  }
  // Once the scene shows the result; while another frame runs, its progress says it.
  if (!tracking.isRunning()) emit self->trackingStateChanged();
}

void RigDocument::Impl::showScene(const Pose& pose, const TrackedFrame* implicit) {
  std::vector<MeshInstance> meshes;
  size_t corrected = 0;
  corrections.clear();
  const bool trackingMode = tracks();
  if (!trackingMode) note.clear();
  for (const QString& m : method.split('|')) {
    if (m == "implicit") {
      if (implicit != nullptr) {
        corrections = implicit->corrections;
        corrected = meshes.size();
        meshes.push_back({"implicit", implicit->positions});
        continue;
      }
      if (!trackingMode && deformer != nullptr && deformerRig == rig) {
        MeshInstance mesh{"implicit", {}};
        try {
          deformer->deform(pose, mesh.positions);
          corrections = deformer->lastCorrections();
          corrected = meshes.size();
          meshes.push_back(std::move(mesh));
          continue;
        } catch (const std::exception& e) {
          note = QString("implicit failed: %1").arg(e.what());
        }
      } else if (!trackingMode) {
        note = "implicit: the fields are not baked yet, showing its base skinning";
      }
      const std::string base = baseMethodName(params.correction.base);
      meshes.push_back(
          {base + (trackingMode ? " (tracking)" : " (no fields)"), baseSkinned(pose, base)});
    } else {
      meshes.push_back({m.toUpper().toStdString(), baseSkinned(pose, m.toStdString())});
    }
  }
  shown = makeRigScene(*rig, pose, std::move(meshes), haveGeometry ? &geometry : nullptr);
  shown.correctedMesh = corrected;
  setCorrections(shown, corrections);
  shown.selectedBone = selectedBone;
  shown.highlightedVertex = highlighted;
  const bool first = newModel;
  newModel = false;
  emit self->sceneChanged(first);
}

void RigDocument::Impl::loadSettings() {
  QSettings s;
  if (s.contains("view/layers")) {
    LayerSet set;
    for (const QString& name : s.value("view/layers").toStringList()) {
      Layer l;
      if (parseLayer(name.toStdString(), l)) set.set(l, true);
    }
    layers = set;
  }
  const QString m = s.value("view/method", method).toString();
  if (RigDocument::methods().contains(m)) method = m;
  fps = std::clamp(s.value("timeline/fps", fps).toDouble(), 1.0, 240.0);
  if (s.contains("params/json")) {
    try {
      params = paramsFromJson(s.value("params/json").toString().toStdString(), "settings");
    } catch (const std::exception&) {
      params = ImplicitSkinningParams{};  // settings from another version: defaults
    }
  }
  importLimits = storedImportLimits();
}

RigDocument::RigDocument(QObject* parent) : QObject(parent), impl_(std::make_unique<Impl>()) {
  impl_->self = this;
  connect(&impl_->importJob, &ImportJob::finished, this,
          [this](const ImportResult& r) { impl_->importDone(r); });
  connect(&impl_->tracking, &TrackingJob::finished, this,
          [this](const TrackedFrame& r) { impl_->trackingDone(r); });
  connect(&impl_->tracking, &TrackingJob::progressChanged, this,
          [this](int, int) { emit trackingStateChanged(); });
  impl_->loadSettings();
  impl_->progressTimer.setInterval(100);
  impl_->trimSoon.setSingleShot(true);
  impl_->trimSoon.setInterval(300);
  connect(&impl_->trimSoon, &QTimer::timeout, this, &returnFreedMemory);
  connect(&impl_->progressTimer, &QTimer::timeout, this, [this]() { impl_->pollProgress(); });
  connect(&impl_->watcher, &QFutureWatcher<BakeResult>::finished, this,
          [this]() { impl_->bakeDone(); });
}

RigDocument::~RigDocument() {
  if (impl_->watcher.isRunning()) {
    impl_->progress->cancel = true;
    impl_->watcher.waitForFinished();
  }
}

void RigDocument::saveSettings() const {
  QSettings s;
  QStringList on;
  for (size_t l = 0; l < kLayerCount; ++l)
    if (impl_->layers.on[l]) on << layerName(static_cast<Layer>(l));
  s.setValue("view/layers", on);
  s.setValue("view/method", impl_->method);
  s.setValue("timeline/fps", impl_->fps);
  s.setValue("params/json", QString::fromStdString(paramsToJson(impl_->params)));
}

QString RigDocument::path() const {
  return impl_->path;
}

std::shared_ptr<const Rig> RigDocument::rig() const {
  return impl_->rig;
}

QString RigDocument::modelPath() const {
  return impl_->path == kDefaultModel ? QString("arm") : impl_->path;
}

QStringList RigDocument::clips() const {
  QStringList out;
  if (impl_->rig != nullptr)
    for (const AnimationClip& c : impl_->rig->clips)
      out << QString::fromStdString(c.name);
  return out;
}

QStringList RigDocument::methods() {
  return {"implicit", "lbs", "dqs", "deltamush", "lbs|dqs", "lbs|implicit", "dqs|implicit"};
}

void RigDocument::setMethod(const QString& method) {
  if (!methods().contains(method)) return;
  impl_->method = method;
  emit methodChanged(method);
  impl_->updateScene();
}

QString RigDocument::method() const {
  return impl_->method;
}

void RigDocument::setLayerVisible(Layer layer, bool visible) {
  impl_->layers.set(layer, visible);
  emit layersChanged();
}

LayerSet RigDocument::layers() const {
  return impl_->layers;
}

void RigDocument::setClip(int clip) {
  if (impl_->rig == nullptr || clip < -1 || clip >= static_cast<int>(impl_->rig->clips.size()))
    return;
  impl_->clip = clip;
  impl_->frame = 0;
  emit timelineChanged();
  impl_->updateScene();
  emit frameChanged(0);
}

int RigDocument::clip() const {
  return impl_->clip;
}

int RigDocument::frameCount() const {
  return impl_->frames();
}

void RigDocument::setFrame(int frame) {
  impl_->frame = std::clamp(frame, 0, impl_->frames() - 1);
  impl_->updateScene();
  emit frameChanged(impl_->frame);
}

int RigDocument::frame() const {
  return impl_->frame;
}

void RigDocument::setFps(double fps) {
  impl_->fps = std::clamp(fps, 1.0, 240.0);
  impl_->frame = std::min(impl_->frame, impl_->frames() - 1);
  emit timelineChanged();
}

double RigDocument::fps() const {
  return impl_->fps;
}

void RigDocument::setJointRotation(int joint, float rx, float ry, float rz) {
  if (impl_->rig == nullptr || joint < 0 || static_cast<size_t>(joint) >= impl_->rig->joints.size())
    return;
  impl_->rotations[joint] = {rx, ry, rz};
  emit poseChanged();
  impl_->updateScene();
}

std::map<int, glm::vec3> RigDocument::jointRotations() const {
  return impl_->rotations;
}

glm::vec3 RigDocument::jointRotation(int joint) const {
  const auto it = impl_->rotations.find(joint);
  return it != impl_->rotations.end() ? it->second : glm::vec3(0.0f);
}

void RigDocument::resetPose() {
  impl_->rotations.clear();
  emit poseChanged();
  impl_->updateScene();
}

void RigDocument::selectBone(int bone) {
  if (bone < -1 || bone >= static_cast<int>(impl_->shown.bones.size())) bone = -1;
  impl_->selectedBone = bone;
  emit boneSelected(bone);
  impl_->updateScene();
}

int RigDocument::selectedBone() const {
  return impl_->selectedBone;
}

void RigDocument::highlightVertex(int vertex) {
  const int n = impl_->shown.meshes.empty()
                    ? 0
                    : static_cast<int>(impl_->shown.meshes.front().positions.size());  // all alike
  impl_->highlighted = vertex >= 0 && vertex < n ? vertex : -1;
  impl_->shown.highlightedVertex = impl_->highlighted;
  emit vertexHighlighted(impl_->highlighted);
}

int RigDocument::highlightedVertex() const {
  return impl_->highlighted;
}

const SceneInput& RigDocument::sceneInput() const {
  return impl_->shown;
}

const std::vector<Correction>& RigDocument::corrections() const {
  return impl_->corrections;
}

bool RigDocument::isTracking() const {
  return impl_->tracking.isRunning();
}

int RigDocument::trackingFrame() const {
  return impl_->tracking.runningFrame();
}

int RigDocument::trackingPercent() const {
  return impl_->tracking.percent();
}

void RigDocument::cancelTracking() {
  Impl& d = *impl_;
  if (d.rig != nullptr && d.tracks()) d.trackingCancelled = d.wanted();
  d.tracking.cancel();
}

QString RigDocument::sceneNote() const {
  return impl_->note;
}

}  // namespace isoskin::ui
