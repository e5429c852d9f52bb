// QtTest of the rig inspector under churn: 30 shared models opened one after another (every third
// one dropped on the window), each baked and looked at for half a second, and on 20 of them a
// re-bake started and cancelled. What one model leaves behind when the next replaces it (its rig,
// scene, fields, deformers, VTK pipelines, the import's buffers) must be freed: with the same
// model open again after a whole round of the others, the heap in use has grown by at most 10 MB
// and the resident memory by at most 50 MB. A coarse bake keeps it quick.
//
// Measured from the first model instead, with no pause between models, the resident growth read
// -12 to +71 MB over 17 runs of one build (4 over 50), and the heap in use with the last model
// open 74 to 117 MB: memory still held when the next model arrives stays held, by an amount
// that depends on timing (without the cancelled re-bakes, 0 to 6 MB). With the pause, the heap's
// growth over a round read 2.2 to 2.4 MB in 4 runs and the resident growth 3 to 33 MB; but run
// beside other tests, 33 to 40 MB in some runs. That was Mesa llvmpipe's rasterising threads,
// whose buffers (about 38 MB) were held or not depending on the timing of the renders: the CTest
// runs this with LP_NUM_THREADS=0, and the heap at each model then reads the same to 0.1 MB run
// after run (with the same model open a round apart: 74.2 then 73.7 MB, twice, under load).

#include <algorithm>
#include <cstdio>
#include <cstdlib>  // defines __GLIBC__ with glibc

#if defined(__GLIBC__)
#include <malloc.h>
#endif
#include <unistd.h>
#include <QDirIterator>
#include <QDropEvent>
#include <QMessageBox>
#include <QMimeData>
#include <QUrl>
#include <QtTest/QtTest>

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

// MB in use on the heap (glibc: every arena's, mmapped blocks included; elsewhere 0): unlike the
// resident size, it does not depend on how the allocator's arenas are fragmented.
double heapInUseMB() {
#if defined(__GLIBC__)
  const struct mallinfo2 m = mallinfo2();
  return static_cast<double>(m.uordblks + m.hblkhd) / 1e6;
#else
  return 0.0;
#endif
}

// Resident MB once the inspector is idle: it gives freed memory back to the system a moment
// after a model or its fields are replaced (freed_memory.h), not in the middle of a change.
double idleResidentMB() {
  QTest::qWait(1000);
  return residentMB();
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
    QVERIFY(isoskin::test::showWindow(w));
    isoskin::ImplicitSkinningParams coarse = w.params();
    coarse.field.resolution = 16;
    coarse.sampling.perBone = 20;
    w.setParams(coarse);
    QVERIFY(waitForBake(w));
    isoskin::ImplicitSkinningParams fine = coarse;  // seconds of work: time enough to cancel
    fine.field.resolution = 256;
    fine.sampling.perBone = 400;

    // The last model opened, and the same one a round of all the models before it.
    const int last = 29, first = last - static_cast<int>(models.size());
    QVERIFY2(first >= 0, qPrintable(QString("%1 models: more than a round").arg(models.size())));
    double residentFirst = 0.0, heapFirst = 0.0;
    int cancelled = 0;
    for (int i = 0; i <= last; ++i) {
      const QString file = models[i % models.size()];
      if (i % 3 == 2)
        drop(w, file);
      else
        w.openFile(file);
      QVERIFY2(w.isImporting(), qPrintable(file));
      const bool opened = waitForImport(w);
      QVERIFY2(opened,
               qPrintable(file + ": " +
                          (w.errorDialog() ? w.errorDialog()->text() : QString("no error"))));
      QCOMPARE(w.modelPath(), file);
      QVERIFY2(!w.isBaking() || waitForBake(w), qPrintable(file));  // a model may have no field
      QVERIFY2(!w.bakeStatus().startsWith("failed"), qPrintable(w.bakeStatus()));
      // A re-bake from scratch, as a change of the resolution asks, cancelled at once; then
      // back to the coarse fields, which are kept (only the deformer is made again). A model
      // without fields bakes in no time, too soon to cancel.
      if (i >= 1 && cancelled < 20 && w.hasFields()) {
        QSignalSpy done(&w, &MainWindow::bakeFinished);
        w.setParams(fine);
        QVERIFY(w.isBaking());
        w.cancelBake();
        QVERIFY(done.wait(60000));
        QCOMPARE(done.front().at(0).toBool(), false);
        QCOMPARE(w.bakeStatus(), QString("cancelled"));
        QVERIFY(w.hasFields());
        ++cancelled;
        w.setParams(coarse);
        QVERIFY(waitForBake(w));
      }
      QTest::qWait(500);  // looked at
      if (i == first) {
        residentFirst = idleResidentMB();
        heapFirst = heapInUseMB();
      }
    }
    QCOMPARE(cancelled, 20);
    const double residentEnd = idleResidentMB(), heapEnd = heapInUseMB();
    qInfo(
        "with %s open, model %d and again model %d: heap in use %.1f then %.1f MB (growth %.1f "
        "MB), resident %.1f then %.1f MB (growth %.1f MB)",
        qPrintable(QFileInfo(models[last % models.size()]).fileName()), first + 1, last + 1,
        heapFirst, heapEnd, heapEnd - heapFirst, residentFirst, residentEnd,
        residentEnd - residentFirst);
#if defined(__SANITIZE_ADDRESS__)
    // ASan keeps freed blocks in its quarantine (256 MB by default) to catch use after free, so
    // the resident size says nothing there; under ASan this test is LeakSanitizer's at exit.
    qInfo("under AddressSanitizer: the growth is not judged, LeakSanitizer checks at exit");
#else
    QVERIFY2(heapEnd - heapFirst <= 10.0,
             qPrintable(QString("the heap grew by %1 MB").arg(heapEnd - heapFirst, 0, 'f', 1)));
    QVERIFY2(residentEnd - residentFirst <= 50.0,
             qPrintable(QString("the resident memory grew by %1 MB")
                            .arg(residentEnd - residentFirst, 0, 'f', 1)));
#endif
  }
};

ISOSKIN_GUI_TEST_MAIN(ChurnTest)

#include "churn_test.moc"
