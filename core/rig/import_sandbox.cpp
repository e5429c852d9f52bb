#include "isoskin/rig/import_sandbox.h"

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <stdexcept>

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include "import_protocol.h"
#include "isoskin/base/error.h"
#include "isoskin/rig/rig_serial.h"

extern char** environ;

namespace isoskin {
namespace {

namespace fs = std::filesystem;
using namespace import_protocol;

constexpr int kPollMs = 20;
constexpr size_t kDiagnosticsKept = 4096;

std::string mib(uint64_t bytes) {
  return std::to_string((bytes + (1u << 19)) >> 20) + " MiB";
}

/// A pipe whose ends close on exec; the child gets its own copies through posix_spawn.
struct Pipe {
  int read = -1, write = -1;
  Pipe() {
    int fds[2];
    if (pipe2(fds, O_CLOEXEC) != 0)
      throw std::runtime_error(std::string("cannot make a pipe: ") + std::strerror(errno));
    read = fds[0];
    write = fds[1];
    fcntl(read, F_SETFL, O_NONBLOCK);
  }
  ~Pipe() {
    closeRead();
    closeWrite();
  }
  void closeRead() {
    if (read >= 0) close(read);
    read = -1;
  }
  void closeWrite() {
    if (write >= 0) close(write);
    write = -1;
  }
};

/// The worker process: killed and reaped on every way out, exceptions included.
class Worker {
 public:
  Worker(const std::string& program, const std::vector<std::string>& args, Pipe& answer,
         Pipe& diagnostics) {
    posix_spawn_file_actions_t fa;
    posix_spawn_file_actions_init(&fa);
    posix_spawn_file_actions_addopen(&fa, 0, "/dev/null", O_RDONLY, 0);
    posix_spawn_file_actions_adddup2(&fa, diagnostics.write, 1);
    posix_spawn_file_actions_adddup2(&fa, diagnostics.write, 2);
    posix_spawn_file_actions_adddup2(&fa, answer.write, kAnswerFd);
    posix_spawn_file_actions_addclosefrom_np(&fa, kAnswerFd + 1);
    posix_spawnattr_t attr;
    posix_spawnattr_init(&attr);
    // Its own process group, so a Ctrl-C reaches only the caller, which decides; default
    // handlers and no blocked signal, whatever the caller's threads had.
    sigset_t none, defaults;
    sigemptyset(&none);
    sigfillset(&defaults);
    posix_spawnattr_setsigmask(&attr, &none);
    posix_spawnattr_setsigdefault(&attr, &defaults);
    posix_spawnattr_setpgroup(&attr, 0);
    posix_spawnattr_setflags(
        &attr, POSIX_SPAWN_SETPGROUP | POSIX_SPAWN_SETSIGMASK | POSIX_SPAWN_SETSIGDEF);
    std::vector<char*> argv;
    argv.push_back(const_cast<char*>(program.c_str()));
    for (const std::string& a : args)
      argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    const int rc = posix_spawn(&pid_, program.c_str(), &fa, &attr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&fa);
    posix_spawnattr_destroy(&attr);
    if (rc != 0)
      throw std::runtime_error("cannot start the import worker " + program + ": " +
                               std::strerror(rc));
    answer.closeWrite();
    diagnostics.closeWrite();
  }
  ~Worker() {
    if (pid_ > 0) {
      kill(pid_, SIGKILL);
      reap();
    }
  }
  Worker(const Worker&) = delete;
  Worker& operator=(const Worker&) = delete;

  void killNow() { kill(pid_, SIGKILL); }
  /// Resident bytes now (0 once it has exited).
  uint64_t residentBytes() const {
    char path[64];
    std::snprintf(path, sizeof path, "/proc/%d/statm", static_cast<int>(pid_));
    unsigned long size = 0, resident = 0;
    if (FILE* f = std::fopen(path, "r")) {
      if (std::fscanf(f, "%lu %lu", &size, &resident) != 2) resident = 0;
      std::fclose(f);
    }
    return static_cast<uint64_t>(resident) * static_cast<uint64_t>(sysconf(_SC_PAGESIZE));
  }
  /// Waits for the exit; returns the wait status.
  int reap() {
    int status = 0;
    while (waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
    }
    pid_ = -1;
    return status;
  }

