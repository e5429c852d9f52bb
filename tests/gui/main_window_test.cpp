// QtTest of the rig inspector's main window, under a real X server (Xvfb): it opens on the
// default rig, every layer changes the image, the timeline and posing move the mesh, picking
// links the viewport and the chart, a re-bake can be cancelled without freezing the UI, bad
// files give an error dialog, and a dropped file is loaded.

#include <algorithm>
#include <numeric>
#include <vector>

#include <QAction>
#include <QApplication>
#include <QCheckBox>
#include <QDir>
#include <QDockWidget>
#include <QDropEvent>
#include <QElapsedTimer>
#include <QFile>
#include <QListWidget>
#include <QMessageBox>
#include <QMimeData>
#include <QSignalSpy>
#include <QSlider>
#include <QTimer>
#include <QUrl>
#include <QtTest/QtTest>

#include "gui_test_support.h"
#include "isoskin/ui/main_window.h"
#include "synthetic_gltf.h"

using isoskin::test::waitForBake;
using isoskin::test::waitForImport;
using isoskin::test::workDir;
using isoskin::ui::Layer;
using isoskin::ui::MainWindow;

namespace {

// Pixels whose largest channel differs by more than 10 levels.
int differingPixels(const QImage& a, const QImage& b) {
  if (a.size() != b.size()) return a.width() * a.height();
  const QImage x = a.convertToFormat(QImage::Format_RGB32);
  const QImage y = b.convertToFormat(QImage::Format_RGB32);
  int n = 0;
  for (int r = 0; r < x.height(); ++r) {
    const auto* p = reinterpret_cast<const QRgb*>(x.constScanLine(r));
    const auto* q = reinterpret_cast<const QRgb*>(y.constScanLine(r));
    for (int c = 0; c < x.width(); ++c) {
      const int d =
          std::max({std::abs(qRed(p[c]) - qRed(q[c])), std::abs(qGreen(p[c]) - qGreen(q[c])),
                    std::abs(qBlue(p[c]) - qBlue(q[c]))});
      if (d > 10) ++n;
    }
  }
  return n;
}

// Sends a left click to the VTK widget under `pos` (a position in `host`).
void clickAt(QWidget* host, QPoint pos) {
  QWidget* target = host->childAt(pos);
  QVERIFY(target != nullptr);
  const QPoint local = target->mapFrom(host, pos);
  QTest::mouseClick(target, Qt::LeftButton, Qt::NoModifier, local);
}

}  // namespace

class MainWindowTest : public QObject {
  Q_OBJECT

 private:
  std::unique_ptr<MainWindow> w;

  // The arm at the end of the bend with fields and the implicit method: every layer has data.
  void bentArm() {
    if (w->modelPath() != "arm") w->openDefaultRig();
    QVERIFY(waitForBake(*w));
    QVERIFY(w->hasFields());
    w->setMethod("implicit");
    w->setClip(w->clips().indexOf("bend"));
    w->setFrame(w->frameCount() - 1);
    QVERIFY(isoskin::test::waitForTracking(w->document()));
    w->selectBone(-1);
    w->highlightVertex(-1);
  }

 private slots:
  void init() {
    w = std::make_unique<MainWindow>();
    QVERIFY(isoskin::test::showWindow(*w));
  }
  void cleanup() { isoskin::test::closeWindow(w); }

  void opensOnTheDefaultRig() {
    QCOMPARE(w->modelPath(), QString("arm"));
    QCOMPARE(w->sceneInput().meshes.size(), size_t(1));
    QCOMPARE(w->sceneInput().meshes.front().positions.size(), size_t(2594));
    QCOMPARE(w->sceneInput().bones.size(), size_t(2));
    QVERIFY(w->clips().contains("bend"));
    QVERIFY(w->clips().contains("twist"));
    QVERIFY(waitForBake(*w));
    QVERIFY2(w->hasFields(), qPrintable(w->bakeStatus()));
    QVERIFY(!w->sceneInput().isoSurfaces.empty());
    const QImage image = w->viewportImage();
    QVERIFY(!image.isNull());
    // Not a blank background: the mesh covers a good part of the view.
    QImage blank(image.size(), QImage::Format_RGB32);
    blank.fill(image.pixel(2, 2));
    QVERIFY(differingPixels(image, blank) > image.width() * image.height() / 20);
  }

