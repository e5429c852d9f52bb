// QtTest of File > Export animation, under a real X server (Xvfb): the dialog offers the whole
// clip and the options of the file's format, the export runs in the background and writes the
// viewport's frames (glTF baked and skinned, PC2, OBJ frames, sub-ranges, the posed rest pose),
// Cancel leaves no file while the UI goes on, and bad outputs give an error dialog naming the
// file.

#include <cstring>

#include <QAction>
#include <QApplication>
#include <QComboBox>
#include <QDialog>
#include <QDialogButtonBox>
#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLabel>
#include <QLineEdit>
#include <QMessageBox>
#include <QPushButton>
#include <QScreen>
#include <QSettings>
#include <QSignalSpy>
#include <QSpinBox>
#include <QStatusBar>
#include <QTimer>
#include <QtTest/QtTest>
#include <glm/glm.hpp>

#include "gui_test_support.h"
#include "isoskin/ui/main_window.h"
#include "isoskin/ui/rig_document.h"
#include "synthetic_gltf.h"

using isoskin::test::waitForBake;
using isoskin::test::workDir;
using isoskin::ui::AnimationExport;
using isoskin::ui::MainWindow;

namespace {

// A PC2 file: its header and samples.
struct Pc2 {
  bool valid = false;
  int32_t version = 0, vertices = 0, samples = 0;
  float start = 0, rate = 0;
  qint64 fileSize = 0;
  std::vector<glm::vec3> positions;  // samples * vertices
};

Pc2 readPc2(const QString& path) {
  Pc2 p;
  QFile f(path);
  if (!f.open(QIODevice::ReadOnly)) return p;
  const QByteArray b = f.readAll();
  p.fileSize = b.size();
  if (b.size() < 32 || std::memcmp(b.constData(), "POINTCACHE2\0", 12) != 0) return p;
  // PC2 is little-endian, as is the machine the tests run on (x86-64, arm64).
  std::memcpy(&p.version, b.constData() + 12, 4);
  std::memcpy(&p.vertices, b.constData() + 16, 4);
  std::memcpy(&p.start, b.constData() + 20, 4);
  std::memcpy(&p.rate, b.constData() + 24, 4);
  std::memcpy(&p.samples, b.constData() + 28, 4);
  const qint64 n = static_cast<qint64>(p.vertices) * p.samples;
  if (p.vertices < 0 || p.samples < 0 || b.size() != 32 + 12 * n) return p;
  p.positions.resize(static_cast<size_t>(n));
  std::memcpy(p.positions.data(), b.constData() + 32, static_cast<size_t>(12 * n));
  p.valid = true;
  return p;
}

// A .glb's JSON chunk, after checking the 12-byte header against the file.
QJsonObject readGlbJson(const QString& path) {
  QFile f(path);
  if (!f.open(QIODevice::ReadOnly)) return {};
  const QByteArray b = f.readAll();
  uint32_t header[5];
  if (b.size() < 20) return {};
  std::memcpy(header, b.constData(), 20);
  if (header[0] != 0x46546C67u || header[1] != 2 || header[2] != static_cast<uint32_t>(b.size()) ||
      header[4] != 0x4E4F534Au || 20 + header[3] > static_cast<uint32_t>(b.size()))
    return {};
  return QJsonDocument::fromJson(b.mid(20, static_cast<int>(header[3]))).object();
}

float largestDistance(const std::vector<glm::vec3>& a, const glm::vec3* b) {
  float d = 0.0f;
  for (size_t i = 0; i < a.size(); ++i)
    d = std::max(d, glm::distance(a[i], b[i]));
  return d;
}

}  // namespace

class ExportTest : public QObject {
  Q_OBJECT

 private:
  std::unique_ptr<MainWindow> w;
  QString dir;  // empty at the start of each test

  // Runs an export to its end; the status bar's or the error dialog's line in `message`.
  bool exportAndWait(const AnimationExport& e, QString* message = nullptr) {
    QSignalSpy done(w.get(), &MainWindow::exportFinished);
    if (!w->exportAnimation(e)) return false;
    for (int i = 0; i < 600 && done.isEmpty(); ++i)
      done.wait(500);
    if (done.isEmpty()) return false;
    if (message != nullptr) *message = done.front().at(1).toString();
    return done.front().at(0).toBool();
  }

