#pragma once
// Progress and cancellation for long operations, in the shape of OpenVDB's interrupter:
// start(name), wasInterrupted(percent) polled as the work goes, end().

namespace isoskin {

class Progress {
 public:
  virtual ~Progress() = default;
  virtual void start(const char* /*name*/) {}
  /// Reports percent done (0..100, or -1 when unknown); returns true to ask for a stop.
  virtual bool wasInterrupted(int /*percent*/ = -1) { return false; }
  virtual void end() {}
};

/// A Progress that reports nothing and never interrupts.
inline Progress& noProgress() {
  static Progress none;
  return none;
}

}  // namespace isoskin