  void everyLayerTogglesAndChangesTheImage() {
    bentArm();
    QVERIFY(!w->corrections().empty());
    for (size_t l = 0; l < isoskin::ui::kLayerCount; ++l)
      w->layerAction(static_cast<Layer>(l))->setChecked(static_cast<Layer>(l) == Layer::Mesh);
    const QImage base = w->viewportImage();
    for (size_t l = 0; l < isoskin::ui::kLayerCount; ++l) {
      const auto layer = static_cast<Layer>(l);
      QAction* a = w->layerAction(layer);
      QVERIFY(!a->shortcut().isEmpty());
      a->trigger();  // what the menu entry and the shortcut do
      QCOMPARE(w->layers()[layer], layer != Layer::Mesh);
      const QImage toggled = w->viewportImage();
      QVERIFY2(differingPixels(base, toggled) > 200, isoskin::ui::layerName(layer));
      a->trigger();
      QVERIFY2(differingPixels(base, w->viewportImage()) < 50, isoskin::ui::layerName(layer));
    }
  }

  void layerShortcutToggles() {
    QAction* a = w->layerAction(Layer::Skeleton);
    const bool before = a->isChecked();
    // Xvfb has no window manager to activate the window: Qt is told directly.
    QApplication::setActiveWindow(w.get());
    QCOMPARE(QApplication::activeWindow(), w.get());
    QTest::keyClick(w.get(), Qt::Key_2, Qt::ControlModifier);
    QCOMPARE(a->isChecked(), !before);
  }

  void theTimelineMovesTheMesh() {
    QVERIFY(waitForBake(*w));
    w->setMethod("lbs");
    w->setClip(w->clips().indexOf("bend"));
    QVERIFY(w->frameCount() > 10);
    const auto rest = w->sceneInput().meshes.front().positions;
    const QImage first = w->viewportImage();
    auto* slider = w->findChild<QSlider*>("timeline");
    QVERIFY(slider != nullptr);
    slider->setValue(w->frameCount() - 1);  // scrubbing
    QCOMPARE(w->frame(), w->frameCount() - 1);
    const auto bent = w->sceneInput().meshes.front().positions;
    QVERIFY(glm::distance(rest.back(), bent.back()) > 1.0f);
    QVERIFY(differingPixels(first, w->viewportImage()) > 1000);
    // Playing advances the frame.
    w->setFrame(0);
    QSignalSpy frames(w.get(), &MainWindow::frameChanged);
    w->play();
    QVERIFY(w->isPlaying());
    // Under ASan on a loaded machine a frame can take longer than a fixed wait: wait for them.
    QTRY_VERIFY_WITH_TIMEOUT(frames.count() >= 2, 30000);
    w->pause();
    QVERIFY(w->frame() > 0);
  }

  void posingAJointMovesTheMesh() {
    w->setMethod("dqs");
    w->setClip(-1);
    const auto before = w->sceneInput().meshes.front().positions;
    w->selectBone(1);  // the forearm
    const int joint = w->sceneInput().bones.at(1).joint;
    w->setJointRotation(joint, 90.0f, 0.0f, 0.0f);
    const auto after = w->sceneInput().meshes.front().positions;
    QVERIFY(glm::distance(before.back(), after.back()) > 2.0f);
    QVERIFY(glm::distance(before.front(), after.front()) < 1e-4f);
  }

  void selectingABoneIsolatesItsField() {
    QVERIFY(waitForBake(*w));
    w->layerAction(Layer::IsoSurfaces)->setChecked(true);
    const QImage all = w->viewportImage();
    w->selectBone(0);
    QCOMPARE(w->sceneInput().selectedBone, 0);
    QVERIFY(differingPixels(all, w->viewportImage()) > 500);
    w->selectBone(-1);
  }

