// QtTest of the rig inspector under churn: 30 shared models opened one after another (every third
// one dropped on the window), the first 20 with a re-bake started and cancelled, the last 10
// baked to the end. What one model leaves behind when the next replaces it (its rig, scene,
// fields, deformers, VTK pipelines, the import's buffers) must be freed: after the first model,
// the resident memory grows by at most 50 MB. A coarse bake keeps it quick.

#include <algorithm>
#include <cstdio>

#include <QDirIterator>
#include <QDropEvent>
#include <QMessageBox>
#include <QMimeData>
#include <QUrl>
#include <QtTest/QtTest>
#include <unistd.h>

#include "gui_test_support.h"
#include "isoskin/rig/import_sandbox.h"
#include "isoskin/rig/rig.h"
#include "isoskin/ui/main_window.h"

using isoskin::test::waitForBake;
using isoskin::test::waitForImport;
using isoskin::ui::MainWindow;

namespace {

// Resident bytes of this process (/proc/self/statm).
double residentMB() {
  unsigned long size = 0, resident = 0;
  if (FILE* f = std::fopen("/proc/self/statm", "r")) {
    if (std::fscanf(f, "%lu %lu", &size, &resident) != 2) resident = 0;
    std::fclose(f);
  }
  return static_cast<double>(resident) * static_cast<double>(sysconf(_SC_PAGESIZE)) / 1e6;
}

// The shared model files the inspector can open: those the importer reads into a rig with
// triangles (not the animation-only files), in name order.
QStringList openableModels(const QString& dir) {
  QStringList files;
  QDirIterator it(dir, {"*.gltf", "*.glb", "*.fbx", "*.dae"}, QDir::Files,
                  QDirIterator::Subdirectories);
  while (it.hasNext())
    files << it.next();
  std::sort(files.begin(), files.end());
  QStringList out;
  for (const QString& f : files) {
    try {
      isoskin::ImportReport report;
      const isoskin::Rig rig = isoskin::loadRigIsolated(f.toStdString(), {}, report);
      if (!rig.triangles.empty()) out << f;
    } catch (const std::exception& e) {
      qInfo("not a model to open: %s", e.what());
    }
  }
  return out;
}

// What a drop of `file` on the window does.
void drop(MainWindow& w, const QString& file) {
  QMimeData mime;
  mime.setUrls({QUrl::fromLocalFile(file)});
  const QPoint at(w.width() / 2, w.height() / 2);
  QDragEnterEvent enter(at, Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
  QApplication::sendEvent(&w, &enter);
  QVERIFY(enter.isAccepted());
  QDropEvent event(at, Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
  QApplication::sendEvent(&w, &event);
}

}  // namespace

class ChurnTest : public QObject {
  Q_OBJECT

 private slots:
  void thirtyModelsAndTwentyCancelledRebakesKeepTheMemory() {
    const QString dir = ISOSKIN_MODELS_DIR;
    if (!QDir(dir).exists())
      QSKIP(qPrintable("shared models folder absent: " + dir + " (set ISOSKIN_MODELS_DIR)"));
    const QStringList models = openableModels(dir);
    QVERIFY2(models.size() >= 3, qPrintable(models.join(", ")));

    MainWindow w;
    w.resize(1200, 800);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    isoskin::ImplicitSkinningParams coarse = w.params();
    coarse.field.resolution = 16;
    coarse.sampling.perBone = 20;
    w.setParams(coarse);
    QVERIFY(waitForBake(w));

    double afterFirst = 0.0;
    int cancelled = 0;
    for (int i = 0; i < 30; ++i) {
      const QString file = models[i % models.size()];
      if (i % 3 == 2)
        drop(w, file);
      else
        w.openFile(file);
      QVERIFY2(w.isImporting(), qPrintable(file));
      const bool opened = waitForImport(w);
      QVERIFY2(opened, qPrintable(file + ": " +
                                  (w.errorDialog() ? w.errorDialog()->text() : QString("no error"))));
      QCOMPARE(w.modelPath(), file);
      if (i >= 1 && i <= 20) {
        QVERIFY(w.isBaking());  // the model's own bake, restarted and cancelled
        w.rebake();
        w.cancelBake();
        QSignalSpy done(&w, &MainWindow::bakeFinished);
        QVERIFY(!w.isBaking() || done.wait(60000));
        QCOMPARE(w.bakeStatus(), QString("cancelled"));
        ++cancelled;
      } else {
        QVERIFY2(waitForBake(w), qPrintable(file));
        QVERIFY2(!w.bakeStatus().startsWith("failed"), qPrintable(w.bakeStatus()));
      }
      if (i == 0) afterFirst = residentMB();
    }
    QCOMPARE(cancelled, 20);
    const double atEnd = residentMB();
    qInfo("resident memory: %.1f MB after the first model, %.1f MB after 30 (growth %.1f MB)",
          afterFirst, atEnd, atEnd - afterFirst);
    QVERIFY2(atEnd - afterFirst <= 50.0,
             qPrintable(QString("grew by %1 MB").arg(atEnd - afterFirst, 0, 'f', 1)));
  }
};

ISOSKIN_GUI_TEST_MAIN(ChurnTest)

#include "churn_test.moc"
