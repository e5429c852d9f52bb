// MainWindow's public API that the app and the tests drive: each call forwards to the
// document, a dock or the viewport.

#include <stdexcept>

#include <QSettings>

#include "main_window_impl.h"

namespace isoskin::ui {

RigDocument& MainWindow::document() const {
  return *impl_->doc;
}

void MainWindow::openFile(const QString& path, const QStringList& anims) {
  impl_->doc->open(path, anims);
}

void MainWindow::openDefaultRig() {
  impl_->doc->open(RigDocument::kDefaultModel);
}

bool MainWindow::isImporting() const {
  return impl_->doc->isImporting();
}

void MainWindow::cancelImport() {
  if (!isImporting()) return;
  impl_->importStatus->showCancelling();
  impl_->doc->cancelImport();
}

QString MainWindow::modelPath() const {
  return impl_->doc->modelPath();
}

QStringList MainWindow::recentFiles() const {
  return QSettings().value("recentFiles").toStringList();
}

QStringList MainWindow::methods() {
  return RigDocument::methods();
}

void MainWindow::setMethod(const QString& method) {
  impl_->doc->setMethod(method);
}

QString MainWindow::method() const {
  return impl_->doc->method();
}

QAction* MainWindow::layerAction(Layer layer) const {
  return impl_->layers->action(layer);
}

LayerSet MainWindow::layers() const {
  return impl_->doc->layers();
}

QStringList MainWindow::clips() const {
  return impl_->doc->clips();
}

void MainWindow::setClip(int clip) {
  impl_->doc->setClip(clip);
}

int MainWindow::clip() const {
  return impl_->doc->clip();
}

int MainWindow::frameCount() const {
  return impl_->doc->frameCount();
}

void MainWindow::setFrame(int frame) {
  impl_->doc->setFrame(frame);
}

int MainWindow::frame() const {
  return impl_->doc->frame();
}

void MainWindow::setFps(double fps) {
  impl_->doc->setFps(fps);
}

void MainWindow::play() {
  impl_->timeline->play();
}

void MainWindow::pause() {
  impl_->timeline->pause();
}

bool MainWindow::isPlaying() const {
  return impl_->timeline->isPlaying();
}

void MainWindow::setJointRotation(int joint, float rx, float ry, float rz) {
  impl_->doc->setJointRotation(joint, rx, ry, rz);
}

void MainWindow::selectBone(int bone) {
  impl_->doc->selectBone(bone);
}

int MainWindow::selectedBone() const {
  return impl_->doc->selectedBone();
}

void MainWindow::highlightVertex(int vertex) {
  impl_->doc->highlightVertex(vertex);
}

int MainWindow::highlightedVertex() const {
  return impl_->doc->highlightedVertex();
}

void MainWindow::setParams(const ImplicitSkinningParams& params) {
  impl_->doc->setParams(params);
}

ImplicitSkinningParams MainWindow::params() const {
  return impl_->doc->params();
}

void MainWindow::rebake() {
  impl_->doc->rebake();
}

void MainWindow::cancelBake() {
  impl_->doc->cancelBake();
}

bool MainWindow::isBaking() const {
  return impl_->doc->isBaking();
}

bool MainWindow::hasFields() const {
  return impl_->doc->hasFields();
}

QString MainWindow::bakeStatus() const {
  return impl_->doc->bakeStatus();
}

const SceneInput& MainWindow::sceneInput() const {
  return impl_->doc->sceneInput();
}

const std::vector<Correction>& MainWindow::corrections() const {
  return impl_->doc->corrections();
}

QImage MainWindow::viewportImage() {
  impl_->viewport->render();
  return impl_->viewport->grabImage();
}

QImage MainWindow::chartImage() {
  return impl_->diagnostics->chart()->grabImage();
}

QWidget* MainWindow::viewportWidget() const {
  return impl_->viewport;
}

QWidget* MainWindow::chartWidget() const {
  return impl_->diagnostics->chart();
}

QPoint MainWindow::vertexPosition(int vertex) {
  return impl_->viewport->vertexPosition(vertex);
}

QPoint MainWindow::barPosition(int vertex) {
  return impl_->diagnostics->chart()->barPosition(vertex);
}

QMessageBox* MainWindow::errorDialog() const {
  return impl_->error;
}

}  // namespace isoskin::ui
