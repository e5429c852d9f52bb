#pragma once
// Write-then-rename output files.

#include <fstream>
#include <string>

namespace isoskin {

/// A binary output stream on a temporary file beside `path`. commit() flushes, checks and
/// renames it to `path`; destruction without commit removes the temporary file.
class AtomicFile {
 public:
  explicit AtomicFile(const std::string& path);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  std::ofstream& stream() { return out_; }
  const std::string& path() const { return path_; }
  /// The temporary file, for writers that open files by name (write it before commit()).
  const std::string& tempPath() const { return temp_; }
  /// Throws InputError naming the file when writing or renaming failed.
  void commit();

 private:
  std::string path_;
  std::string temp_;
  std::ofstream out_;
  bool committed_ = false;
};

}  // namespace isoskin
