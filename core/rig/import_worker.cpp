// The worker side of the import sandbox (import_sandbox.h): limits itself, reads the files and
// writes its answer frames on file descriptor 3 (import_protocol.h).

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <new>
#include <string>

#include <signal.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <unistd.h>

#include "import_protocol.h"
#include "isoskin/base/error.h"
#include "isoskin/rig/default_rig.h"
#include "isoskin/rig/import_sandbox.h"
#include "isoskin/rig/rig_import.h"
#include "isoskin/rig/rig_serial.h"

#if defined(__SANITIZE_ADDRESS__)
#define ISOSKIN_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define ISOSKIN_ASAN 1
#endif
#endif

namespace isoskin {
namespace {

using namespace import_protocol;

/// Called by operator new when an allocation fails (the address-space limit): leave at once,
/// whoever would have caught std::bad_alloc (Assimp turns it into a generic import error).
void outOfMemory() {
  _exit(kExitOutOfMemory);
}

bool writeAll(const char* data, size_t size) {
  while (size > 0) {
    const ssize_t n = write(kAnswerFd, data, size);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    data += n;
    size -= static_cast<size_t>(n);
  }
  return true;
}

void sendFrame(Frame kind, const std::string& payload) {
  const char k = kind;
  const uint64_t size = payload.size();
  if (!writeAll(&k, 1) || !writeAll(reinterpret_cast<const char*>(&size), sizeof size) ||
      !writeAll(payload.data(), payload.size()))
    _exit(kExitNoAnswer);
}

/// Bytes of address space mapped now (the program and its libraries).
[[maybe_unused]] uint64_t mappedBytes() {
  unsigned long pages = 0;
  if (FILE* f = std::fopen("/proc/self/statm", "r")) {
    if (std::fscanf(f, "%lu", &pages) != 1) pages = 0;
    std::fclose(f);
  }
  return static_cast<uint64_t>(pages) * static_cast<uint64_t>(sysconf(_SC_PAGESIZE));
}

void applyLimits(uint64_t memoryBytes, double cpuSeconds) {
  const rlimit noCore{0, 0};
  setrlimit(RLIMIT_CORE, &noCore);  // an abort must not spend seconds writing a core file
  const rlim_t cpu = static_cast<rlim_t>(std::ceil(std::max(cpuSeconds, 1.0)));
  const rlimit cpuLimit{cpu, cpu + 2};  // SIGXCPU at the soft limit, SIGKILL 2 s later
  setrlimit(RLIMIT_CPU, &cpuLimit);
#ifndef ISOSKIN_ASAN
  // Sanitizer shadow memory is terabytes of address space; there the caller's resident-size
  // watch is the limit.
  const rlim_t as = static_cast<rlim_t>(mappedBytes() + memoryBytes);
  const rlimit asLimit{as, as};
  setrlimit(RLIMIT_AS, &asLimit);
#else
  (void)memoryBytes;
#endif
  std::set_new_handler(outOfMemory);
}

}  // namespace

int importWorkerMain(int argc, char** argv, const std::map<std::string, WorkerTask>& tasks) {
  // Die with the caller, whatever kills it.
  prctl(PR_SET_PDEATHSIG, SIGKILL);
  if (getppid() == 1) return kExitNoAnswer;
  if (argc < 4) {
    std::fprintf(stderr,
                 "usage: isoskin-import MEMORY_BYTES CPU_SECONDS MODEL [ANIM...]\n"
                 "       isoskin-import MEMORY_BYTES CPU_SECONDS TASK FILE [ARG...]\n"
                 "(started by isoskin to read a model file in a separate process; its answer "
                 "goes to file descriptor %d)\n",
                 kAnswerFd);
    return kExitUsage;
  }
  applyLimits(std::strtoull(argv[1], nullptr, 10), std::strtod(argv[2], nullptr));
  std::string reading = argv[3];
  try {
    if (const auto task = tasks.find(reading); task != tasks.end() && argc >= 5) {
      const std::vector<std::string> args(argv + 4, argv + argc);
      reading = args.front();
      sendFrame(kReading, reading);
      sendFrame(kAnswer, task->second(args));
      _exit(0);
    }
    ImportReport report;
    sendFrame(kReading, reading);
    Rig rig = reading == "default" ? makeArmRig() : importRig(reading, report);
    for (int a = 4; a < argc; ++a) {
      reading = argv[a];
      sendFrame(kReading, reading);
      for (AnimationClip& c : importClips(reading, rig, report))
        rig.clips.push_back(std::move(c));
    }
    sendFrame(kRig, encodeImport(rig, report));
  } catch (const InputError& e) {
    sendFrame(kError, e.source() + '\0' + e.problem());
  } catch (const std::bad_alloc&) {
    _exit(kExitOutOfMemory);
  } catch (const std::exception& e) {
    sendFrame(kError, reading + '\0' + "cannot read the file: " + libraryMessage(e.what()));
  }
  // The answer is out: leave without tearing down the scene and the rig (that is only time),
  // and without a leak check of what was never freed on purpose.
  _exit(0);
}

}  // namespace isoskin
