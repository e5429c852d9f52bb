#pragma once
// Write-then-rename output files: a reader never sees a half-written output, and a failed or
// interrupted export leaves nothing behind.

#include <memory>
#include <ostream>
#include <string>

namespace isoskin {

/// A binary output stream on a temporary file beside `path`. A failed write (a full disk, a
/// file-size limit, an I/O error) throws InputError naming `path` and the system's reason at
/// once, from inside whatever writer is streaming, so every writer stops at the first failure
/// without checking anything itself. commit() flushes and renames the file to `path`;
/// destruction without commit (an error, a Ctrl-C unwinding) removes the temporary file.
class AtomicFile {
 public:
  /// Throws InputError naming `path` when it names something other than a regular file (a
  /// device such as /dev/full, a folder: renaming onto it would replace it) or when the
  /// temporary file cannot be created (no folder, no permission, a read-only file system),
  /// with the system's reason.
  explicit AtomicFile(const std::string& path);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  std::ostream& stream() { return out_; }
  const std::string& path() const { return path_; }
  /// The temporary file, for writers that open files by name (write it before commit()).
  const std::string& tempPath() const { return temp_; }
  /// Flushes and closes the temporary file (throws InputError when that fails); the output
  /// stays temporary until commit(). For writers that finish many files before showing any.
  void finish();
  /// finish(), then renames the file into place; throws InputError naming the file when
  /// writing or renaming failed.
  void commit();

 private:
  class Buffer;
  std::string path_;
  std::string temp_;
  std::unique_ptr<Buffer> buffer_;
  std::ostream out_;
  bool committed_ = false;
};

}  // namespace isoskin
