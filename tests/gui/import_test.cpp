// QtTest of opening a model in the rig inspector: the file is read in the import worker process
// from a worker thread, so the event loop runs meanwhile with a busy bar and Cancel in the status
// bar; Cancel kills the worker and keeps the model open; a worker that crashes or passes a limit
// gives an error dialog naming the file, and the model open stays. Stand-in workers (shell
// scripts named by ISOSKIN_IMPORT_WORKER) make the import slow, endless or crash on purpose.

#include <csignal>
#include <string>

#include <QDirIterator>
#include <QFile>
#include <QLabel>
#include <QMessageBox>
#include <QProgressBar>
#include <QPushButton>
#include <QSignalSpy>
#include <QStatusBar>
#include <QTimer>
#include <QtTest/QtTest>

#include "gui_test_support.h"
#include "isoskin/rig/import_sandbox.h"
#include "isoskin/ui/main_window.h"
#include "isoskin/ui/rig_document.h"
#include "synthetic_gltf.h"

using isoskin::ImportLimits;
using isoskin::test::waitForImport;
using isoskin::test::workDir;
using isoskin::ui::MainWindow;

namespace {

// A stand-in import worker running `script`, named by ISOSKIN_IMPORT_WORKER until destroyed.
class StandInWorker {
 public:
  StandInWorker(const QString& name, const QString& script) : path_(workDir() + "/" + name) {
    QFile f(path_);
    if (f.open(QIODevice::WriteOnly)) f.write(("#!/bin/sh\n" + script + "\n").toUtf8());
    f.close();
    f.setPermissions(QFile::ReadOwner | QFile::WriteOwner | QFile::ExeOwner);
    qputenv("ISOSKIN_IMPORT_WORKER", path_.toLocal8Bit());
  }
  ~StandInWorker() { qunsetenv("ISOSKIN_IMPORT_WORKER"); }

 private:
  QString path_;
};

// The processes whose parent is this one, as (pid, name) from /proc/PID/stat.
QList<QPair<int, QString>> childProcesses() {
  QList<QPair<int, QString>> out;
  const QString self = QString::number(QCoreApplication::applicationPid());
  QDirIterator it("/proc", QDir::Dirs | QDir::NoDotAndDotDot);
  while (it.hasNext()) {
    it.next();
    bool number = false;
    const int pid = it.fileName().toInt(&number);
    if (!number) continue;
    QFile stat(it.filePath() + "/stat");
    if (!stat.open(QIODevice::ReadOnly)) continue;
    const QString line = QString::fromLocal8Bit(stat.readAll());
    // "PID (NAME) STATE PPID ...": the name may hold spaces and parentheses.
    const int open = line.indexOf('('), close = line.lastIndexOf(')');
    if (open < 0 || close < open) continue;
    const QStringList rest = line.mid(close + 2).split(' ');
    if (rest.size() > 1 && rest[1] == self) out.append({pid, line.mid(open + 1, close - open - 1)});
  }
  return out;
}

bool processExists(int pid) {
  return ::kill(pid, 0) == 0 || errno != ESRCH;
}

}  // namespace

class ImportTest : public QObject {
  Q_OBJECT

 private:
  std::unique_ptr<MainWindow> w;
  QString model;  // a valid one-triangle glTF

  void expectTheArmStays() {
    QCOMPARE(w->modelPath(), QString("arm"));
    QCOMPARE(w->sceneInput().meshes.front().positions.size(), size_t(2594));
  }

 private slots:
  void initTestCase() {
    model = workDir() + "/triangle.gltf";
    isoskin::test::writeSyntheticGltf(model.toStdString(), {});
  }
  void init() {
    w = std::make_unique<MainWindow>();
    QVERIFY(isoskin::test::showWindow(*w));
  }
  void cleanup() { isoskin::test::closeWindow(w); }

  void theLimitsAreTheCommandLinesDefaults() {
    const ImportLimits got = w->document().importLimits();
    const ImportLimits cli;  // what isoskin-cli uses without --import-memory/--import-seconds
    QCOMPARE(got.memoryBytes, ImportLimits::defaultMemoryBytes());
    QCOMPARE(got.memoryBytes, cli.memoryBytes);
    QCOMPARE(got.cpuSeconds, 120.0);
    QCOMPARE(got.wallSeconds, 180.0);
  }

