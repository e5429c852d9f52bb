#pragma once
// What the importer harness's Assimp assertion hook throws (assimp_assert_hook.cpp).

#include <stdexcept>

namespace isoskin::fuzz {

struct AssimpAssertion : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace isoskin::fuzz
