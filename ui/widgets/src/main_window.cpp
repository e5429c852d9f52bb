#include "isoskin/ui/main_window.h"

#include "main_window_impl.h"

#include <stdexcept>

#include <QAction>
#include <QCloseEvent>
#include <QDockWidget>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QMenuBar>
#include <QMessageBox>
#include <QMimeData>
#include <QPointer>
#include <QSettings>
#include <QStatusBar>
#include <QTimer>

#include "bones_dock.h"
#include "diagnostics_dock.h"
#include "export_dialog.h"
#include "export_job.h"
#include "import_limits_dialog.h"
#include "isoskin/ui/rig_document.h"
#include "job_status.h"
#include "layers_dock.h"
#include "method_bar.h"
#include "params_dock.h"
#include "timeline_dock.h"
#include "vtk_views.h"

namespace isoskin::ui {

namespace {

constexpr int kMaxRecent = 8;

}  // namespace

// The viewport shows the document's scene and layers; the first scene of a
// model is framed, and so is a change between one mesh and several.
void MainWindow::Impl::wireViewport() {
  viewport->onVertexPicked = [this](int v) { doc->highlightVertex(v); };
  connect(doc.get(), &RigDocument::sceneChanged, self, [this](bool newModel) {
    Scene& scene = viewport->scene();
    // One mesh or several side by side frame differently: the second would start off screen.
    const bool sideBySide = scene.input().meshes.size() > 1;
    scene.setInput(doc->sceneInput());
    scene.setLayers(doc->layers());
    if (newModel || sideBySide != (scene.input().meshes.size() > 1))
      self->frameModel();
    else
      viewport->render();
    const QString note = doc->sceneNote();
    if (!note.isEmpty())
      self->statusBar()->showMessage(note);
    else if (self->statusBar()->currentMessage().startsWith("implicit"))
      self->statusBar()->clearMessage();
  });
  connect(doc.get(), &RigDocument::layersChanged, self, [this]() {
    viewport->scene().setLayers(doc->layers());
    viewport->render();
  });
  connect(doc.get(), &RigDocument::vertexHighlighted, self, [this](int v) {
    viewport->scene().setHighlightedVertex(v);
    viewport->render();
  });
}

// The title, recent files, warnings and errors, and the window's own signals.
void MainWindow::Impl::wireWindow() {
  connect(doc.get(), &RigDocument::warning, self,
          [this](const QString& w) { self->statusBar()->showMessage("warning: " + w); });
  connect(doc.get(), &RigDocument::errorOccurred, self,
          [this](const QString& title, const QString& text) { showError(title, text); });
  connect(doc.get(), &RigDocument::modelLoaded, self, [this](const QString& path) {
    const bool arm = path == RigDocument::kDefaultModel;
    self->setWindowTitle(
        QString("isoskin - %1").arg(arm ? QString("default arm") : QFileInfo(path).fileName()));
    if (!arm) addRecent(path);
  });
  connect(doc.get(), &RigDocument::modelLoaded, self, &MainWindow::modelLoaded);
  connect(doc.get(), &RigDocument::bakeFinished, self, &MainWindow::bakeFinished);
  connect(doc.get(), &RigDocument::frameChanged, self, &MainWindow::frameChanged);
  connect(doc.get(), &RigDocument::vertexHighlighted, self, &MainWindow::vertexHighlighted);
}

// The import's busy bar and Cancel in the status bar.
void MainWindow::Impl::wireImport() {
  importStatus = new JobStatus("import", "Cancel import", self);
  self->statusBar()->addPermanentWidget(importStatus);
  importStatus->onCancel = [this]() { doc->cancelImport(); };
  connect(doc.get(), &RigDocument::importStarted, self, [this](const QString& path) {
    importStatus->begin("opening " + QFileInfo(path).fileName(), true);
  });
  connect(doc.get(), &RigDocument::importCancelled, self, [this](const QString& path) {
    self->statusBar()->showMessage("opening " + QFileInfo(path).fileName() +
                                   " cancelled: the current model stays");
  });
  connect(doc.get(), &RigDocument::importFinished, self, [this](bool ok) {
    importStatus->end();
    emit self->importFinished(ok);
  });
}

// The export job's progress and Cancel in the status bar, and its result.
void MainWindow::Impl::wireExport() {
  exportJob = std::make_unique<ExportJob>();
  exportStatus = new JobStatus("export", "Cancel export", self);
  self->statusBar()->addPermanentWidget(exportStatus);
  exportStatus->onCancel = [this]() { exportJob->cancel(); };
  connect(exportJob.get(), &ExportJob::started, self,
          [this]() { exportStatus->begin("exporting", false); });
  connect(exportJob.get(), &ExportJob::progressChanged, self, [this](int percent) {
    exportStatus->setPercent(percent);
    if (exportJob->isCancelling()) exportStatus->showCancelling();
  });
  connect(exportJob.get(), &ExportJob::finished, self, [this](const ExportResult& result) {
    exportStatus->end();
    const QString message = exportSummary(result);
    if (result.status == ExportResult::Status::Failed)
      showError("Export failed", message);
    else
      self->statusBar()->showMessage(message);
    emit self->exportFinished(result.status == ExportResult::Status::Done, message);
  });
}

// A frame that takes long to track (a jump, a changed pose: the way from the nearest state)
// shows its progress and Cancel in the status bar; the frames of playback end before that.
void MainWindow::Impl::wireTracking() {
  trackingStatus = new JobStatus("tracking", "Cancel tracking", self);
  self->statusBar()->addPermanentWidget(trackingStatus);
  trackingStatus->onCancel = [this]() { doc->cancelTracking(); };
  connect(doc.get(), &RigDocument::trackingStateChanged, self, [this, shown = -1]() mutable {
    if (!doc->isTracking()) {
      shown = -1;
      return trackingStatus->end();
    }
    if (trackingStatus->isHidden() || doc->trackingFrame() != shown) {
      shown = doc->trackingFrame();
      trackingStatus->begin(QString("tracking frame %1").arg(shown), false);
    }
    trackingStatus->setPercent(doc->trackingPercent());
  });
}

void MainWindow::Impl::buildUi() {
  viewport = new Viewport(self);
  self->setCentralWidget(viewport);
  wireViewport();
  bones = new BonesDock(*doc, self);
  self->addDockWidget(Qt::LeftDockWidgetArea, bones);
  params = new ParamsDock(*doc, self);
  self->addDockWidget(Qt::RightDockWidgetArea, params);
  diagnostics = new DiagnosticsDock(*doc, self);
  self->addDockWidget(Qt::BottomDockWidgetArea, diagnostics);
  timeline = new TimelineDock(*doc, self);
  self->addDockWidget(Qt::BottomDockWidgetArea, timeline);
  self->splitDockWidget(diagnostics, timeline, Qt::Vertical);
  // The Layers menu does the same; the dock is there for those who want the
  // boxes in view.
  layers = new LayersDock(*doc, self);
  self->addDockWidget(Qt::LeftDockWidgetArea, layers);
  layers->hide();
  self->addToolBar(new MethodBar(*doc, self));
  wireWindow();
  wireImport();
  wireExport();
  wireTracking();
  self->setAcceptDrops(true);
  self->statusBar()->showMessage("ready");
}

void MainWindow::Impl::buildMenus() {
  QMenu* file = self->menuBar()->addMenu("&File");
  QAction* open = file->addAction("&Open...", self, [this]() {
    const QString f =
        QFileDialog::getOpenFileName(self, "Open a rigged model", QString(),
                                     "Rigged models (*.gltf *.glb *.fbx *.dae);;All files (*)");
    if (!f.isEmpty()) self->openFile(f);
  });
  open->setShortcut(QKeySequence::Open);
  file->addAction("Open the &default arm", self, [this]() { self->openDefaultRig(); });
  recentMenu = file->addMenu("Open &recent");
  file->addSeparator();
  QAction* exportAction =
      file->addAction("&Export animation...", self, [this]() { self->showExportDialog(); });
  exportAction->setObjectName("exportAction");
  exportAction->setShortcut(QKeySequence("Ctrl+E"));
  file->addSeparator();
  file->addAction("Import &limits...", self, [this]() { self->showImportLimitsDialog(); })
      ->setObjectName("importLimitsAction");
  file->addSeparator();
  QAction* quit = file->addAction("&Quit", self, [this]() { self->close(); });
  quit->setShortcut(QKeySequence::Quit);

  QMenu* view = self->menuBar()->addMenu("&Layers");
  for (size_t l = 0; l < kLayerCount; ++l)
    view->addAction(layers->action(static_cast<Layer>(l)));
  view->addSeparator();
  QAction* reset = view->addAction("&Frame the model", self, [this]() { self->frameModel(); });
  reset->setShortcut(QKeySequence("Ctrl+R"));
  QAction* playAction =
      view->addAction("&Play / pause", self, [this]() { timeline->togglePlaying(); });
  playAction->setShortcut(QKeySequence("Ctrl+P"));

  QMenu* windows = self->menuBar()->addMenu("&Panels");
  for (QDockWidget* d : self->findChildren<QDockWidget*>())
    windows->addAction(d->toggleViewAction());
  refreshRecentMenu();
}

void MainWindow::Impl::showError(const QString& title, const QString& text) {
  if (error != nullptr) error->close();
  error = new QMessageBox(QMessageBox::Critical, title, text, QMessageBox::Ok, self);
  error->setAttribute(Qt::WA_DeleteOnClose);
  error->open();
  self->statusBar()->showMessage(title + ": " + text);
}

void MainWindow::Impl::addRecent(const QString& file) {
  QSettings settings;
  QStringList recent = settings.value("recentFiles").toStringList();
  const QString abs = QFileInfo(file).absoluteFilePath();
  recent.removeAll(abs);
  recent.prepend(abs);
  while (recent.size() > kMaxRecent)
    recent.removeLast();
  settings.setValue("recentFiles", recent);
  refreshRecentMenu();
}

void MainWindow::Impl::refreshRecentMenu() {
  if (recentMenu == nullptr) return;
  recentMenu->clear();
  const QStringList recent = QSettings().value("recentFiles").toStringList();
  for (const QString& f : recent)
    recentMenu->addAction(f, self, [this, f]() { self->openFile(f); });
  recentMenu->setEnabled(!recent.isEmpty());
}

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent), impl_(std::make_unique<Impl>()) {
  impl_->self = this;
  setObjectName("isoskinMainWindow");
  resize(1280, 800);
  impl_->doc = std::make_unique<RigDocument>();
  impl_->buildUi();
  impl_->buildMenus();
  QSettings s;
  restoreGeometry(s.value("window/geometry").toByteArray());
  restoreState(s.value("window/state").toByteArray());
  openDefaultRig();
}