  AnimationExport wholeClip(const QString& file, const QString& method = "implicit") {
    AnimationExport e;
    e.path = dir + "/" + file;
    e.method = method;
    e.last = w->frameCount() - 1;
    return e;
  }

  // The first mesh the viewport shows at `frame`.
  // (Far from any skin when the frame is not tracked in time.)
  std::vector<glm::vec3> shownAt(int frame) {
    w->setFrame(frame);
    if (!isoskin::test::waitForTracking(w->document()))
      return std::vector<glm::vec3>(2594, glm::vec3(1e30f));
    return w->sceneInput().meshes.front().positions;
  }

  float diagonal() {
    glm::vec3 lo(1e30f), hi(-1e30f);
    for (const glm::vec3& p : w->sceneInput().meshes.front().positions) {
      lo = glm::min(lo, p);
      hi = glm::max(hi, p);
    }
    return glm::distance(lo, hi);
  }

 private slots:
  void init() {
    dir = workDir() + "/export_" + QTest::currentTestFunction();
    QDir(dir).removeRecursively();
    QVERIFY(QDir().mkpath(dir));
    QSettings().remove("export");  // no last export's folder and format
    w = std::make_unique<MainWindow>();
    QVERIFY(isoskin::test::showWindow(*w));
    QVERIFY(waitForBake(*w));
    QVERIFY(w->hasFields());
    w->setMethod("implicit");
    w->setFps(30);
    w->setClip(w->clips().indexOf("bend"));
  }
  void cleanup() {
    if (w && w->errorDialog() != nullptr) w->errorDialog()->close();
    if (w && w->exportDialog() != nullptr) w->exportDialog()->close();
    w.reset();
  }

  void theDialogOffersTheClipAndTheFormatsOptions() {
    auto* action = w->findChild<QAction*>("exportAction");
    QVERIFY(action != nullptr);
    QCOMPARE(action->shortcut(), QKeySequence("Ctrl+E"));
    action->trigger();
    QDialog* d = w->exportDialog();
    QVERIFY(d != nullptr);
    QVERIFY(QTest::qWaitForWindowExposed(d));
    QCOMPARE(d->findChild<QSpinBox*>("exportFirst")->value(), 0);
    QCOMPARE(d->findChild<QSpinBox*>("exportLast")->value(), w->frameCount() - 1);
    QCOMPARE(d->findChild<QSpinBox*>("exportLast")->maximum(), w->frameCount() - 1);
    QCOMPARE(d->findChild<QComboBox*>("exportMethod")->currentText(), QString("implicit"));
    auto* path = d->findChild<QLineEdit*>("exportPath");
    auto* gltf = d->findChild<QComboBox*>("exportGltfMode");
    auto* axes = d->findChild<QComboBox*>("exportCacheAxes");
    QPushButton* go = d->findChild<QDialogButtonBox*>()->button(QDialogButtonBox::Ok);
    QVERIFY(path->text().endsWith("arm_bend.glb"));
    QVERIFY(gltf->isEnabled() && !axes->isEnabled() && go->isEnabled());
    path->setText(dir + "/a.MDD");
    QVERIFY(!gltf->isEnabled() && axes->isEnabled() && go->isEnabled());
    path->setText(dir + "/a_{frame}.obj");
    QVERIFY(!gltf->isEnabled() && !axes->isEnabled() && go->isEnabled());
    path->setText(dir + "/a.txt");
    QVERIFY(!go->isEnabled());
    QVERIFY(d->findChild<QLabel*>("exportFormat")->text().contains(".pc2"));
    path->setText(dir + "/a.gltf");
    d->findChild<QSpinBox*>("exportFirst")->setValue(40);
    d->findChild<QSpinBox*>("exportLast")->setValue(30);
    QVERIFY(!go->isEnabled());  // first after last
    d->findChild<QSpinBox*>("exportLast")->setValue(60);
    QVERIFY(go->isEnabled());
    QVERIFY(d->findChild<QLabel*>("exportFrames")->text().startsWith("21 of the 61 frames"));
    // For the eye: the dialog as the user sees it.
    QVERIFY(d->grab().save(workDir() + "/export_dialog.png"));
    QVERIFY(QGuiApplication::primaryScreen()->grabWindow(0).save(workDir() + "/export_screen.png"));
    d->close();
    QTRY_VERIFY(w->exportDialog() == nullptr);

    // A pair of methods offers its right-hand one; the rest pose is one frame.
    w->setMethod("lbs|dqs");
    w->setClip(-1);
    w->showExportDialog();
    d = w->exportDialog();
    QCOMPARE(d->findChild<QComboBox*>("exportMethod")->currentText(), QString("dqs"));
    QCOMPARE(d->findChild<QSpinBox*>("exportLast")->value(), 0);
    QVERIFY(!d->findChild<QSpinBox*>("exportLast")->isEnabled());
    QVERIFY(d->findChild<QLineEdit*>("exportPath")->text().endsWith("arm_rest.glb"));
  }

