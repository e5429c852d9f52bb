#pragma once
// The implicit deformer's per-vertex state during a frame (private to core/implicit/).

#include <cstdint>

#include <glm/glm.hpp>

#include "isoskin/implicit/correction.h"
#include "isoskin/implicit/implicit_deformer.h"

namespace isoskin {

/// One welded vertex during a frame.
struct ImplicitDeformer::State {
  double f = 0.0;            // global field at the current position (when `cached`)
  glm::dvec3 grad{0.0};      // its gradient, posed
  glm::dvec3 prevGrad{0.0};  // gradient at the previous march step
  bool hasPrev = false;
  bool cached = false;
  bool active = true;  // marching has not stopped for good this frame
  StopReason stop = StopReason::Converged;
  uint16_t iterations = 0;
  int16_t contactBone = -1;  // with stop == Contact: the other bone
};

/// Stop reasons that end a vertex's march for the frame (the relaxation moves it no more).
inline bool sticky(StopReason s) {
  return s == StopReason::Contact || s == StopReason::FlatGradient ||
         s == StopReason::MaxIterations;
}

}  // namespace isoskin