MainWindow::~MainWindow() = default;

void MainWindow::showExportDialog() {
  if (impl_->exportDialog != nullptr) {
    impl_->exportDialog->raise();
    return;
  }
  auto* dialog = new ExportDialog(*impl_->doc, this);
  dialog->setAttribute(Qt::WA_DeleteOnClose);
  dialog->onExport = [this](const AnimationExport& what) { return exportAnimation(what); };
  impl_->exportDialog = dialog;
  dialog->open();
}

QDialog* MainWindow::exportDialog() const {
  return impl_->exportDialog;
}

void MainWindow::showImportLimitsDialog() {
  if (impl_->importLimitsDialog != nullptr) {
    impl_->importLimitsDialog->raise();
    return;
  }
  auto* dialog = new ImportLimitsDialog(*impl_->doc, this);
  dialog->setAttribute(Qt::WA_DeleteOnClose);
  connect(dialog, &QDialog::accepted, this, [this]() {
    const ImportLimits l = impl_->doc->importLimits();
    statusBar()->showMessage(QString("import limits: %1 MiB, %2 s of CPU (%3 s wall clock), "
                                     "from the next file opened")
                                 .arg(l.memoryBytes / 1048576)
                                 .arg(l.cpuSeconds, 0, 'g', 6)
                                 .arg(l.wallSeconds, 0, 'g', 6));
  });
  impl_->importLimitsDialog = dialog;
  dialog->open();
}

