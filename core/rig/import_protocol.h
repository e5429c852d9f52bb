#pragma once
// What isoskin-import and loadRigIsolated say to each other (import_sandbox.h). The worker
// writes frames on file descriptor 3: one byte of kind, a uint64 payload length, the payload.
// Private to core/rig.

#include <cstdint>

namespace isoskin::import_protocol {

constexpr int kAnswerFd = 3;

enum Frame : char {
  kReading = 'F',  // payload: the path of the file the worker starts to read
  kRig = 'R',      // payload: encodeImport(rig, report); the last frame
  kAnswer = 'A',   // payload: what a worker task returned (runIsolated); the last frame
  kError = 'E',    // payload: the InputError's source, '\0', its problem; the last frame
};

/// The worker's exit codes besides 0 (a frame says how it went) and death by a signal.
enum Exit : int {
  kExitUsage = 2,
  kExitOutOfMemory = 3,  // operator new failed under the memory limit
  kExitNoAnswer = 4,     // the answer could not be written
};

}  // namespace isoskin::import_protocol
