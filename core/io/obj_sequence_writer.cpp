#include "isoskin/io/obj_sequence_writer.h"

#include <algorithm>
#include <cstdio>

#include "isoskin/base/error.h"
#include "isoskin/io/atomic_file.h"

namespace isoskin {

namespace {
constexpr const char* kToken = "{frame}";
}

std::string ObjSequenceWriter::fileName(const std::string& pattern, int frame, int width) {
  char digits[32];
  std::snprintf(digits, sizeof digits, "%0*d", width, frame);
  std::string name = pattern;
  for (size_t at = name.find(kToken); at != std::string::npos; at = name.find(kToken, at))
    name.replace(at, std::char_traits<char>::length(kToken), digits);
  return name;
}

void ObjSequenceWriter::begin(size_t vertexCount, const std::vector<int>& frames, double) {
  if (vertexCount != rig_.vertexCount()) throw InputError(pattern_, "wrong vertex count");
  if (frames.empty()) throw InputError(pattern_, "no frames to write");
  frames_ = frames;
  width_ = std::max(4, static_cast<int>(std::to_string(frames.back()).size()));
}

void ObjSequenceWriter::write(int frame, const std::vector<glm::vec3>& positions) {
  files_.push_back(std::make_unique<AtomicFile>(fileName(pattern_, frame, width_)));
  AtomicFile& file = *files_.back();
  std::ostream& out = file.stream();
  out << "# isoskin frame " << frame << " of " << (rig_.name.empty() ? "rig" : rig_.name) << "\n";
  char line[96];
  for (const glm::vec3& p : positions) {
    const int n = std::snprintf(line, sizeof line, "v %.7g %.7g %.7g\n", static_cast<double>(p.x),
                                static_cast<double>(p.y), static_cast<double>(p.z));
    out.write(line, n);
  }
  for (const SourceMesh& mesh : rig_.meshes) {
    out << "o " << mesh.name << "\n";
    for (uint32_t t = mesh.firstTriangle; t < mesh.firstTriangle + mesh.triangleCount; ++t) {
      const glm::uvec3& tri = rig_.triangles[t];
      const int n =
          std::snprintf(line, sizeof line, "f %u %u %u\n", tri.x + 1, tri.y + 1, tri.z + 1);
      out.write(line, n);
    }
  }
  file.finish();
}

void ObjSequenceWriter::commit() {
  if (files_.size() != frames_.size()) throw InputError(pattern_, "not every frame was written");
  for (const std::unique_ptr<AtomicFile>& f : files_)
    f->commit();
}

std::string ObjSequenceWriter::describe() const {
  if (frames_.empty()) return pattern_;
  if (frames_.size() == 1) return fileName(pattern_, frames_.front(), width_);
  return fileName(pattern_, frames_.front(), width_) + " .. " +
         fileName(pattern_, frames_.back(), width_) + " (" + std::to_string(frames_.size()) +
         " files)";
}

}  // namespace isoskin
