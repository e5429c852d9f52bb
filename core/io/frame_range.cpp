#include "isoskin/io/frame_range.h"

#include <cmath>
#include <sstream>

#include "isoskin/base/error.h"

namespace isoskin {

std::vector<int> FrameRange::frames() const {
  std::vector<int> f;
  for (int i = first; i <= last; i += step)
    f.push_back(i);
  return f;
}

FrameRange parseFrameRange(const std::string& text, const std::string& option) {
  std::vector<long> parts;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ':')) {
    if (item.empty() || item.size() > 9 ||
        item.find_first_not_of("0123456789") != std::string::npos)
      throw InputError(option, "'" + text + "' is not a frame range A:B[:STEP] of whole numbers");
    parts.push_back(std::stol(item));
  }
  if (!text.empty() && text.back() == ':')
    throw InputError(option, "'" + text + "' is not a frame range A:B[:STEP] of whole numbers");
  if (parts.empty() || parts.size() > 3)
    throw InputError(option, "'" + text + "' is not a frame range A:B[:STEP]");
  FrameRange r;
  r.first = static_cast<int>(parts[0]);
  r.last = static_cast<int>(parts.size() > 1 ? parts[1] : parts[0]);
  r.step = static_cast<int>(parts.size() > 2 ? parts[2] : 1);
  if (r.last < r.first)
    throw InputError(option, "'" + text + "': the last frame is before the first");
  if (r.step < 1) throw InputError(option, "'" + text + "': the step must be at least 1");
  return r;
}

int parseFrame(const std::string& text, int last, const std::string& option) {
  if (text == "last") return last;
  if (text.empty() || text.size() > 9 || text.find_first_not_of("0123456789") != std::string::npos)
    throw InputError(option, "expected a frame number >= 0 or 'last', got '" + text + "'");
  return std::stoi(text);
}

FrameRange clipFrames(float seconds, double fps) {
  FrameRange r;
  r.last = static_cast<int>(std::lround(static_cast<double>(seconds) * fps));
  return r;
}

}  // namespace isoskin