  void theDialogsExportWritesTheFile() {
    w->showExportDialog();
    QDialog* d = w->exportDialog();
    QVERIFY(d != nullptr);
    d->findChild<QLineEdit*>("exportPath")->setText(dir + "/from_dialog.pc2");
    d->findChild<QSpinBox*>("exportLast")->setValue(5);
    QSignalSpy done(w.get(), &MainWindow::exportFinished);
    d->findChild<QDialogButtonBox*>()->button(QDialogButtonBox::Ok)->click();
    QTRY_VERIFY(w->exportDialog() == nullptr);
    QTRY_VERIFY_WITH_TIMEOUT(!done.isEmpty(), 120000);
    QVERIFY2(done.front().at(0).toBool(), qPrintable(done.front().at(1).toString()));
    const Pc2 pc2 = readPc2(dir + "/from_dialog.pc2");
    QVERIFY(pc2.valid);
    QCOMPARE(pc2.samples, 6);
    QCOMPARE(pc2.vertices, 2594);
    // The next export starts in that folder and format.
    w->showExportDialog();
    QCOMPARE(w->exportDialog()->findChild<QLineEdit*>("exportPath")->text(), dir + "/arm_bend.pc2");
  }

  void bakedGltfAndPc2HoldTheViewportsFrames() {
    const int frames = w->frameCount();
    QCOMPARE(frames, 61);  // bend: 2 s at 30 fps
    QString message;
    QVERIFY2(exportAndWait(wholeClip("arm_bend.glb"), &message), qPrintable(message));
    const QString glb = dir + "/arm_bend.glb";
    QVERIFY(message.contains(glb));
    QVERIFY(message.contains("exported 61 frames of 2594 vertices (implicit, clip bend)"));
    QVERIFY(message.contains(QString("%1 bytes").arg(QFileInfo(glb).size())));
    QVERIFY(message.contains("reproduction error"));
    QCOMPARE(w->statusBar()->currentMessage(), message);
    const QJsonObject gltf = readGlbJson(glb);
    QVERIFY(!gltf.isEmpty());
    QCOMPARE(gltf["meshes"][0]["primitives"][0]["targets"].toArray().size(), frames);
    QCOMPARE(gltf["animations"][0]["name"].toString(), QString("bend"));
    QVERIFY(!gltf.contains("skins"));

    QVERIFY2(exportAndWait(wholeClip("arm_bend.pc2"), &message), qPrintable(message));
    const Pc2 pc2 = readPc2(dir + "/arm_bend.pc2");
    QVERIFY(pc2.valid);
    QCOMPARE(pc2.version, 1);
    QCOMPARE(pc2.vertices, 2594);
    QCOMPARE(pc2.samples, frames);
    QCOMPARE(pc2.start, 0.0f);
    QCOMPARE(pc2.rate, 1.0f);
    QVERIFY(message.contains(QString("%1 bytes").arg(pc2.fileSize)));
    // The implicit frames the viewport shows, not their base skinning.
    const float tol = 1e-5f * diagonal();
    for (int k : {0, 30, 60}) {
      const std::vector<glm::vec3> shown = shownAt(k);
      QVERIFY2(largestDistance(shown, &pc2.positions[size_t(k) * 2594]) < tol,
               qPrintable(QString("frame %1").arg(k)));
    }
    QVERIFY2(exportAndWait(wholeClip("lbs.pc2", "lbs"), &message), qPrintable(message));
    const Pc2 lbs = readPc2(dir + "/lbs.pc2");
    QVERIFY(lbs.valid);
    QVERIFY(largestDistance(shownAt(60), &lbs.positions[60 * 2594]) > 0.01f * diagonal());
  }

