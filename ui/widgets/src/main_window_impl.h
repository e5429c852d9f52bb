#pragma once
// The main window's private state (main_window.cpp builds and wires it; main_window_api.cpp
// forwards the public API to it).

#include <memory>

#include <QMenu>
#include <QMessageBox>
#include <QPointer>

#include "bones_dock.h"
#include "diagnostics_dock.h"
#include "export_dialog.h"
#include "export_job.h"
#include "import_limits_dialog.h"
#include "isoskin/ui/main_window.h"
#include "isoskin/ui/rig_document.h"
#include "job_status.h"
#include "layers_dock.h"
#include "params_dock.h"
#include "timeline_dock.h"
#include "vtk_views.h"

namespace isoskin::ui {

struct MainWindow::Impl {
  MainWindow* self = nullptr;
  // Destroyed first (waiting for a running bake), before the widgets that
  // observe it.
  std::unique_ptr<RigDocument> doc;
  // Cancels and waits for a running export when destroyed.
  std::unique_ptr<ExportJob> exportJob;

  Viewport* viewport = nullptr;
  BonesDock* bones = nullptr;
  ParamsDock* params = nullptr;
  DiagnosticsDock* diagnostics = nullptr;
  TimelineDock* timeline = nullptr;
  LayersDock* layers = nullptr;
  QMenu* recentMenu = nullptr;
  JobStatus* importStatus = nullptr;
  JobStatus* exportStatus = nullptr;
  JobStatus* trackingStatus = nullptr;
  QPointer<QMessageBox> error;
  QPointer<ExportDialog> exportDialog;
  QPointer<ImportLimitsDialog> importLimitsDialog;

  void buildUi();
  void wireViewport();
  void wireWindow();
  void wireImport();
  void wireExport();
  void wireTracking();
  void buildMenus();
  void showError(const QString& title, const QString& text);
  void addRecent(const QString& file);
  void refreshRecentMenu();
};

}  // namespace isoskin::ui