  void pickingLinksTheViewportAndTheChart() {
    bentArm();
    // A vertex on the outer side of the elbow, facing the camera: click it in the viewport.
    const auto& pos = w->sceneInput().meshes.front().positions;
    // The most corrected vertex with mesh all around it on the screen (not on a silhouette,
    // where a click at its projection can land on the background).
    std::vector<int> order(pos.size());
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(), [&](int a, int b) {
      return w->corrections()[static_cast<size_t>(a)].magnitude >
             w->corrections()[static_cast<size_t>(b)].magnitude;
    });
    const QImage image = w->viewportImage().convertToFormat(QImage::Format_RGB32);
    const QRgb background = image.pixel(2, 2);
    auto surrounded = [&](QPoint p) {
      for (int dy = -4; dy <= 4; ++dy)
        for (int dx = -4; dx <= 4; ++dx)
          if (!image.rect().contains(p.x() + dx, p.y() + dy) ||
              image.pixel(p.x() + dx, p.y() + dy) == background)
            return false;
      return true;
    };
    int target = -1;
    QPoint at;
    for (size_t i = 0; i < order.size() / 10 && target < 0; ++i) {
      at = w->vertexPosition(order[i]);
      if (at.x() >= 0 && surrounded(at)) target = order[i];
    }
    QVERIFY(target >= 0);
    QSignalSpy picked(w.get(), &MainWindow::vertexHighlighted);
    clickAt(w->viewportWidget(), at);
    QCOMPARE(picked.count(), 1);
    const int got = w->highlightedVertex();
    QVERIFY(got >= 0);
    QVERIFY((w->vertexPosition(got) - at).manhattanLength() < 12);
    // Click a bar of the chart: that vertex is highlighted.
    const int wanted = static_cast<int>(pos.size() / 3);
    w->chartImage();
    const QPoint bar = w->barPosition(wanted);
    QVERIFY(bar.x() >= 0);
    clickAt(w->chartWidget(), bar);
    QVERIFY(std::abs(w->highlightedVertex() - wanted) <= 8);
    QCOMPARE(w->sceneInput().highlightedVertex, w->highlightedVertex());
  }

  void sideBySideTheDiagnosticsFollowTheImplicitMesh() {
    bentArm();
    const std::vector<isoskin::Correction> alone = w->corrections();
    QVERIFY(!alone.empty());
    w->setMethod("lbs|implicit");
    QCOMPARE(w->sceneInput().meshes.size(), size_t(2));
    QCOMPARE(w->sceneInput().correctedMesh, size_t(1));
    QCOMPARE(w->corrections().size(), alone.size());
    size_t target = 0;
    for (size_t v = 0; v < alone.size(); ++v) {
      QCOMPARE(w->corrections()[v].magnitude, alone[v].magnitude);
      if (alone[v].magnitude > alone[target].magnitude) target = v;
    }
    // The largest correction is picked on the implicit mesh, the right one of the two.
    w->viewportImage();
    const QPoint at = w->vertexPosition(static_cast<int>(target));
    QVERIFY(at.x() > w->viewportWidget()->width() / 2);
    clickAt(w->viewportWidget(), at);
    const int got = w->highlightedVertex();
    QVERIFY(got >= 0);
    QVERIFY((w->vertexPosition(got) - at).manhattanLength() < 12);
    // The correction layer colours that mesh: the right half changes, the left does not.
    w->layerAction(Layer::Correction)->setChecked(false);
    const QImage plain = w->viewportImage();
    w->layerAction(Layer::Correction)->setChecked(true);
    const QImage coloured = w->viewportImage();
    const int half = plain.width() / 2;
    QVERIFY(differingPixels(plain.copy(half, 0, half, plain.height()),
                            coloured.copy(half, 0, half, coloured.height())) > 500);
    QCOMPARE(differingPixels(plain.copy(0, 0, half, plain.height()),
                             coloured.copy(0, 0, half, coloured.height())),
             0);
    w->layerAction(Layer::Correction)->setChecked(false);
  }

  void aRebakeCanBeCancelledAndTheUiKeepsRunning() {
    QVERIFY(waitForBake(*w));
    QVERIFY(w->hasFields());
    isoskin::ImplicitSkinningParams p = w->params();
    p.field.resolution = 256;  // long enough to cancel
    p.sampling.perBone = 400;
    w->setParams(p);
    QVERIFY(w->isBaking());
    // The event loop goes on while the worker bakes.
    QElapsedTimer t;
    t.start();
    int ticks = 0;
    QTimer tick;
    connect(&tick, &QTimer::timeout, [&]() { ++ticks; });
    tick.start(20);
    QTRY_VERIFY_WITH_TIMEOUT(ticks >= 5, 10000);
    QVERIFY(w->isBaking());
    QSignalSpy done(w.get(), &MainWindow::bakeFinished);
    w->cancelBake();
    QVERIFY(done.wait(30000));
    QCOMPARE(done.takeFirst().at(0).toBool(), false);
    QCOMPARE(w->bakeStatus(), QString("cancelled"));
    QVERIFY(!w->isBaking());
    QVERIFY(w->hasFields());  // the previous fields are kept
  }

  void aBadFileGivesAnErrorDialog() {
    const QString bad = workDir() + "/broken.gltf";
    QFile f(bad);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write("{ this is not glTF");
    f.close();
    w->openFile(bad);
    QVERIFY(w->isImporting());
    QVERIFY(!waitForImport(*w));
    QVERIFY(w->errorDialog() != nullptr);
    QVERIFY(w->errorDialog()->isVisible());
    QVERIFY(w->errorDialog()->text().contains("broken.gltf") ||
            w->errorDialog()->windowTitle().contains("broken.gltf"));
    QCOMPARE(w->modelPath(), QString("arm"));  // the previous model stays
    w->errorDialog()->close();
    w->openFile(workDir() + "/missing.fbx");
    QVERIFY(!waitForImport(*w));
    QVERIFY(w->errorDialog() != nullptr);
    QVERIFY(w->errorDialog()->text().contains("missing.fbx"));
    QCOMPARE(w->modelPath(), QString("arm"));
  }

  void droppingAFileLoadsIt() {
    const QString file = workDir() + "/dropped.gltf";
    isoskin::test::writeSyntheticGltf(file.toStdString(), {});
    auto* mime = new QMimeData;
    mime->setUrls({QUrl::fromLocalFile(file)});
    const QPoint at(w->width() / 2, w->height() / 2);
    QDragEnterEvent enter(at, Qt::CopyAction, mime, Qt::LeftButton, Qt::NoModifier);
    QApplication::sendEvent(w.get(), &enter);
    QVERIFY(enter.isAccepted());
    QDropEvent drop(at, Qt::CopyAction, mime, Qt::LeftButton, Qt::NoModifier);
    QApplication::sendEvent(w.get(), &drop);
    QVERIFY(w->isImporting());
    QVERIFY(waitForImport(*w));
    QCOMPARE(w->modelPath(), file);
    QCOMPARE(w->sceneInput().meshes.front().positions.size(), size_t(3));
    QVERIFY(w->recentFiles().contains(QFileInfo(file).absoluteFilePath()));
    QVERIFY(w->errorDialog() == nullptr);
    waitForBake(*w);
    delete mime;
  }

  // The docks observe the document: a change made through it shows in every dock.
  void theDocksFollowTheDocument() {
    w->setClip(w->clips().indexOf("bend"));
    w->setFrame(12);
    auto* slider = w->findChild<QSlider*>("timeline");
    QVERIFY(slider != nullptr);
    QCOMPARE(slider->value(), 12);
    QCOMPARE(slider->maximum(), w->frameCount() - 1);
    auto* bones = w->findChild<QListWidget*>("boneList");
    QVERIFY(bones != nullptr);
    QCOMPARE(bones->count(), 3);  // (all bones), shoulder, elbow
    w->selectBone(1);
    QCOMPARE(bones->currentRow(), 2);
    const int joint = w->sceneInput().bones.at(1).joint;
    w->setJointRotation(joint, 30.0f, -45.0f, 0.0f);
    QCOMPARE(w->findChild<QSlider*>("rotate_x")->value(), 30);
    QCOMPARE(w->findChild<QSlider*>("rotate_y")->value(), -45);
    // And a dock's widget changes the document.
    bones->setCurrentRow(0);
    QCOMPARE(w->selectedBone(), -1);
    QVERIFY(!w->findChild<QSlider*>("rotate_x")->isEnabled());
  }

  // The Layers dock's boxes and the Layers menu's actions are the same switches.
  void theLayersDockMatchesTheLayersMenu() {
    auto* dock = w->findChild<QDockWidget*>("layersDock");
    QVERIFY(dock != nullptr);
    QVERIFY(!dock->isVisible());  // shown from the Panels menu
    dock->toggleViewAction()->trigger();
    QVERIFY(dock->isVisible());
    auto* box = dock->findChild<QCheckBox*>("layerBox_skeleton");
    QVERIFY(box != nullptr);
    QAction* action = w->layerAction(Layer::Skeleton);
    const bool before = action->isChecked();
    QCOMPARE(box->isChecked(), before);
    const QImage image = w->viewportImage();
    box->click();
    QCOMPARE(action->isChecked(), !before);
    QCOMPARE(w->layers()[Layer::Skeleton], !before);
    QVERIFY(differingPixels(image, w->viewportImage()) > 200);
    action->trigger();
    QCOMPARE(box->isChecked(), before);
    QCOMPARE(w->layers()[Layer::Skeleton], before);
    dock->toggleViewAction()->trigger();
  }

  void settingsPersist() {
    w->layerAction(Layer::Culling)->setChecked(true);
    w->setMethod("lbs|dqs");
    w->close();
    w = std::make_unique<MainWindow>();
    QVERIFY(w->layers()[Layer::Culling]);
    QCOMPARE(w->method(), QString("lbs|dqs"));
    QCOMPARE(w->sceneInput().meshes.size(), size_t(2));
    w->layerAction(Layer::Culling)->setChecked(false);
    w->setMethod("implicit");
    w->close();
  }
};

ISOSKIN_GUI_TEST_MAIN(MainWindowTest)

#include "main_window_test.moc"
