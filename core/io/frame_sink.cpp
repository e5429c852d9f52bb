#include "isoskin/io/frame_sink.h"

#include "isoskin/base/error.h"
#include "isoskin/io/obj_sequence_writer.h"
#include "isoskin/io/pc2_writer.h"

namespace isoskin {

std::unique_ptr<FrameSink> makeFrameSink(const std::string& path, const Rig& rig) {
  if (path.find("{frame}") != std::string::npos)
    return std::make_unique<ObjSequenceWriter>(path, rig);
  if (path.size() > 4 && path.compare(path.size() - 4, 4, ".pc2") == 0)
    return std::make_unique<Pc2Writer>(path);
  throw InputError(path, "unknown output kind: use a name ending in .pc2 or containing {frame}");
}

}  // namespace isoskin
