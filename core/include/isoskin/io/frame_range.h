#pragma once
// Frame ranges "A:B[:STEP]" (inclusive), and the frames of a clip at a frame rate.

#include <string>
#include <vector>

namespace isoskin {

struct FrameRange {
  int first = 0;
  int last = 0;  // inclusive
  int step = 1;
  std::vector<int> frames() const;
};

/// Parses "A:B" or "A:B:STEP" with 0 <= A <= B and STEP >= 1; a single "N" is N:N.
/// Throws InputError naming `option` on anything else.
FrameRange parseFrameRange(const std::string& text, const std::string& option = "--frames");

/// One frame: "N" (a whole number >= 0) or "last", which gives `last` (a clip's last frame).
/// Throws InputError naming `option` on anything else.
int parseFrame(const std::string& text, int last, const std::string& option = "--frame");

/// All frames of a clip of `seconds` at `fps`: 0 .. round(seconds * fps).
FrameRange clipFrames(float seconds, double fps);

}  // namespace isoskin
