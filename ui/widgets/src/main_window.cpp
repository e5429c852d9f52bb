#include "isoskin/ui/main_window.h"

#include <algorithm>
#include <cmath>
#include <map>

#include <QAction>
#include <QApplication>
#include <QCheckBox>
#include <QCloseEvent>
#include <QComboBox>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QFutureWatcher>
#include <QHBoxLayout>
#include <QLabel>
#include <QListWidget>
#include <QMenuBar>
#include <QMessageBox>
#include <QMimeData>
#include <QPointer>
#include <QProgressBar>
#include <QPushButton>
#include <QSettings>
#include <QSlider>
#include <QStatusBar>
#include <QTimer>
#include <QToolBar>
#include <QVBoxLayout>
#include <QtConcurrent/QtConcurrentRun>

#include "bake_job.h"
#include "isoskin/rig/default_rig.h"
#include "isoskin/rig/pose.h"
#include "isoskin/rig/rig_import.h"
#include "isoskin/skinning/deformer.h"
#include "panels.h"
#include "vtk_views.h"

namespace isoskin::ui {

namespace {

constexpr int kMaxRecent = 8;
const char* const kDefaultModel = "default";

const char* layerTitle(Layer l) {
  switch (l) {
    case Layer::Mesh:
      return "&Mesh";
    case Layer::Skeleton:
      return "S&keleton";
    case Layer::IsoSurfaces:
      return "&Iso-surfaces";
    case Layer::Culling:
      return "&Culling regions";
    case Layer::Samples:
      return "HRBF &samples";
    case Layer::Correction:
      return "C&orrection magnitude";
    case Layer::StopReasons:
      return "S&top reasons";
  }
  return "?";
}

QString methodLabel(const QString& m) {
  if (m == "lbs") return "LBS";
  if (m == "dqs") return "DQS";
  if (m == "implicit") return "implicit";
  if (m == "lbs|dqs") return "LBS | DQS";
  if (m == "dqs|implicit") return "DQS | implicit";
  if (m == "lbs|implicit") return "LBS | implicit";
  if (m == "deltamush") return "Delta Mush";
  return m;
}

}  // namespace

struct MainWindow::Impl {
  MainWindow* self = nullptr;
  // The model.
  std::shared_ptr<const Rig> rig;
  QString path;
  QStringList anims;
  int clip = -1;
  int frame = 0;
  double fps = 30.0;
  std::map<int, glm::vec3> rotations;  // joint -> degrees
  QString method = "implicit";
  int selectedBone = -1;
  int highlighted = -1;
  LayerSet layers = LayerSet::defaults();
  bool framed = false;

  // Fields and the implicit deformer for `rig`.
  ImplicitSkinningParams params;
  std::shared_ptr<const BakedFields> fields;
  RigFields geometry;
  bool haveGeometry = false;
  std::shared_ptr<ImplicitDeformer> deformer;
  std::shared_ptr<const Rig> deformerRig;
  QString bakeStatus = "not baked";
  // LBS, DQS and Delta Mush for `rig`, made once per model (Delta Mush smooths the rest mesh
  // when it is made), not once per frame.
  std::map<std::string, std::unique_ptr<Deformer>> baseDeformers;
  std::vector<glm::vec3> baseSkinned(const Pose& pose, const std::string& name) {
    std::unique_ptr<Deformer>& d = baseDeformers[name];
    if (d == nullptr) d = makeBaseDeformer(*rig, name);
    std::vector<glm::vec3> out;
    d->deform(pose, out);
    return out;
  }

  // The running job.
  QFutureWatcher<BakeResult> watcher;
  std::shared_ptr<BakeProgress> progress;
  bool restartWhenDone = false;
  bool baking = false;  // from startBake until bakeDone has taken the result
  QTimer progressTimer;
  QTimer rebakeDelay;

  // What is shown.
  SceneInput shown;
  std::vector<Correction> corrections;
  PerVertexValues chartValues;

