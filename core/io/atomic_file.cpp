#include "isoskin/io/atomic_file.h"

#include <atomic>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <streambuf>
#include <system_error>
#include <vector>

#include <fcntl.h>
#include <unistd.h>

#include "isoskin/base/error.h"

namespace isoskin {

namespace fs = std::filesystem;

namespace {

std::string reason(int err) {
  return err != 0 ? ": " + std::string(std::strerror(err)) : std::string();
}

}  // namespace

/// An output buffer on a file descriptor that throws InputError(path, reason) when a write
/// fails. std::ostream rethrows a buffer's own exception when badbit is in its exception
/// mask, so the message reaches the caller as it is.
class AtomicFile::Buffer : public std::streambuf {
 public:
  Buffer(int fd, std::string path) : fd_(fd), path_(std::move(path)), data_(1 << 16) {
    setp(data_.data(), data_.data() + data_.size());
  }
  ~Buffer() override { closeFd(); }

  /// Writes what is buffered and closes the file; throws on failure.
  void finish() {
    if (fd_ < 0) return;
    flushBuffer();
    const int fd = fd_;
    fd_ = -1;
    std::vector<char>().swap(data_);  // finished files may wait long for their commit
    setp(nullptr, nullptr);
    if (close(fd) != 0) fail(errno);
  }
  void closeFd() {
    if (fd_ >= 0) close(fd_);
    fd_ = -1;
  }

 protected:
  int_type overflow(int_type ch) override {
    flushBuffer();
    if (!traits_type::eq_int_type(ch, traits_type::eof())) {
      *pptr() = traits_type::to_char_type(ch);
      pbump(1);
    }
    return traits_type::not_eof(ch);
  }
  int sync() override {
    flushBuffer();
    return 0;
  }

 private:
  [[noreturn]] void fail(int err) const {
    throw InputError(path_, "cannot write the output" + reason(err));
  }
  void flushBuffer() {
    if (fd_ < 0) fail(EBADF);
    const char* p = pbase();
    size_t left = static_cast<size_t>(pptr() - pbase());
    while (left > 0) {
      const ssize_t n = write(fd_, p, left);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) fail(n < 0 ? errno : ENOSPC);
      p += n;
      left -= static_cast<size_t>(n);
    }
    setp(data_.data(), data_.data() + data_.size());
  }

  int fd_;
  std::string path_;
  std::vector<char> data_;
};

AtomicFile::AtomicFile(const std::string& path) : path_(path), out_(nullptr) {
  static std::atomic<unsigned> counter{0};
  const fs::path p(path);
  std::error_code ec;
  const fs::file_status st = fs::status(p, ec);
  if (!ec && fs::exists(st) && !fs::is_regular_file(st))
    throw InputError(path, "exists and is not a regular file; it is left as it is");
  temp_ = (p.parent_path() / ("." + p.filename().string() + ".tmp-" + std::to_string(getpid()) +
                              "-" + std::to_string(counter++)))
              .string();
  const int fd = open(temp_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
  if (fd < 0) throw InputError(path, "cannot create the output file" + reason(errno));
  buffer_ = std::make_unique<Buffer>(fd, path);
  out_.rdbuf(buffer_.get());
  out_.exceptions(std::ios::badbit);
}

AtomicFile::~AtomicFile() {
  if (committed_) return;
  out_.exceptions(std::ios::goodbit);
  buffer_->closeFd();
  std::error_code ec;
  fs::remove(temp_, ec);
}

void AtomicFile::finish() {
  buffer_->finish();
}

void AtomicFile::commit() {
  finish();
  std::error_code ec;
  fs::rename(temp_, path_, ec);
  if (ec) throw InputError(path_, "cannot move the finished output into place: " + ec.message());
  committed_ = true;
}

}  // namespace isoskin
