#pragma once
// The per-vertex record of the implicit-skinning correction (DESIGN.md "Correction (per
// frame)"): what the march, relaxation and smoothing did to one vertex in one frame.

#include <cstdint>

#include <glm/glm.hpp>

namespace isoskin {

/// Why a vertex's march stopped. The order is fixed: the diagnostics tables, the stop-reason
/// colours of the ui scene and the JSON output index by it.
enum class StopReason : uint8_t {
  Converged,      ///< |f - iso| < epsilon (including vertices that started on their iso value)
  Contact,        ///< the gradient turned past the contact angle: another bone's surface
  MaxIterations,  ///< the iteration limit was reached
  WorseStep,      ///< a step increased |f - iso|; the vertex stays where it was before it
  FlatGradient,   ///< |grad f| below the threshold (outside every field or on a plateau)
  LowConfidence,  ///< the fields do not explain the skin here at rest: the fields leave it be
};
constexpr int kStopReasonCount = 6;

/// "converged", "contact", "max_iterations", "worse_step", "flat_gradient", "low_confidence".
inline const char* stopReasonName(StopReason reason) {
  switch (reason) {
    case StopReason::Converged:
      return "converged";
    case StopReason::Contact:
      return "contact";
    case StopReason::MaxIterations:
      return "max_iterations";
    case StopReason::WorseStep:
      return "worse_step";
    case StopReason::FlatGradient:
      return "flat_gradient";
    case StopReason::LowConfidence:
      return "low_confidence";
  }
  return "unknown";
}

/// One vertex in one frame. Model frame, posed, model units.
struct Correction {
  glm::vec3 displacement{0.0f};  ///< final position - base-skinned position (DQS or LBS)
  float magnitude = 0.0f;        ///< |displacement|
  uint16_t iterations = 0;       ///< march steps taken over all rounds
  StopReason stop = StopReason::Converged;
  float residual = 0.0f;  ///< |f(final) - iso| (dimensionless field units)
  /// How far the fields are trusted at the vertex (skin_binding.h): the share of the
  /// correction kept, in [0, 1].
  float confidence = 1.0f;
  /// With stop == Contact: the other bone of the contact (BakedFields::bones index), the one
  /// whose surface the vertex stays outside of; -1 otherwise.
  int16_t contactBone = -1;
  /// The intersection guard (intersection_guard.h) took back part or all of the correction
  /// here: with it, the skin crossed skin that the base skinning kept apart.
  bool guarded = false;
  /// The fold relaxation (fold_relaxation.h) smoothed the skin here out of a fold where it
  /// crossed itself.
  bool unfolded = false;
  /// The side repair (side_repair.h) put it back to its own side of a crease, where it lay
  /// inside the other limb and its skin crossed skin.
  bool repaired = false;
  /// The crossing push (crossing_push.h) moved it back through the plane of a triangle it
  /// crossed, to the side it was on at rest.
  bool pushed = false;
  /// The spike smoothing (spike_smoothing.h) gave it its neighbours' mean correction: its own
  /// had stretched or squeezed its edges far past the base skinning's.
  bool despiked = false;
};

}  // namespace isoskin
