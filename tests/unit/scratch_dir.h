#pragma once
// A scratch folder for a test's files, under the system's temporary folder.

#include <filesystem>
#include <string>

namespace isoskin::test {

/// <tmp>/<name>, created when missing.
inline std::filesystem::path scratchDir(const std::string& name) {
  const std::filesystem::path d = std::filesystem::temp_directory_path() / name;
  std::filesystem::create_directories(d);
  return d;
}

}  // namespace isoskin::test