 private:
  pid_t pid_ = -1;
};

/// Appends what is readable on `fd`; false at end of file.
bool drain(int fd, std::string& into, size_t keepLast) {
  char buf[65536];
  for (;;) {
    const ssize_t n = read(fd, buf, sizeof buf);
    if (n > 0) {
      into.append(buf, static_cast<size_t>(n));
      if (keepLast > 0 && into.size() > keepLast) into.erase(0, into.size() - keepLast);
      continue;
    }
    if (n == 0) return false;
    return errno == EAGAIN || errno == EINTR;
  }
}

/// The last non-empty line of what the worker printed (Assimp's assertion message).
std::string lastLine(const std::string& text) {
  size_t end = text.find_last_not_of("\r\n \t");
  if (end == std::string::npos) return {};
  const size_t start = text.rfind('\n', end);
  return text.substr(start == std::string::npos ? 0 : start + 1,
                     end + 1 - (start == std::string::npos ? 0 : start + 1));
}

struct Answer {
  std::string reading;  // the last file the worker started to read
  char last = 0;        // kind of the last complete frame
  std::string payload;  // its payload
};

Answer parseFrames(const std::string& bytes) {
  Answer a;
  size_t at = 0;
  while (bytes.size() - at >= 1 + sizeof(uint64_t)) {
    uint64_t size;
    std::memcpy(&size, bytes.data() + at + 1, sizeof size);
    if (size > bytes.size() - at - 1 - sizeof size) break;  // cut off by a death
    const char kind = bytes[at];
    std::string payload = bytes.substr(at + 1 + sizeof size, size);
    if (kind == kReading) a.reading = payload;
    a.last = kind;
    a.payload = std::move(payload);
    at += 1 + sizeof size + size;
  }
  return a;
}

std::string signalName(int sig) {
  const char* d = strsignal(sig);
  return "signal " + std::to_string(sig) + (d != nullptr ? std::string(", ") + d : "");
}

enum class Stop { kNone, kMemory, kWall };

}  // namespace

uint64_t ImportLimits::defaultMemoryBytes() {
  const uint64_t fourGiB = 4ull << 30;
  const long pages = sysconf(_SC_PHYS_PAGES);
  const long page = sysconf(_SC_PAGESIZE);
  if (pages <= 0 || page <= 0) return fourGiB;
  return std::min(fourGiB, static_cast<uint64_t>(pages) * static_cast<uint64_t>(page) / 2);
}

void ImportLimits::setSeconds(double cpu) {
  cpuSeconds = cpu;
  wallSeconds = 1.5 * cpu;
}

std::string importWorkerPath() {
  if (const char* env = std::getenv("ISOSKIN_IMPORT_WORKER"); env != nullptr && *env != '\0')
    return env;
  std::error_code ec;
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  std::vector<fs::path> candidates;
  if (!ec) {
    candidates.push_back(self.parent_path() / "isoskin-import");
    candidates.push_back(self.parent_path() / ".." / "libexec" / "isoskin" / "isoskin-import");
  }
#ifdef ISOSKIN_IMPORT_WORKER_BUILD_PATH
  candidates.emplace_back(ISOSKIN_IMPORT_WORKER_BUILD_PATH);
#endif
  for (const fs::path& c : candidates)
    if (fs::is_regular_file(c, ec) && access(c.c_str(), X_OK) == 0) return c.string();
  return {};
}

namespace {

std::string runWorker(const std::vector<std::string>& inputs, const std::string& file, char want,
                      const std::string& reader, const ImportLimits& limits, Progress& progress) {
  const std::string program = importWorkerPath();
  if (program.empty())
    throw std::runtime_error(
        "cannot find the import worker isoskin-import (beside the program, in "
        "../libexec/isoskin/, or named by ISOSKIN_IMPORT_WORKER)");

  std::vector<std::string> args{std::to_string(limits.memoryBytes),
                                std::to_string(limits.cpuSeconds)};
  args.insert(args.end(), inputs.begin(), inputs.end());
  Pipe answerPipe, diagnosticsPipe;
  Worker worker(program, args, answerPipe, diagnosticsPipe);

  const auto started = std::chrono::steady_clock::now();
  std::string answer, diagnostics;
  Stop stop = Stop::kNone;
  bool answerOpen = true, diagnosticsOpen = true;
  while (answerOpen || diagnosticsOpen) {
    pollfd fds[2] = {{answerPipe.read, POLLIN, 0}, {diagnosticsPipe.read, POLLIN, 0}};
    poll(fds, 2, kPollMs);
    if (answerOpen) answerOpen = drain(answerPipe.read, answer, 0);
    if (diagnosticsOpen)
      diagnosticsOpen = drain(diagnosticsPipe.read, diagnostics, kDiagnosticsKept);
    if (progress.wasInterrupted(-1)) throw Cancelled();  // ~Worker kills it
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    if (seconds > limits.wallSeconds) stop = Stop::kWall;
    if (worker.residentBytes() > limits.memoryBytes || answer.size() > limits.memoryBytes)
      stop = Stop::kMemory;
    if (stop != Stop::kNone) {
      worker.killNow();
      break;
    }
  }
  const int status = worker.reap();

  Answer a = parseFrames(answer);
  const std::string reading = a.reading.empty() ? file : a.reading;
  const std::string memoryLimit = "reading it needs more memory than the import limit of " +
                                  mib(limits.memoryBytes) +
                                  " (the file is corrupt or far too large)";
  if (stop == Stop::kMemory) throw InputError(reading, memoryLimit);
  if (stop == Stop::kWall)
    throw InputError(reading, "reading it takes longer than the import limit of " +
                                  std::to_string(static_cast<long>(limits.wallSeconds)) +
                                  " s (the file is corrupt or far too large)");
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0 && a.last == want) return std::move(a.payload);
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0 && a.last == kError) {
    const size_t split = a.payload.find('\0');
    if (split != std::string::npos)
      throw InputError(a.payload.substr(0, split), a.payload.substr(split + 1));
  }
  if (WIFEXITED(status) && WEXITSTATUS(status) == kExitOutOfMemory)
    throw InputError(reading, memoryLimit);
  if (WIFSIGNALED(status) && WTERMSIG(status) == SIGXCPU)
    throw InputError(reading, "reading it takes more CPU time than the import limit of " +
                                  std::to_string(static_cast<long>(limits.cpuSeconds)) +
                                  " s (the file is corrupt or far too large)");
  const std::string said = lastLine(diagnostics);
  const std::string detail = said.empty() ? "" : ": " + said;
  if (WIFSIGNALED(status) && WTERMSIG(status) == SIGABRT)
    throw InputError(reading, reader + " gave up on the file and aborted" + detail +
                                  " (the file is corrupt or uses what it cannot read)");
  if (WIFSIGNALED(status))
    throw InputError(reading, reader + " crashed on the file (" + signalName(WTERMSIG(status)) +
                                  ")" + detail + " (the file is corrupt)");
  throw InputError(reading, "the import worker failed (exit " +
                                std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1) + ")" +
                                detail);
}

}  // namespace

Rig loadRigIsolated(const std::string& model, const std::vector<std::string>& animFiles,
                    ImportReport& report, const ImportLimits& limits, Progress& progress) {
  if (model == "default" && animFiles.empty()) return loadRig(model, animFiles, report);
  std::vector<std::string> inputs{model};
  inputs.insert(inputs.end(), animFiles.begin(), animFiles.end());
  const std::string payload =
      runWorker(inputs, model, kRig, "the importer (Assimp)", limits, progress);
  Rig rig;
  ImportReport got;
  decodeImport(payload, model, rig, got);
  std::vector<std::string> warnings = std::move(report.warnings);
  warnings.insert(warnings.end(), got.warnings.begin(), got.warnings.end());
  report = std::move(got);
  report.warnings = std::move(warnings);
  return rig;
}

std::string runIsolated(const std::vector<std::string>& task, const std::string& file,
                        const std::string& reader, const ImportLimits& limits, Progress& progress) {
  return runWorker(task, file, kAnswer, reader, limits, progress);
}

}  // namespace isoskin
