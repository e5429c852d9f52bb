// QtTest of File > Import limits: the dialog shows the document's limits, OK applies and keeps
// them (QSettings), Restore defaults and Cancel, a new window starts with the kept limits, a
// kept value out of range is the default, and a real model passing a tiny memory limit is an
// error dialog, not a hang.

#include <cmath>

#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QPushButton>
#include <QSettings>
#include <QSpinBox>
#include <QStatusBar>
#include <QtTest/QtTest>

#include "gui_test_support.h"
#include "isoskin/rig/import_sandbox.h"
#include "isoskin/ui/main_window.h"
#include "isoskin/ui/rig_document.h"

using isoskin::ImportLimits;
using isoskin::ui::MainWindow;

namespace {

constexpr uint64_t kMiB = 1048576;

ImportLimits limitsOf(uint64_t mib, double seconds) {
  ImportLimits l;
  l.memoryBytes = mib * kMiB;
  l.setSeconds(seconds);
  return l;
}

}  // namespace

class ImportLimitsTest : public QObject {
  Q_OBJECT

 private:
  std::unique_ptr<MainWindow> w;
  QSpinBox* memory = nullptr;
  QDoubleSpinBox* seconds = nullptr;

  // Opens File > Import limits and finds its spin boxes.
  bool openDialog() {
    w->showImportLimitsDialog();
    QDialog* d = w->importLimitsDialog();
    if (d == nullptr || !QTest::qWaitForWindowExposed(d)) return false;
    memory = d->findChild<QSpinBox*>("importMemory");
    seconds = d->findChild<QDoubleSpinBox*>("importSeconds");
    return memory != nullptr && seconds != nullptr;
  }

  void click(QDialogButtonBox::StandardButton which) {
    w->importLimitsDialog()->findChild<QDialogButtonBox*>()->button(which)->click();
  }

 private slots:
  void initTestCase() {
    // Settings of this test alone, whatever folder it runs in.
    QCoreApplication::setApplicationName("isoskin-import-limits-test");
  }
  void init() {
    QSettings().remove("import");
    w = std::make_unique<MainWindow>();
    QVERIFY(isoskin::test::showWindow(*w));
  }
  void cleanup() {
    isoskin::test::closeWindow(w);
    QSettings().remove("import");
  }

  void theDialogShowsTheDocumentsLimits() {
    w->document().setImportLimits(limitsOf(300, 7.5));
    QVERIFY(openDialog());
    QCOMPARE(memory->value(), 300);
    QCOMPARE(seconds->value(), 7.5);
    QCOMPARE(memory->minimum(), 16);  // the command line's bounds
    QCOMPARE(memory->maximum(), 1048576);
    QCOMPARE(seconds->minimum(), 1.0);
    QCOMPARE(seconds->maximum(), 86400.0);
  }

  void okAppliesAndKeepsTheLimits() {
    QVERIFY(openDialog());
    memory->setValue(512);
    seconds->setValue(30.0);
    click(QDialogButtonBox::Ok);
    QTRY_VERIFY(w->importLimitsDialog() == nullptr);
    const ImportLimits got = w->document().importLimits();
    QCOMPARE(got.memoryBytes, 512 * kMiB);
    QCOMPARE(got.cpuSeconds, 30.0);
    QCOMPARE(got.wallSeconds, 45.0);
    const QSettings s;
    QCOMPARE(s.value("import/memoryMiB").toInt(), 512);
    QCOMPARE(s.value("import/seconds").toDouble(), 30.0);
    QVERIFY2(w->statusBar()->currentMessage().contains("import limits: 512 MiB, 30 s"),
             qPrintable(w->statusBar()->currentMessage()));
  }

  void restoreDefaultsAndCancel() {
    w->document().setImportLimits(limitsOf(300, 7.5));
    QVERIFY(openDialog());
    click(QDialogButtonBox::RestoreDefaults);
    const ImportLimits defaults;
    QCOMPARE(memory->value(),
             static_cast<int>(std::round(double(defaults.memoryBytes) / double(kMiB))));
    QCOMPARE(seconds->value(), defaults.cpuSeconds);
    QVERIFY(w->importLimitsDialog()->isVisible());  // only the spin boxes change
    click(QDialogButtonBox::Cancel);
    QTRY_VERIFY(w->importLimitsDialog() == nullptr);
    QCOMPARE(w->document().importLimits().memoryBytes, 300 * kMiB);
    QVERIFY(!QSettings().contains("import/memoryMiB"));
  }

  void aNewWindowStartsWithTheKeptLimits() {
    QVERIFY(openDialog());
    memory->setValue(2048);
    seconds->setValue(5.0);
    click(QDialogButtonBox::Ok);
    QTRY_VERIFY(w->importLimitsDialog() == nullptr);
    isoskin::test::closeWindow(w);
    w = std::make_unique<MainWindow>();
    const ImportLimits got = w->document().importLimits();
    QCOMPARE(got.memoryBytes, 2048 * kMiB);
    QCOMPARE(got.cpuSeconds, 5.0);
    QCOMPARE(got.wallSeconds, 7.5);
  }

  // Each kept value stands alone: one out of range or not a number is the default, the other
  // stays.
  void aKeptValueOutOfRangeIsTheDefault() {
    const ImportLimits defaults;
    struct Kept {
      QVariant memoryMiB, seconds;
      uint64_t memoryBytes;
      double cpuSeconds;
    };
    for (const Kept& k : {Kept{8, 60, defaults.memoryBytes, 60.0},
                          Kept{2000000, 0.5, defaults.memoryBytes, defaults.cpuSeconds},
                          Kept{64, "lots", 64 * kMiB, defaults.cpuSeconds}}) {
      QSettings().setValue("import/memoryMiB", k.memoryMiB);
      QSettings().setValue("import/seconds", k.seconds);
      isoskin::test::closeWindow(w);
      w = std::make_unique<MainWindow>();
      const ImportLimits got = w->document().importLimits();
      QCOMPARE(got.memoryBytes, k.memoryBytes);
      QCOMPARE(got.cpuSeconds, k.cpuSeconds);
    }
  }

  // 16 MiB through the dialog: the worker passes it reading the largest shared model, and the
  // error dialog names the file and the limit (within seconds, not at the 120 s time limit).
  void aTinyMemoryLimitRefusesARealModel() {
    const QString model =
        QString(ISOSKIN_MODELS_DIR) + "/quaternius_smooth_male/Smooth_Male_Casual.fbx";
    if (!QFile::exists(model))
      QSKIP(qPrintable("shared model absent: " + model + " (set ISOSKIN_MODELS_DIR)"));
    QVERIFY(openDialog());
    memory->setValue(16);
    click(QDialogButtonBox::Ok);
    QTRY_VERIFY(w->importLimitsDialog() == nullptr);
    QElapsedTimer t;
    t.start();
    w->openFile(model);
    QVERIFY(!isoskin::test::waitForImport(*w, 60000));
    QVERIFY2(t.elapsed() < 30000, qPrintable(QString::number(t.elapsed())));
    QVERIFY(w->errorDialog() != nullptr);
    const QString text = w->errorDialog()->text();
    QVERIFY2(text.contains("Smooth_Male_Casual.fbx") && text.contains("import limit of 16 MiB"),
             qPrintable(text));
    QCOMPARE(w->modelPath(), QString("arm"));
  }
};

ISOSKIN_GUI_TEST_MAIN(ImportLimitsTest)

#include "import_limits_test.moc"
