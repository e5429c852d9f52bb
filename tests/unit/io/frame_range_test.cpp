#include "isoskin/io/frame_range.h"

#include <gtest/gtest.h>

#include "isoskin/base/error.h"

namespace isoskin {
namespace {

TEST(FrameRange, ParsesRangesAndSteps) {
  EXPECT_EQ(parseFrameRange("0:4").frames(), (std::vector<int>{0, 1, 2, 3, 4}));
  EXPECT_EQ(parseFrameRange("2:9:3").frames(), (std::vector<int>{2, 5, 8}));
  EXPECT_EQ(parseFrameRange("7").frames(), (std::vector<int>{7}));
  EXPECT_EQ(clipFrames(2.0f, 30.0).frames().size(), 61u);
}

TEST(FrameRange, RejectsBadTextNamingTheOption) {
  for (const char* bad : {"", "a:b", "5:2", "1:2:0", "1:2:3:4", "-1:3", "1:", ":3", "1::2"}) {
    try {
      parseFrameRange(bad);
      ADD_FAILURE() << "accepted '" << bad << "'";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("--frames"), std::string::npos) << e.what();
    }
  }
}

TEST(FrameRange, ParsesOneFrameOrLast) {
  EXPECT_EQ(parseFrame("0", 60), 0);
  EXPECT_EQ(parseFrame("17", 60), 17);
  EXPECT_EQ(parseFrame("last", 60), 60);
  for (const char* bad : {"", "-1", "x", "1.5", "3 ", "LAST", "99999999999"}) {
    try {
      parseFrame(bad, 60, "--frame");
      ADD_FAILURE() << "accepted '" << bad << "'";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("--frame: expected a frame number >= 0 or 'last'"),
                std::string::npos)
          << e.what();
    }
  }
}

}  // namespace
}  // namespace isoskin
