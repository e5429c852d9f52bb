#pragma once
// A progress line on stderr for long CLI runs; Ctrl-C asks the operation to stop cleanly.

#include <csignal>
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

  /// The signal (SIGINT, SIGTERM) that asked a ProgressLine to stop, or 0.
  static int interruptedBy();

 private:
  using Handler = void (*)(int);
  Handler previousInt_ = SIG_DFL;
  Handler previousTerm_ = SIG_DFL;
  std::string name_;
  int shown_ = -1;
  bool tty_ = false;
};

}  // namespace isoskin::cli
