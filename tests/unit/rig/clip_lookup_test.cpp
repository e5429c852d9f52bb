// Rig::findClip: by full name, by index, and by the action name of "Armature|Action" clips.
#include <gtest/gtest.h>

#include "isoskin/rig/rig.h"

namespace isoskin {
namespace {

Rig rigWithClips(const std::vector<std::string>& names) {
  Rig rig;
  for (const std::string& n : names) {
    AnimationClip c;
    c.name = n;
    rig.clips.push_back(c);
  }
  return rig;
}

TEST(ClipLookup, FullNameThenIndexThenActionName) {
  const Rig rig =
      rigWithClips({"HumanArmature|Man_Clapping", "HumanArmature|Man_Death", "3", "Run"});
  EXPECT_EQ(rig.findClip("HumanArmature|Man_Death"), 1);
  EXPECT_EQ(rig.findClip("Man_Death"), 1);
  EXPECT_EQ(rig.findClip("Man_Clapping"), 0);
  EXPECT_EQ(rig.findClip("Run"), 3);
  EXPECT_EQ(rig.findClip("1"), 1);
  // A clip literally named "3" wins over index 3.
  EXPECT_EQ(rig.findClip("3"), 2);
  // Neither a part of an action name nor the armature's name.
  EXPECT_EQ(rig.findClip("Man_"), -1);
  EXPECT_EQ(rig.findClip("HumanArmature"), -1);
  EXPECT_EQ(rig.findClip("man_death"), -1);
  EXPECT_EQ(rig.findClip("4"), -1);
  EXPECT_EQ(rig.findClip("99999999999999999999999"), -1);
  EXPECT_EQ(rig.findClip(""), -1);
}

TEST(ClipLookup, AnActionOfTwoArmaturesNeedsItsFullName) {
  const Rig rig = rigWithClips({"Rider|Walk", "Horse|Walk"});
  EXPECT_EQ(rig.findClip("Walk"), -1);
  EXPECT_EQ(rig.findClip("Horse|Walk"), 1);
}

TEST(ClipLookup, TheMessageListsTheClips) {
  EXPECT_EQ(rigWithClips({"bend", "twist"}).missingClip("run"),
            "no clip 'run' (clips: 'bend', 'twist')");
  EXPECT_EQ(rigWithClips({}).missingClip("run"), "no clip 'run' (it has no clips)");
  std::vector<std::string> many;
  for (int i = 0; i < 15; ++i)
    many.push_back("c" + std::to_string(i));
  const std::string m = rigWithClips(many).missingClip("x");
  EXPECT_NE(m.find("'c11' and 3 more)"), std::string::npos) << m;
  EXPECT_EQ(m.find("'c12'"), std::string::npos) << m;
}

}  // namespace
}  // namespace isoskin
