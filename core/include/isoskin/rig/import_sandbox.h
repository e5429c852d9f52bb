#pragma once
// Import of untrusted model files in a worker process, as thumbnailers do.
//
// Assimp (Debian 12's 5.2.4) ships with its assertions on and no way to replace their handler,
// and some corrupt files make it crash or allocate without end. None of that can be caught in
// the process that reads the file, so loadRigIsolated runs loadRig in `isoskin-import`, a small
// executable started with posix_spawn (no fork of a process that has TBB or Qt threads), under
// a memory, CPU-time and wall-time limit, and reads the rig back in the compact form of
// rig_serial.h. Whatever the worker does (an abort, a segfault, a runaway allocation, an
// endless loop) becomes an InputError naming the file, within a fraction of a second of
// reaching a limit; the calling process never holds the half-read scene.

#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "isoskin/base/progress.h"
#include "isoskin/rig/rig.h"
#include "isoskin/rig/rig_import.h"

namespace isoskin {

struct ImportLimits {
  /// Memory the import may use, bytes: the worker's address space above what it maps at start
  /// (RLIMIT_AS) and its resident size, which the caller checks every 20 ms (the only limit in
  /// sanitizer builds, whose shadow memory rules out RLIMIT_AS). The largest shared model
  /// (quaternius_smooth_male, 2 MB) peaks at 35 MB resident, so the default leaves a wide
  /// margin; a corrupt file that allocates without end reaches it in a few seconds.
  uint64_t memoryBytes = defaultMemoryBytes();
  /// CPU seconds of the worker (RLIMIT_CPU); the largest shared model takes 0.1 s.
  double cpuSeconds = 120.0;
  /// Wall-clock seconds before the caller kills the worker (a worker stuck waiting on I/O).
  double wallSeconds = 180.0;

  /// 4 GiB, or half the machine's physical memory when that is less: a desktop survives it.
  static uint64_t defaultMemoryBytes();
  /// What --import-seconds S sets (isoskin-cli and isoskin): `cpu` CPU seconds and 1.5 times
  /// that on the wall clock, the margin for a worker that also waits on the disk.
  void setSeconds(double cpu);
};

/// loadRig(model, animFiles) in the worker under `limits`. The model "default" without
/// animation files is built in this process (no file is read). `report` receives the import's
/// warnings (appended) and counts. Polls `progress.wasInterrupted()` every 20 ms and throws
/// Cancelled when it asks to stop (the worker is killed), so a GUI can call this from a worker
/// thread with a Cancel button. Throws InputError naming the file being read for anything
/// loadRig refuses, and for an abort, a crash or a limit reached in the worker; throws
/// std::runtime_error when the worker program cannot be found or started.
Rig loadRigIsolated(const std::string& model, const std::vector<std::string>& animFiles,
                    ImportReport& report, const ImportLimits& limits = {},
                    Progress& progress = noProgress());

/// Runs a task of the worker (`task` = its name, as importWorkerMain's `tasks` know it, then
/// its arguments; the first argument is the file it reads) under `limits`, and returns what the
/// task returned. `reader` names what reads the file in the messages ("the fields reader
/// (OpenVDB)"). The same errors as loadRigIsolated, naming the file.
std::string runIsolated(const std::vector<std::string>& task, const std::string& file,
                        const std::string& reader, const ImportLimits& limits, Progress& progress);

/// A task of the worker: from its arguments, the bytes to hand back.
using WorkerTask = std::function<std::string(const std::vector<std::string>& args)>;

/// The worker's side: `isoskin-import MEMORY_BYTES CPU_SECONDS MODEL [ANIM...]` applies the
/// limits to itself, runs loadRig, writes the answer on file descriptor 3 and ends the process
/// (it returns only the usage error's exit code); `... NAME ARGS...`, NAME a key of `tasks`,
/// runs that task instead (the modules after rig add theirs: the fields reader). Only the
/// isoskin-import executable calls it.
int importWorkerMain(int argc, char** argv, const std::map<std::string, WorkerTask>& tasks = {});

/// Where loadRigIsolated finds isoskin-import: $ISOSKIN_IMPORT_WORKER when set, else beside
/// the running executable, else ../libexec/isoskin/ from it (installed), else in the build
/// tree. Empty when none of them exists.
std::string importWorkerPath();

}  // namespace isoskin
