#include "isoskin/rig/animation.h"

#include <gtest/gtest.h>

namespace isoskin {
namespace {

Track<glm::vec3> vecTrack() {
  Track<glm::vec3> t;
  t.times = {0.0f, 1.0f, 3.0f};
  t.values = {{0, 0, 0}, {2, 0, 0}, {2, 4, 0}};
  return t;
}

TEST(Animation, KeyTimeReturnsTheKeyExactly) {
  const Track<glm::vec3> t = vecTrack();
  for (size_t k = 0; k < t.times.size(); ++k)
    EXPECT_EQ(sampleTrack(t, t.times[k], glm::vec3(9.0f)), t.values[k]) << "key " << k;
  Track<glm::quat> r;
  r.times = {0.0f, 0.5f};
  r.values = {glm::angleAxis(0.3f, glm::vec3(0, 1, 0)), glm::angleAxis(1.2f, glm::vec3(1, 0, 0))};
  EXPECT_FLOAT_EQ(glm::dot(sampleTrack(r, 0.5f, glm::quat()), r.values[1]), 1.0f);
  EXPECT_FLOAT_EQ(glm::dot(sampleTrack(r, 0.0f, glm::quat()), r.values[0]), 1.0f);
}

TEST(Animation, LerpsBetweenKeysAndClampsOutside) {
  const Track<glm::vec3> t = vecTrack();
  const glm::vec3 mid = sampleTrack(t, 2.0f, glm::vec3(0.0f));
  EXPECT_FLOAT_EQ(mid.x, 2.0f);
  EXPECT_FLOAT_EQ(mid.y, 2.0f);
  EXPECT_EQ(sampleTrack(t, -5.0f, glm::vec3(9.0f)), t.values.front());
  EXPECT_EQ(sampleTrack(t, 50.0f, glm::vec3(9.0f)), t.values.back());
  EXPECT_EQ(sampleTrack(Track<glm::vec3>{}, 1.0f, glm::vec3(9.0f)), glm::vec3(9.0f));
}

TEST(Animation, SlerpsAtConstantSpeedOnTheShortPath) {
  Track<glm::quat> r;
  r.times = {0.0f, 1.0f};
  // The second key is stored in the far hemisphere: the short path is still 90 degrees.
  r.values = {glm::quat(1, 0, 0, 0), -glm::angleAxis(glm::radians(90.0f), glm::vec3(0, 0, 1))};
  const glm::quat q = sampleTrack(r, 0.25f, glm::quat());
  const glm::vec3 x = q * glm::vec3(1, 0, 0);
  EXPECT_NEAR(glm::degrees(std::atan2(x.y, x.x)), 22.5f, 1e-3f);
}

}  // namespace
}  // namespace isoskin