  void rangesTheRestPoseSkinnedGltfAndObjFrames() {
    w->setMethod("dqs");
    AnimationExport e = wholeClip("range.pc2", "dqs");
    e.first = 5;
    e.last = 20;
    e.step = 5;
    QString message;
    QVERIFY2(exportAndWait(e, &message), qPrintable(message));
    Pc2 pc2 = readPc2(e.path);
    QVERIFY(pc2.valid);
    QCOMPARE(pc2.samples, 4);
    QCOMPARE(pc2.start, 5.0f);
    QCOMPARE(pc2.rate, 5.0f);
    QVERIFY(largestDistance(shownAt(15), &pc2.positions[2 * 2594]) < 1e-5f * diagonal());

    // The rest pose (no clip) with the posing: its one posed frame.
    w->setClip(-1);
    w->setJointRotation(w->sceneInput().bones.at(1).joint, 60.0f, 0.0f, 0.0f);
    e = wholeClip("posed.pc2", "dqs");
    QCOMPARE(e.last, 0);
    QVERIFY2(exportAndWait(e, &message), qPrintable(message));
    QVERIFY(message.contains("1 frame of 2594 vertices (dqs, rest pose)"));
    pc2 = readPc2(e.path);
    QVERIFY(pc2.valid);
    QCOMPARE(pc2.samples, 1);
    const std::vector<glm::vec3> posed = w->sceneInput().meshes.front().positions;
    QVERIFY(largestDistance(posed, pc2.positions.data()) < 1e-5f * diagonal());

    w->document().resetPose();
    w->setClip(w->clips().indexOf("twist"));
    e = wholeClip("skinned.glb");
    e.gltfSkinned = true;
    QVERIFY2(exportAndWait(e, &message), qPrintable(message));
    QVERIFY(message.contains("glTF skinned"));
    // The writer's warnings reach the status bar (the arm's twist collapses LBS at the elbow).
    QVERIFY(message.contains("warning: ") && message.contains("near-singular"));
    const QJsonObject gltf = readGlbJson(e.path);
    QCOMPARE(gltf["skins"].toArray().size(), 1);
    QCOMPARE(gltf["animations"][0]["name"].toString(), QString("twist"));

    e = wholeClip("frame_{frame}.obj", "lbs");
    e.last = 2;
    QVERIFY2(exportAndWait(e, &message), qPrintable(message));
    for (const char* name : {"frame_0000.obj", "frame_0001.obj", "frame_0002.obj"}) {
      QFile obj(dir + "/" + name);
      QVERIFY2(obj.open(QIODevice::ReadOnly), name);
      QCOMPARE(obj.readAll().count("\nv "), 2594);
    }
    QVERIFY(!QFile::exists(dir + "/frame_0003.obj"));
  }

  void aCancelledExportLeavesNoFileAndTheUiGoesOn() {
    w->setFps(240);  // 481 implicit frames: far more work than the few steps before Cancel
    const AnimationExport e = wholeClip("cancelled.pc2");
    QCOMPARE(e.last, 480);
    QSignalSpy done(w.get(), &MainWindow::exportFinished);
    QVERIFY(w->exportAnimation(e));
    QVERIFY(w->isExporting());  // it runs in the background
    auto* cancel = w->findChild<QPushButton*>("exportCancel");
    QVERIFY(cancel != nullptr);
    QVERIFY(cancel->isVisible());
    // The viewport's own implicit deformer tracks a frame meanwhile (the worker has its own).
    w->setFrame(100);
    QVERIFY(isoskin::test::waitForTracking(w->document()));
    QVERIFY(!w->corrections().empty());
    QVERIFY(w->isExporting());
    cancel->click();
    QTRY_VERIFY_WITH_TIMEOUT(!done.isEmpty(), 120000);
    QCOMPARE(done.front().at(0).toBool(), false);
    QVERIFY(done.front().at(1).toString().contains("cancelled"));
    QVERIFY(!w->isExporting());
    QVERIFY(!cancel->isVisible());
    // No file, and no temporary one.
    QCOMPARE(QDir(dir).entryList(QDir::AllEntries | QDir::Hidden | QDir::NoDotAndDotDot),
             QStringList());
    QVERIFY(w->errorDialog() == nullptr);

    // Not cancelled, the same export ends with every frame, the event loop running meanwhile.
    int ticks = 0;
    QTimer tick;
    connect(&tick, &QTimer::timeout, [&]() { ++ticks; });
    tick.start(20);
    QString message;
    QVERIFY2(exportAndWait(e, &message), qPrintable(message));
    QVERIFY(ticks >= 1);
    const Pc2 pc2 = readPc2(e.path);
    QVERIFY(pc2.valid);
    QCOMPARE(pc2.samples, 481);
  }

