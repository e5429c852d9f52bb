#pragma once
// Access to the shared rigged models (../shared/data/models, CMake ISOSKIN_MODELS_DIR).
// Tests that need them skip with a message naming the folder when it is absent.

#include <filesystem>
#include <string>

#include <gtest/gtest.h>

namespace isoskin::test {

inline std::string modelsDir() {
  return ISOSKIN_MODELS_DIR;
}

inline std::string modelPath(const std::string& relative) {
  return (std::filesystem::path(modelsDir()) / relative).string();
}

inline bool haveModels() {
  return std::filesystem::is_directory(modelsDir());
}

}  // namespace isoskin::test

#define ISOSKIN_REQUIRE_MODELS()                                                      \
  do {                                                                                \
    if (!::isoskin::test::haveModels())                                               \
      GTEST_SKIP() << "shared models folder absent: " << ::isoskin::test::modelsDir() \
                   << " (set ISOSKIN_MODELS_DIR)";                                    \
  } while (0)
