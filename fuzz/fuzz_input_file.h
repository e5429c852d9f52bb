#pragma once
// The loaders under fuzzing read files by name, as users give them: each input is written to
// one file per process (in /dev/shm when there is one, so no disk is touched per run).

#include <cstdint>
#include <cstdio>
#include <string>

#include <unistd.h>

namespace isoskin::fuzz {

/// Writes the input to "<shm or tmp>/isoskin-fuzz-<pid><suffix>" and returns its path.
inline std::string writeInput(const uint8_t* data, size_t size, const std::string& suffix) {
  static const std::string dir = access("/dev/shm", W_OK) == 0 ? "/dev/shm" : "/tmp";
  const std::string path = dir + "/isoskin-fuzz-" + std::to_string(getpid()) + suffix;
  if (FILE* f = std::fopen(path.c_str(), "wb")) {
    if (size > 0) std::fwrite(data, 1, size, f);
    std::fclose(f);
  }
  return path;
}

}  // namespace isoskin::fuzz