  // Widgets.
  Viewport* viewport = nullptr;
  ChartView* chart = nullptr;
  ParamsPanel* paramsPanel = nullptr;
  QListWidget* boneList = nullptr;
  QSlider* rot[3] = {nullptr, nullptr, nullptr};
  QComboBox* methodBox = nullptr;
  QComboBox* clipBox = nullptr;
  QSlider* timeline = nullptr;
  QLabel* frameLabel = nullptr;
  QPushButton* playButton = nullptr;
  QDoubleSpinBox* fpsBox = nullptr;
  QProgressBar* bakeBar = nullptr;
  QPushButton* cancelButton = nullptr;
  QPushButton* rebakeButton = nullptr;
  QLabel* bakeLabel = nullptr;
  QLabel* pickLabel = nullptr;
  QMenu* recentMenu = nullptr;
  QAction* layerActions[kLayerCount] = {};
  QTimer playTimer;
  QPointer<QMessageBox> error;
  bool updatingWidgets = false;

  void buildUi();
  void buildMenus();
  QDockWidget* dock(const QString& title, const char* name, QWidget* content, Qt::DockWidgetArea);

  Pose currentPose() const;
  void updateScene();
  void updateChart();
  void updateTimelineWidgets();
  void fillBoneList();
  void showError(const QString& title, const QString& text);
  bool load(const QString& file, const QStringList& animFiles);
  void startBake();
  void bakeDone();
  void pollProgress();
  void addRecent(const QString& file);
  void refreshRecentMenu();
  void saveSettings();
  void loadSettings();
  int frames() const;
};

QDockWidget* MainWindow::Impl::dock(const QString& title, const char* name, QWidget* content,
                                    Qt::DockWidgetArea area) {
  auto* d = new QDockWidget(title, self);
  d->setObjectName(name);
  d->setWidget(content);
  self->addDockWidget(area, d);
  return d;
}

void MainWindow::Impl::buildUi() {
  viewport = new Viewport(self);
  self->setCentralWidget(viewport);
  viewport->onVertexPicked = [this](int v) { self->highlightVertex(v); };

  // Bones and posing.
  auto* bones = new QWidget;
  auto* bl = new QVBoxLayout(bones);
  boneList = new QListWidget;
  boneList->setObjectName("boneList");
  bl->addWidget(boneList);
  const char* axes[3] = {"x", "y", "z"};
  for (int a = 0; a < 3; ++a) {
    auto* row = new QHBoxLayout;
    row->addWidget(new QLabel(QString("rotate %1").arg(axes[a])));
    rot[a] = new QSlider(Qt::Horizontal);
    rot[a]->setRange(-180, 180);
    rot[a]->setObjectName(QString("rotate_%1").arg(axes[a]));
    row->addWidget(rot[a]);
    bl->addLayout(row);
    connect(rot[a], &QSlider::valueChanged, self, [this]() {
      if (updatingWidgets || selectedBone < 0) return;
      const int joint = shown.bones.at(static_cast<size_t>(selectedBone)).joint;
      self->setJointRotation(joint, static_cast<float>(rot[0]->value()),
                             static_cast<float>(rot[1]->value()),
                             static_cast<float>(rot[2]->value()));
    });
  }
  auto* resetPose = new QPushButton("Reset pose");
  bl->addWidget(resetPose);
  connect(resetPose, &QPushButton::clicked, self, [this]() {
    rotations.clear();
    updatingWidgets = true;
    for (QSlider* s : rot)
      s->setValue(0);
    updatingWidgets = false;
    updateScene();
  });
  connect(boneList, &QListWidget::currentRowChanged, self, [this](int row) {
    if (!updatingWidgets) self->selectBone(row - 1);
  });
  dock("Bones", "bonesDock", bones, Qt::LeftDockWidgetArea);

  // Parameters and bake.
  auto* paramsBox = new QWidget;
  auto* pl = new QVBoxLayout(paramsBox);
  paramsPanel = new ParamsPanel;
  pl->addWidget(paramsPanel);
  bakeBar = new QProgressBar;
  bakeBar->setRange(0, 100);
  bakeLabel = new QLabel("not baked");
  bakeLabel->setWordWrap(true);
  auto* buttons = new QHBoxLayout;
  rebakeButton = new QPushButton("Re-bake");
  cancelButton = new QPushButton("Cancel");
  cancelButton->setEnabled(false);
  buttons->addWidget(rebakeButton);
  buttons->addWidget(cancelButton);
  pl->addWidget(bakeBar);
  pl->addWidget(bakeLabel);
  pl->addLayout(buttons);
  pl->addStretch(1);
  connect(rebakeButton, &QPushButton::clicked, self, [this]() { self->rebake(); });
  connect(cancelButton, &QPushButton::clicked, self, [this]() { self->cancelBake(); });
  paramsPanel->onChanged = [this]() { rebakeDelay.start(); };
  rebakeDelay.setSingleShot(true);
  rebakeDelay.setInterval(300);
  connect(&rebakeDelay, &QTimer::timeout, self,
          [this]() { self->setParams(paramsPanel->params()); });
  dock("Parameters", "paramsDock", paramsBox, Qt::RightDockWidgetArea);

  // Diagnostics.
  auto* diag = new QWidget;
  auto* dl = new QVBoxLayout(diag);
  chart = new ChartView;
  chart->onBarClicked = [this](int v) { self->highlightVertex(v); };
  pickLabel = new QLabel("click a vertex or a bar");
  dl->addWidget(chart, 1);
  dl->addWidget(pickLabel);
  QDockWidget* diagnostics = dock("Diagnostics", "diagnosticsDock", diag, Qt::BottomDockWidgetArea);

  // Timeline.
  auto* time = new QWidget;
  auto* tl = new QHBoxLayout(time);
  clipBox = new QComboBox;
  clipBox->setObjectName("clipBox");
  playButton = new QPushButton("Play");
  playButton->setObjectName("playButton");
  timeline = new QSlider(Qt::Horizontal);
  timeline->setObjectName("timeline");
  frameLabel = new QLabel("0 / 0");
  fpsBox = new QDoubleSpinBox;
  fpsBox->setRange(1.0, 240.0);
  fpsBox->setValue(fps);
  fpsBox->setSuffix(" fps");
  tl->addWidget(new QLabel("clip"));
  tl->addWidget(clipBox);
  tl->addWidget(playButton);
  tl->addWidget(timeline, 1);
  tl->addWidget(frameLabel);
  tl->addWidget(fpsBox);
  connect(clipBox, QOverload<int>::of(&QComboBox::currentIndexChanged), self, [this](int c) {
    if (!updatingWidgets) self->setClip(c - 1);
  });
  connect(timeline, &QSlider::valueChanged, self, [this](int f) {
    if (!updatingWidgets) self->setFrame(f);
  });
  connect(playButton, &QPushButton::clicked, self,
          [this]() { self->isPlaying() ? self->pause() : self->play(); });
  connect(fpsBox, QOverload<double>::of(&QDoubleSpinBox::valueChanged), self,
          [this](double v) { self->setFps(v); });
  connect(&playTimer, &QTimer::timeout, self, [this]() {
    const int n = frames();
    if (n <= 1) return;
    self->setFrame((frame + 1) % n);
  });
  QDockWidget* timelineDock = dock("Timeline", "timelineDock", time, Qt::BottomDockWidgetArea);
  self->splitDockWidget(diagnostics, timelineDock, Qt::Vertical);
  time->setMaximumHeight(time->sizeHint().height());

  // Method on the toolbar.
  auto* bar = self->addToolBar("Method");
  bar->setObjectName("methodToolBar");
  bar->addWidget(new QLabel(" method "));
  methodBox = new QComboBox;
  methodBox->setObjectName("methodBox");
  for (const QString& m : MainWindow::methods())
    methodBox->addItem(methodLabel(m), m);
  bar->addWidget(methodBox);
  connect(methodBox, QOverload<int>::of(&QComboBox::currentIndexChanged), self, [this](int i) {
    if (!updatingWidgets) self->setMethod(methodBox->itemData(i).toString());
  });

  progressTimer.setInterval(100);
  connect(&progressTimer, &QTimer::timeout, self, [this]() { pollProgress(); });
  connect(&watcher, &QFutureWatcher<BakeResult>::finished, self, [this]() { bakeDone(); });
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
  QAction* quit = file->addAction("&Quit", self, [this]() { self->close(); });
  quit->setShortcut(QKeySequence::Quit);

  QMenu* view = self->menuBar()->addMenu("&Layers");
  for (size_t l = 0; l < kLayerCount; ++l) {
    const auto layer = static_cast<Layer>(l);
    QAction* a = view->addAction(layerTitle(layer));
    a->setCheckable(true);
    a->setChecked(layers[layer]);
    a->setShortcut(QKeySequence(QString("Ctrl+%1").arg(l + 1)));
    a->setObjectName(QString("layer_") + layerName(layer));
    connect(a, &QAction::toggled, self, [this, layer](bool on) {
      layers.set(layer, on);
      viewport->scene().setLayerVisible(layer, on);
      viewport->render();
    });
    layerActions[l] = a;
  }
  view->addSeparator();
  QAction* reset = view->addAction("&Frame the model", self, [this]() { self->frameModel(); });
  reset->setShortcut(QKeySequence("Ctrl+R"));
  QAction* playAction = view->addAction(
      "&Play / pause", self, [this]() { self->isPlaying() ? self->pause() : self->play(); });
  playAction->setShortcut(QKeySequence("Ctrl+P"));

  QMenu* windows = self->menuBar()->addMenu("&Panels");
  for (QDockWidget* d : self->findChildren<QDockWidget*>())
    windows->addAction(d->toggleViewAction());
  refreshRecentMenu();
}

int MainWindow::Impl::frames() const {
  if (rig == nullptr || clip < 0 || static_cast<size_t>(clip) >= rig->clips.size()) return 1;
  return static_cast<int>(std::lround(rig->clips[static_cast<size_t>(clip)].duration * fps)) + 1;
}

Pose MainWindow::Impl::currentPose() const {
  Pose pose =
      clip >= 0 && static_cast<size_t>(clip) < rig->clips.size()
          ? clipPose(*rig, rig->clips[static_cast<size_t>(clip)], static_cast<float>(frame / fps))
          : restPose(*rig);
  JointRotations extra;
  for (const auto& [joint, deg] : rotations)
    extra.emplace_back(joint, glm::quat(glm::radians(deg)));
  applyRotations(*rig, extra, pose);
  return pose;
}

void MainWindow::Impl::updateScene() {
  if (rig == nullptr) return;
  const Pose pose = currentPose();
  std::vector<MeshInstance> meshes;
  corrections.clear();
  QString note;
  for (const QString& m : method.split('|')) {
    if (m == "implicit") {
      if (deformer != nullptr && deformerRig == rig) {
        MeshInstance mesh{"implicit", {}};
        try {
          deformer->deform(pose, mesh.positions);
          if (meshes.empty()) corrections = deformer->lastCorrections();
          meshes.push_back(std::move(mesh));
          continue;
        } catch (const std::exception& e) {
          note = QString("implicit failed: %1").arg(e.what());
        }
      } else {
        note = "implicit: the fields are not baked yet, showing its base skinning";
      }
      const std::string base = baseMethodName(params.correction.base);
      meshes.push_back({base + " (no fields)", baseSkinned(pose, base)});
    } else {
      meshes.push_back({m.toUpper().toStdString(), baseSkinned(pose, m.toStdString())});
    }
  }
  shown = makeRigScene(*rig, pose, std::move(meshes), haveGeometry ? &geometry : nullptr);
  setCorrections(shown, corrections);
  shown.selectedBone = selectedBone;
  shown.highlightedVertex = highlighted;
  Scene& scene = viewport->scene();
  scene.setInput(shown);
  scene.setLayers(layers);
  if (!framed) {
    framed = true;
    self->frameModel();
  } else {
    viewport->render();
  }
  if (!note.isEmpty())
    self->statusBar()->showMessage(note);
  else if (self->statusBar()->currentMessage().startsWith("implicit"))
    self->statusBar()->clearMessage();
  updateChart();
}

void MainWindow::Impl::updateChart() {
  chartValues = PerVertexValues{};
  chartValues.valueLabel = "|correction| (model units)";
  if (corrections.empty()) {
    chartValues.title = "no corrections: choose the implicit method (after the bake)";
  } else {
    chartValues.title = QString("per-vertex correction, frame %1").arg(frame).toStdString();
    chartValues.values.reserve(corrections.size());
    for (const Correction& c : corrections)
      chartValues.values.push_back(c.magnitude);
  }
  chart->setValues(chartValues, highlighted);
  if (highlighted >= 0 && static_cast<size_t>(highlighted) < corrections.size()) {
    const Correction& c = corrections[static_cast<size_t>(highlighted)];
    pickLabel->setText(QString("vertex %1: |correction| %2, %3 steps, stop: %4, residual %5")
                           .arg(highlighted)
                           .arg(static_cast<double>(c.magnitude), 0, 'g', 4)
                           .arg(c.iterations)
                           .arg(QString::fromStdString(stopReasonLabel(c.stop)))
                           .arg(static_cast<double>(c.residual), 0, 'g', 3));
  } else if (highlighted >= 0) {
    pickLabel->setText(QString("vertex %1 (no correction for this method)").arg(highlighted));
  } else {
    pickLabel->setText("click a vertex or a bar");
  }
}

void MainWindow::Impl::updateTimelineWidgets() {
  updatingWidgets = true;
  clipBox->clear();
  clipBox->addItem("(rest pose)");
  if (rig != nullptr)
    for (const AnimationClip& c : rig->clips)
      clipBox->addItem(QString::fromStdString(c.name));
  clipBox->setCurrentIndex(clip + 1);
  timeline->setRange(0, std::max(0, frames() - 1));
  timeline->setValue(frame);
  frameLabel->setText(QString("%1 / %2").arg(frame).arg(frames() - 1));
  updatingWidgets = false;
}

void MainWindow::Impl::fillBoneList() {
  updatingWidgets = true;
  boneList->clear();
  boneList->addItem("(all bones)");
  for (size_t b = 0; b < shown.bones.size(); ++b) {
    auto* item = new QListWidgetItem(QString::fromStdString(shown.bones[b].name));
    const glm::vec3 c = boneColour(static_cast<int>(b));
    item->setForeground(QColor::fromRgbF(c.x, c.y, c.z));
    boneList->addItem(item);
  }
  boneList->setCurrentRow(selectedBone + 1);
  updatingWidgets = false;
}

void MainWindow::Impl::showError(const QString& title, const QString& text) {
  if (error != nullptr) error->close();
  error = new QMessageBox(QMessageBox::Critical, title, text, QMessageBox::Ok, self);
  error->setAttribute(Qt::WA_DeleteOnClose);
  error->open();
  self->statusBar()->showMessage(title + ": " + text);
}

bool MainWindow::Impl::load(const QString& file, const QStringList& animFiles) {
  std::shared_ptr<Rig> loaded;
  try {
    ImportReport report;
    std::vector<std::string> animPaths;
    for (const QString& a : animFiles)
      animPaths.push_back(a.toStdString());
    loaded = std::make_shared<Rig>(loadRig(file.toStdString(), animPaths, report));
    validateRig(*loaded, file.toStdString());
    if (loaded->vertexCount() == 0 || loaded->triangles.empty())
      throw std::runtime_error("the model has no triangles to show");
    for (const std::string& w : report.warnings)
      self->statusBar()->showMessage(QString::fromStdString("warning: " + w));
  } catch (const std::exception& e) {
    showError("Cannot open " + QFileInfo(file).fileName(), QString::fromStdString(e.what()));
    return false;
  }
  if (watcher.isRunning()) {
    progress->cancel = true;
    restartWhenDone = true;
  }
  rig = loaded;
  baseDeformers.clear();
  path = file;
  anims = animFiles;
  clip = rig->clips.empty() ? -1 : 0;
  frame = 0;
  rotations.clear();
  selectedBone = -1;
  highlighted = -1;
  fields.reset();
  deformer.reset();
  geometry = RigFields{};
  haveGeometry = false;
  framed = false;
  bakeStatus = "not baked";
  updateScene();
  fillBoneList();
  updateTimelineWidgets();
  self->setWindowTitle(
      QString("isoskin - %1")
          .arg(path == kDefaultModel ? QString("default arm") : QFileInfo(path).fileName()));
  if (file != kDefaultModel) addRecent(file);
  if (!restartWhenDone) startBake();
  emit self->modelLoaded(path);
  return true;
}

void MainWindow::Impl::startBake() {
  if (rig == nullptr) return;
  if (watcher.isRunning()) {
    progress->cancel = true;
    restartWhenDone = true;
    return;
  }
  restartWhenDone = false;
  progress = std::make_shared<BakeProgress>();
  std::shared_ptr<const BakedFields> reuse = deformerRig == rig ? fields : nullptr;
  RigFields reuseGeometry = reuse != nullptr ? geometry : RigFields{};
  baking = true;
  watcher.setFuture(QtConcurrent::run(runBake, rig, params, reuse, reuseGeometry, progress));
  bakeStatus = "baking";
  bakeBar->setValue(0);
  bakeLabel->setText("baking...");
  cancelButton->setEnabled(true);
  progressTimer.start();
}

void MainWindow::Impl::pollProgress() {
  if (progress == nullptr) return;
  static const char* stages[] = {"sampling", "baking", "iso-surfaces", "deformer"};
  const int stage = std::clamp(progress->stage.load(), 0, 3);
  const int pct = std::clamp(progress->percent.load(), 0, 100);
  bakeBar->setValue(stage == 1 ? pct : stage == 0 ? 0 : 100);
  bakeStatus = QString("%1 %2%").arg(stages[stage]).arg(pct);
  bakeLabel->setText(progress->cancel ? "cancelling..." : bakeStatus);
}

void MainWindow::Impl::bakeDone() {
  progressTimer.stop();
  cancelButton->setEnabled(false);
  BakeResult r = watcher.result();
  const bool current = r.rig == rig;
  bool ok = false;
  if (r.status == BakeResult::Status::Done && current) {
    fields = r.fields;
    geometry = std::move(r.geometry);
    haveGeometry = true;
    deformer = r.deformer;
    deformerRig = r.rig;
    bakeStatus = QString("baked in %1 s").arg(r.seconds, 0, 'f', 2);
    bakeBar->setValue(100);
    ok = true;
    QString text = bakeStatus;
    if (!r.warnings.empty())
      text += QString("; %1 warning(s): %2")
                  .arg(r.warnings.size())
                  .arg(QString::fromStdString(r.warnings.front()));
    bakeLabel->setText(text);
  } else if (r.status == BakeResult::Status::Cancelled) {
    bakeStatus = "cancelled";
    bakeBar->setValue(0);
    bakeLabel->setText("cancelled: the previous fields are kept");
  } else if (r.status == BakeResult::Status::Failed) {
    bakeStatus = "failed: " + QString::fromStdString(r.error);
    bakeLabel->setText(bakeStatus);
    if (current) showError("The bake failed", QString::fromStdString(r.error));
  }
  baking = false;
  if (restartWhenDone) {
    startBake();
    return;
  }
  if (ok) updateScene();
  emit self->bakeFinished(ok);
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

void MainWindow::Impl::saveSettings() {
  QSettings s;
  s.setValue("window/geometry", self->saveGeometry());
  s.setValue("window/state", self->saveState());
  QStringList on;
  for (size_t l = 0; l < kLayerCount; ++l)
    if (layers.on[l]) on << layerName(static_cast<Layer>(l));
  s.setValue("view/layers", on);
  s.setValue("view/method", method);
  s.setValue("timeline/fps", fps);
  s.setValue("params/json", QString::fromStdString(paramsToJson(params)));
}

void MainWindow::Impl::loadSettings() {
  QSettings s;
  self->restoreGeometry(s.value("window/geometry").toByteArray());
  self->restoreState(s.value("window/state").toByteArray());
  if (s.contains("view/layers")) {
    LayerSet set;
    for (const QString& name : s.value("view/layers").toStringList()) {
      Layer l;
      if (parseLayer(name.toStdString(), l)) set.set(l, true);
    }
    layers = set;
  }
  const QString m = s.value("view/method", method).toString();
  if (MainWindow::methods().contains(m)) method = m;
  fps = std::clamp(s.value("timeline/fps", fps).toDouble(), 1.0, 240.0);
  if (s.contains("params/json")) {
    try {
      params = paramsFromJson(s.value("params/json").toString().toStdString(), "settings");
    } catch (const std::exception&) {
      params = ImplicitSkinningParams{};  // settings from another version: defaults
    }
  }
}

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent), impl_(std::make_unique<Impl>()) {
  impl_->self = this;
  setObjectName("isoskinMainWindow");
  resize(1280, 800);
  impl_->buildUi();
  impl_->buildMenus();
  impl_->loadSettings();
  impl_->updatingWidgets = true;
  for (size_t l = 0; l < kLayerCount; ++l)
    impl_->layerActions[l]->setChecked(impl_->layers.on[l]);
  impl_->methodBox->setCurrentIndex(std::max(0, methods().indexOf(impl_->method)));
  impl_->fpsBox->setValue(impl_->fps);
  impl_->paramsPanel->setParams(impl_->params);
  impl_->updatingWidgets = false;
  openDefaultRig();
}

MainWindow::~MainWindow() {
  if (impl_->watcher.isRunning()) {
    impl_->progress->cancel = true;
    impl_->watcher.waitForFinished();
  }
}

bool MainWindow::openFile(const QString& path, const QStringList& anims) {
  return impl_->load(path, anims);
}

void MainWindow::openDefaultRig() {
  impl_->load(kDefaultModel, {});
}

QString MainWindow::modelPath() const {
  return impl_->path == kDefaultModel ? QString("arm") : impl_->path;
}

QStringList MainWindow::recentFiles() const {
  return QSettings().value("recentFiles").toStringList();
}

QStringList MainWindow::methods() {
  return {"implicit", "lbs", "dqs", "deltamush", "lbs|dqs", "lbs|implicit", "dqs|implicit"};
}

void MainWindow::setMethod(const QString& method) {
  if (!methods().contains(method)) return;
  impl_->method = method;
  impl_->updatingWidgets = true;
  impl_->methodBox->setCurrentIndex(methods().indexOf(method));
  impl_->updatingWidgets = false;
  impl_->updateScene();
}

QString MainWindow::method() const {
  return impl_->method;
}

QAction* MainWindow::layerAction(Layer layer) const {
  return impl_->layerActions[static_cast<size_t>(layer)];
}

LayerSet MainWindow::layers() const {
  return impl_->layers;
}

QStringList MainWindow::clips() const {
  QStringList out;
  if (impl_->rig != nullptr)
    for (const AnimationClip& c : impl_->rig->clips)
      out << QString::fromStdString(c.name);
  return out;
}

void MainWindow::setClip(int clip) {
  if (impl_->rig == nullptr || clip < -1 || clip >= static_cast<int>(impl_->rig->clips.size()))
    return;
  impl_->clip = clip;
  impl_->frame = 0;
  impl_->updateTimelineWidgets();
  impl_->updateScene();
  emit frameChanged(0);
}

int MainWindow::clip() const {
  return impl_->clip;
}

int MainWindow::frameCount() const {
  return impl_->frames();
}

void MainWindow::setFrame(int frame) {
  impl_->frame = std::clamp(frame, 0, impl_->frames() - 1);
  impl_->updatingWidgets = true;
  impl_->timeline->setValue(impl_->frame);
  impl_->frameLabel->setText(QString("%1 / %2").arg(impl_->frame).arg(impl_->frames() - 1));
  impl_->updatingWidgets = false;
  impl_->updateScene();
  emit frameChanged(impl_->frame);
}

int MainWindow::frame() const {
  return impl_->frame;
}

void MainWindow::setFps(double fps) {
  impl_->fps = std::clamp(fps, 1.0, 240.0);
  impl_->frame = std::min(impl_->frame, impl_->frames() - 1);
  impl_->playTimer.setInterval(static_cast<int>(1000.0 / impl_->fps));
  impl_->updateTimelineWidgets();
}

void MainWindow::play() {
  impl_->playTimer.start(static_cast<int>(1000.0 / impl_->fps));
  impl_->playButton->setText("Pause");
}

void MainWindow::pause() {
  impl_->playTimer.stop();
  impl_->playButton->setText("Play");
}

bool MainWindow::isPlaying() const {
  return impl_->playTimer.isActive();
}

void MainWindow::setJointRotation(int joint, float rx, float ry, float rz) {
  if (impl_->rig == nullptr || joint < 0 || static_cast<size_t>(joint) >= impl_->rig->joints.size())
    return;
  impl_->rotations[joint] = {rx, ry, rz};
  impl_->updateScene();
}

void MainWindow::selectBone(int bone) {
  if (bone < -1 || bone >= static_cast<int>(impl_->shown.bones.size())) bone = -1;
  impl_->selectedBone = bone;
  impl_->updatingWidgets = true;
  impl_->boneList->setCurrentRow(bone + 1);
  glm::vec3 deg(0.0f);
  if (bone >= 0) {
    const auto it = impl_->rotations.find(impl_->shown.bones[static_cast<size_t>(bone)].joint);
    if (it != impl_->rotations.end()) deg = it->second;
  }
  for (int a = 0; a < 3; ++a) {
    impl_->rot[a]->setValue(static_cast<int>(std::lround(deg[a])));
    impl_->rot[a]->setEnabled(bone >= 0);
  }
  impl_->updatingWidgets = false;
  impl_->updateScene();
}

int MainWindow::selectedBone() const {
  return impl_->selectedBone;
}

void MainWindow::highlightVertex(int vertex) {
  const int n = impl_->shown.meshes.empty()
                    ? 0
                    : static_cast<int>(impl_->shown.meshes.front().positions.size());
  impl_->highlighted = vertex >= 0 && vertex < n ? vertex : -1;
  impl_->shown.highlightedVertex = impl_->highlighted;
  impl_->viewport->scene().setHighlightedVertex(impl_->highlighted);
  impl_->viewport->render();
  impl_->updateChart();
  emit vertexHighlighted(impl_->highlighted);
}

int MainWindow::highlightedVertex() const {
  return impl_->highlighted;
}

void MainWindow::setParams(const ImplicitSkinningParams& params) {
  try {
    validateParams(params, "parameters");
  } catch (const std::exception& e) {
    impl_->showError("Invalid parameters", QString::fromStdString(e.what()));
    impl_->paramsPanel->setParams(impl_->params);
    return;
  }
  impl_->params = params;
  impl_->paramsPanel->setParams(params);
  impl_->startBake();
}

ImplicitSkinningParams MainWindow::params() const {
  return impl_->params;
}

void MainWindow::rebake() {
  impl_->fields.reset();  // a re-bake from scratch
  impl_->startBake();
}

void MainWindow::cancelBake() {
  impl_->restartWhenDone = false;
  if (impl_->watcher.isRunning()) impl_->progress->cancel = true;
}

bool MainWindow::isBaking() const {
  return impl_->baking;
}

bool MainWindow::hasFields() const {
  return impl_->deformer != nullptr && impl_->deformerRig == impl_->rig;
}

QString MainWindow::bakeStatus() const {
  return impl_->bakeStatus;
}

const SceneInput& MainWindow::sceneInput() const {
  return impl_->shown;
}

const std::vector<Correction>& MainWindow::corrections() const {
  return impl_->corrections;
}

QImage MainWindow::viewportImage() {
  impl_->viewport->render();
  return impl_->viewport->grabImage();
}

QImage MainWindow::chartImage() {
  return impl_->chart->grabImage();
}

QWidget* MainWindow::viewportWidget() const {
  return impl_->viewport;
}

QWidget* MainWindow::chartWidget() const {
  return impl_->chart;
}

QPoint MainWindow::vertexPosition(int vertex) {
  return impl_->viewport->vertexPosition(vertex);
}

QPoint MainWindow::barPosition(int vertex) {
  return impl_->chart->barPosition(vertex);
}

QMessageBox* MainWindow::errorDialog() const {
  return impl_->error;
}

void MainWindow::dragEnterEvent(QDragEnterEvent* event) {
  if (event->mimeData()->hasUrls()) event->acceptProposedAction();
}

void MainWindow::dropEvent(QDropEvent* event) {
  const QList<QUrl> urls = event->mimeData()->urls();
  if (urls.isEmpty()) return;
  event->acceptProposedAction();
  // The first file is the model; more files are animations bound to it by joint name.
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
  impl_->saveSettings();
  QMainWindow::closeEvent(event);
}

}  // namespace isoskin::ui
