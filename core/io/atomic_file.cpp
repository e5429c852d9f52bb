#include "isoskin/io/atomic_file.h"

#include <atomic>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <system_error>

#include <unistd.h>

#include "isoskin/base/error.h"

namespace isoskin {

namespace fs = std::filesystem;

AtomicFile::AtomicFile(const std::string& path) : path_(path) {
  static std::atomic<unsigned> counter{0};
  const fs::path p(path);
  temp_ = (p.parent_path() / ("." + p.filename().string() + ".tmp-" + std::to_string(getpid()) +
                              "-" + std::to_string(counter++)))
              .string();
  out_.open(temp_, std::ios::binary | std::ios::trunc);
  if (!out_)
    throw InputError(path, std::string("cannot create the output file (") + std::strerror(errno) +
                               "; does the folder exist and may it be written?)");
}

AtomicFile::~AtomicFile() {
  if (committed_) return;
  out_.close();
  std::error_code ec;
  fs::remove(temp_, ec);
}

void AtomicFile::commit() {
  out_.flush();
  const bool ok = static_cast<bool>(out_);
  out_.close();
  if (!ok || out_.fail()) throw InputError(path_, "writing the output failed (disk full?)");
  std::error_code ec;
  fs::rename(temp_, path_, ec);
  if (ec) throw InputError(path_, "cannot move the finished output into place: " + ec.message());
  committed_ = true;
}

}  // namespace isoskin
