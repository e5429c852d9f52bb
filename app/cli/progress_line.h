#pragma once
// A progress line on stderr for long CLI runs; Ctrl-C asks the operation to stop cleanly.

#include <string>

#include "isoskin/base/progress.h"

namespace isoskin::cli {

class ProgressLine : public Progress {
 public:
  ProgressLine();
  ~ProgressLine() override;
  void start(const char* name) override;
  bool wasInterrupted(int percent) override;
  void end() override;

 private:
  std::string name_;
  int shown_ = -1;
  bool tty_ = false;
};

}  // namespace isoskin::cli