QDialog* MainWindow::importLimitsDialog() const {
  return impl_->importLimitsDialog;
}

bool MainWindow::exportAnimation(const AnimationExport& what) {
  try {
    if (impl_->exportJob->isRunning())
      throw std::runtime_error("an export is running: wait for it or cancel it");
    return impl_->exportJob->start(makeExportRequest(*impl_->doc, what));
  } catch (const std::exception& e) {
    impl_->showError("Cannot export", QString::fromStdString(e.what()));
    return false;
  }
}

void MainWindow::cancelExport() {
  impl_->exportJob->cancel();
}

bool MainWindow::isExporting() const {
  return impl_->exportJob->isRunning();
}

void MainWindow::dragEnterEvent(QDragEnterEvent* event) {
  if (event->mimeData()->hasUrls()) event->acceptProposedAction();
}

void MainWindow::dropEvent(QDropEvent* event) {
  const QList<QUrl> urls = event->mimeData()->urls();
  if (urls.isEmpty()) return;
  event->acceptProposedAction();
  // The first file is the model; more files are animations bound to it by joint
  // name.
  QStringList anims;
  for (int i = 1; i < urls.size(); ++i)
    anims << urls[i].toLocalFile();
  openFile(urls.front().toLocalFile(), anims);
}

void MainWindow::showEvent(QShowEvent* event) {
  QMainWindow::showEvent(event);
  // Framed again once the viewport has its real size.
  QTimer::singleShot(0, this, [this]() { frameModel(); });
}

void MainWindow::frameModel() {
  impl_->viewport->scene().frameCamera();
  impl_->viewport->render();
}

void MainWindow::closeEvent(QCloseEvent* event) {
  QSettings s;
  s.setValue("window/geometry", saveGeometry());
  s.setValue("window/state", saveState());
  impl_->doc->saveSettings();
  QMainWindow::closeEvent(event);
}

}  // namespace isoskin::ui
