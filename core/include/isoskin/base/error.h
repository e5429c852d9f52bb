#pragma once
// Errors raised by isoskin's core. Every message names the file (or the parameter) and the
// problem, so that the CLI and the GUI can show it as it is.

#include <stdexcept>
#include <string>

namespace isoskin {

/// Input that cannot be used: a missing, empty, truncated or malformed file, a model without
/// mesh or skin, NaN data, an invalid parameter. what() is "SOURCE: problem".
class InputError : public std::runtime_error {
 public:
  InputError(const std::string& source, const std::string& problem)
      : std::runtime_error(source.empty() ? problem : source + ": " + problem),
        source_(source),
        problem_(problem) {}
  const std::string& source() const { return source_; }
  const std::string& problem() const { return problem_; }

 private:
  std::string source_;
  std::string problem_;
};

/// A third-party library's message (e.what()) cut to `limit` characters, non-printable bytes as
/// '?': a corrupt file can make a library quote gigabytes of its bytes back (OpenVDB names a grid
/// type of whatever length the file declares), and a message is for reading.
inline std::string libraryMessage(const char* what, size_t limit = 240) {
  std::string out;
  for (const char* c = what; *c != '\0' && out.size() < limit; ++c)
    out += (*c >= ' ' && *c <= '~') ? *c : '?';
  if (what[out.size()] != '\0') out += "...";
  return out;
}

/// The user asked to stop a long operation (Progress::wasInterrupted returned true).
class Cancelled : public std::runtime_error {
 public:
  Cancelled() : std::runtime_error("cancelled") {}
};

}  // namespace isoskin
