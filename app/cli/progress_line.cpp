#include "progress_line.h"

#include <csignal>
#include <cstdio>

#include <unistd.h>

namespace isoskin::cli {
namespace {

volatile std::sig_atomic_t gInterrupted = 0;

extern "C" void onInterrupt(int sig) {
  gInterrupted = sig;
}

}  // namespace

// Progress lines may nest (an import inside a command's run): each puts back what it found.
ProgressLine::ProgressLine() : tty_(isatty(STDERR_FILENO) != 0) {
  previousInt_ = std::signal(SIGINT, onInterrupt);
  previousTerm_ = std::signal(SIGTERM, onInterrupt);
}

ProgressLine::~ProgressLine() {
  std::signal(SIGINT, previousInt_);
  std::signal(SIGTERM, previousTerm_);
}

int ProgressLine::interruptedBy() {
  return gInterrupted;
}

void ProgressLine::start(const char* name) {
  name_ = name;
  shown_ = -1;
}

bool ProgressLine::wasInterrupted(int percent) {
  // On a terminal, redraw one line; in a log, print every 10%.
  if (percent >= 0 && (tty_ ? percent != shown_ : percent / 10 != shown_ / 10 || shown_ < 0)) {
    std::fprintf(stderr, tty_ ? "\r%s: %3d%%" : "%s: %3d%%\n", name_.c_str(), percent);
    std::fflush(stderr);
    shown_ = percent;
  }
  return gInterrupted != 0;
}

void ProgressLine::end() {
  if (tty_ && shown_ >= 0) std::fputc('\n', stderr);
  if (gInterrupted) std::fprintf(stderr, "%s: interrupted, no output written\n", name_.c_str());
}

}  // namespace isoskin::cli
