#pragma once
// A scratch folder for a test's files, under the system's temporary folder.

#include <filesystem>
#include <string>

#include <unistd.h>

namespace isoskin::test {

/// <tmp>/<name>-<process id>, created when missing: CTest runs each test case in a process of
/// its own, several at a time, and cases of one suite must not share their files.
inline std::filesystem::path scratchDir(const std::string& name) {
  const std::filesystem::path d =
      std::filesystem::temp_directory_path() / (name + "-" + std::to_string(::getpid()));
  std::filesystem::create_directories(d);
  return d;
}

}  // namespace isoskin::test