  void badOutputsGiveAnErrorDialogNamingTheFile() {
    QString message;
    // A folder that does not exist: the worker fails and says so.
    AnimationExport e = wholeClip("missing/arm.pc2", "lbs");
    QVERIFY(!exportAndWait(e, &message));
    QVERIFY(w->errorDialog() != nullptr);
    QCOMPARE(w->errorDialog()->windowTitle(), QString("Export failed"));
    QVERIFY2(w->errorDialog()->text().contains(e.path), qPrintable(w->errorDialog()->text()));
    QVERIFY(!QFile::exists(e.path));
    w->errorDialog()->close();

    // A folder that may not be written (not for root, who may write anywhere).
    const QString locked = dir + "/locked";
    QVERIFY(QDir().mkpath(locked));
    QFile::setPermissions(locked, QFileDevice::ReadOwner | QFileDevice::ExeOwner);
    QFile probe(locked + "/probe");
    if (probe.open(QIODevice::WriteOnly)) {
      probe.remove();
      qInfo("running as a user who may write a read-only folder: that case is skipped");
    } else {
      e = wholeClip("locked/arm.glb", "lbs");
      QVERIFY(!exportAndWait(e, &message));
      QVERIFY(w->errorDialog() != nullptr);
      QVERIFY2(w->errorDialog()->text().contains(e.path), qPrintable(w->errorDialog()->text()));
      QVERIFY(QDir(locked).isEmpty(QDir::AllEntries | QDir::Hidden | QDir::NoDotAndDotDot));
      w->errorDialog()->close();
    }
    QFile::setPermissions(locked,
                          QFileDevice::ReadOwner | QFileDevice::WriteOwner | QFileDevice::ExeOwner);

    // Refused before any work: an unknown format, frames outside the clip.
    e = wholeClip("arm.txt");
    QVERIFY(!w->exportAnimation(e));
    QVERIFY(w->errorDialog() != nullptr);
    QVERIFY(w->errorDialog()->text().contains("arm.txt"));
    QVERIFY(w->errorDialog()->text().contains(".pc2"));
    w->errorDialog()->close();
    e = wholeClip("arm.pc2");
    e.last = w->frameCount();
    QVERIFY(!w->exportAnimation(e));
    QVERIFY(w->errorDialog()->text().contains("not in the clip"));
    w->errorDialog()->close();
    QVERIFY(!w->isExporting());
  }

  void aModelWithoutFieldsOrClipExportsItsOnePosedFrame() {
    const QString file = dir + "/triangle.gltf";
    isoskin::test::writeSyntheticGltf(file.toStdString(), {});
    w->openFile(file);
    QVERIFY(isoskin::test::waitForImport(*w));
    waitForBake(*w);
    QVERIFY(!w->isBaking());
    QVERIFY(!w->hasFields());
    QCOMPARE(w->frameCount(), 1);
    AnimationExport e = wholeClip("triangle.pc2");  // implicit: no fields
    QVERIFY(!w->exportAnimation(e));
    QVERIFY(w->errorDialog() != nullptr);
    QVERIFY(w->errorDialog()->text().contains("no fields"));
    w->errorDialog()->close();
    e.method = "lbs";
    QString message;
    QVERIFY2(exportAndWait(e, &message), qPrintable(message));
    const Pc2 pc2 = readPc2(e.path);
    QVERIFY(pc2.valid);
    QCOMPARE(pc2.samples, 1);
    QCOMPARE(pc2.vertices, 3);
  }
};

ISOSKIN_GUI_TEST_MAIN(ExportTest)

#include "export_test.moc"
