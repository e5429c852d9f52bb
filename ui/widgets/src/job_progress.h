#pragma once
// The Progress a background job of the inspector reports through (the bake, the export, the
// import): the worker thread writes its percentage, the UI thread polls it and sets the cancel
// flag, which the job sees at its next check (core throws Cancelled).

#include <atomic>

#include "isoskin/base/progress.h"

namespace isoskin::ui {

class JobProgress : public Progress {
 public:
  std::atomic<bool> cancel{false};
  std::atomic<int> percent{0};
  bool wasInterrupted(int p) override {
    if (p >= 0) percent = p;
    return cancel.load();
  }
};

}  // namespace isoskin::ui