  // The worker waits 4 s before it reads the file: the event loop runs meanwhile (a 20 ms timer
  // ticks ten times well before the file is read, even under ASan on a loaded machine, where a
  // repaint can take a few hundred ms) and the status bar shows the busy bar and Cancel, gone
  // once the model is in place.
  void theUiRunsWhileAFileIsRead() {
    const std::string real = isoskin::importWorkerPath();
    QVERIFY(!real.empty());
    StandInWorker slow("slow_worker",
                       "sleep 4\nexec '" + QString::fromStdString(real) + "' \"$@\"");
    QSignalSpy loaded(w.get(), &MainWindow::modelLoaded);
    int ticks = 0;
    QTimer tick;
    connect(&tick, &QTimer::timeout, [&]() { ++ticks; });
    tick.start(20);
    w->openFile(model);
    QVERIFY(w->isImporting());
    auto* bar = w->statusBar()->findChild<QProgressBar*>("importProgress");
    auto* cancel = w->statusBar()->findChild<QPushButton*>("importCancel");
    auto* label = w->statusBar()->findChild<QLabel*>("importLabel");
    QVERIFY(bar != nullptr && cancel != nullptr && label != nullptr);
    QVERIFY(bar->isVisible());
    QCOMPARE(bar->maximum(), 0);  // busy: the worker gives no percentage
    QVERIFY(cancel->isVisible() && cancel->isEnabled());
    QVERIFY(label->text().contains("triangle.gltf"));
    QTRY_VERIFY2_WITH_TIMEOUT(ticks >= 10, qPrintable(QString::number(ticks)), 3000);
    QVERIFY(w->isImporting());
    expectTheArmStays();  // not replaced until the new one is read
    QVERIFY(waitForImport(*w));
    QCOMPARE(loaded.count(), 1);
    QCOMPARE(w->modelPath(), model);
    QCOMPARE(w->sceneInput().meshes.front().positions.size(), size_t(3));
    QVERIFY(!bar->isVisible());
    QVERIFY(w->errorDialog() == nullptr);
  }

  // Cancel kills the worker process (here one that never answers) at once; the arm stays.
  void cancelKillsTheWorkerAndKeepsTheModel() {
    QVERIFY(isoskin::test::waitForBake(*w));
    const auto armRig = w->document().rig();
    StandInWorker endless("endless_worker", "exec sleep 300");
    w->openFile(model);
    int worker = -1;
    QTRY_VERIFY_WITH_TIMEOUT(
        [&]() {
          for (const auto& child : childProcesses())
            if (child.second == "sleep") worker = child.first;
          return worker > 0;
        }(),
        10000);
    QVERIFY(w->isImporting());
    QSignalSpy finished(w.get(), &MainWindow::importFinished);
    auto* cancel = w->statusBar()->findChild<QPushButton*>("importCancel");
    QVERIFY(cancel != nullptr && cancel->isVisible());
    cancel->click();
    QVERIFY(finished.wait(5000));
    QCOMPARE(finished.count(), 1);
    QCOMPARE(finished.front().at(0).toBool(), false);
    QVERIFY(!w->isImporting());
    QVERIFY2(!processExists(worker), "the worker process outlived Cancel");
    QVERIFY(w->document().rig() == armRig);
    expectTheArmStays();
    QVERIFY(w->hasFields());  // and its fields
    QVERIFY(w->errorDialog() == nullptr);
    QVERIFY(w->statusBar()->currentMessage().contains("cancelled"));
    QVERIFY(!cancel->isVisible());
  }

  // A second file opened while the first is read replaces it: one import, the second model.
  void openingAgainReplacesTheRunningImport() {
    const std::string real = isoskin::importWorkerPath();
    StandInWorker slow("slow_worker",
                       "sleep 1\nexec '" + QString::fromStdString(real) + "' \"$@\"");
    const QString other = workDir() + "/other.gltf";
    QVERIFY(QFile::copy(model, other) || QFile::exists(other));
    QSignalSpy finished(w.get(), &MainWindow::importFinished);
    QSignalSpy loaded(w.get(), &MainWindow::modelLoaded);
    w->openFile(model);
    w->openFile(other);
    QVERIFY(waitForImport(*w));
    QCOMPARE(finished.count(), 1);
    QCOMPARE(loaded.count(), 1);
    QCOMPARE(w->modelPath(), other);
  }

  // A worker that crashes, and one that passes the wall-clock limit: an error dialog naming the
  // file, the arm stays.
  void aWorkerThatCrashesOrPassesALimitIsAnError() {
    {
      StandInWorker crash("crashing_worker", "kill -SEGV $$");
      w->openFile(model);
      QVERIFY(!waitForImport(*w));
      QVERIFY(w->errorDialog() != nullptr);
      QVERIFY(w->errorDialog()->windowTitle().contains("triangle.gltf"));
      QVERIFY2(w->errorDialog()->text().contains("triangle.gltf") &&
                   w->errorDialog()->text().contains("crashed"),
               qPrintable(w->errorDialog()->text()));
      expectTheArmStays();
      w->errorDialog()->close();
    }
    {
      StandInWorker endless("endless_worker", "exec sleep 300");
      ImportLimits limits;
      limits.setSeconds(1.0);  // --import-seconds 1: 1.5 s on the wall clock
      w->document().setImportLimits(limits);
      w->openFile(model);
      QVERIFY(!waitForImport(*w, 20000));
      QVERIFY(w->errorDialog() != nullptr);
      QVERIFY2(w->errorDialog()->text().contains("triangle.gltf") &&
                   w->errorDialog()->text().contains("import limit"),
               qPrintable(w->errorDialog()->text()));
      expectTheArmStays();
    }
  }
};

ISOSKIN_GUI_TEST_MAIN(ImportTest)

#include "import_test.moc"
