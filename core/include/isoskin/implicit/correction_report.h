#pragma once
// The per-vertex correction table of one frame and its summary (DESIGN.md "Diagnostics"; the
// seed report's Figure 3 printed the correction value per vertex): what `diagnose` writes as
// CSV or JSON and the GUI's diagnostics panel shows.

#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <nlohmann/json.hpp>

#include "isoskin/implicit/correction.h"
#include "isoskin/quality/quality_metrics.h"
#include "isoskin/rig/rig.h"

namespace isoskin {

/// One frame's corrections with what they are relative to. Vectors are per file vertex.
struct CorrectionFrame {
  std::vector<Correction> corrections;
  std::vector<glm::vec3> base;  ///< base-skinned positions (DQS or LBS), posed model frame
  std::vector<double> restIso;  ///< each vertex's rest iso value
};

/// Summary statistics over the vertices of one frame. Lengths in model units; `relative`
/// figures are divided by the rest bounding diagonal.
struct CorrectionSummary {
  size_t vertices = 0;
  size_t moved = 0;  ///< displacement above 1e-6 of the diagonal
  double maxMagnitude = 0.0, meanMagnitude = 0.0, medianMagnitude = 0.0, p95Magnitude = 0.0;
  double diagonal = 0.0;
  double maxResidual = 0.0, meanResidual = 0.0;  ///< |f - iso|
  double meanIterations = 0.0;
  int maxIterations = 0;
  std::array<size_t, kStopReasonCount> stops{};  ///< vertices per StopReason
  double meanConfidence = 0.0;                   ///< mean Correction::confidence
  size_t partlyTrusted = 0;                      ///< vertices with confidence below 1
  size_t guarded = 0;                            ///< vertices with Correction::guarded
  size_t unfolded = 0;                           ///< vertices with Correction::unfolded
  size_t repaired = 0;                           ///< vertices with Correction::repaired
  size_t pushed = 0;                             ///< vertices with Correction::pushed
  size_t despiked = 0;                           ///< vertices with Correction::despiked
};

/// `diagonal` > 0: the rig's rest bounding diagonal.
CorrectionSummary summariseCorrections(const std::vector<Correction>& corrections, double diagonal);

/// A readable block: counts by stop reason, magnitudes (absolute and % of the diagonal),
/// residuals and iterations, then the `top` most corrected vertices.
std::string correctionSummaryText(const Rig& rig, const CorrectionFrame& frame,
                                  const CorrectionSummary& summary, size_t top);

/// Where the correction adds or removes self-intersections: the new pairs (quality_metrics.h)
/// of the base skin and of the corrected one (base + displacement), and the pairs it adds
/// and the base's pairs it leaves, each grouped by the dominant bones of their two triangles,
/// largest groups first (at most `top`), with the stop reasons over the pairs' vertices and the
/// most corrected vertex, the one to look at with the per-vertex table.
std::string selfIntersectionText(const Rig& rig, const QualityRest& rest,
                                 const CorrectionFrame& frame, size_t top);

/// The table, one row per file vertex: vertex, welded, bone (dominant joint), rest_iso,
/// base_x/y/z, final_x/y/z, dx/dy/dz, magnitude, relative, iterations, stop, residual,
/// confidence. Written
/// through a temporary file; throws InputError naming the file when it cannot be written.
void writeCorrectionsCsv(const std::string& path, const Rig& rig, const CorrectionFrame& frame);

/// {"summary": {...}, "stops": {"converged": n, ...}, "vertices": [{...}, ...]} with the same
/// fields as the CSV; `context` (model, clip, frame, parameters) is merged in at the top.
nlohmann::json correctionsJson(const Rig& rig, const CorrectionFrame& frame,
                               const CorrectionSummary& summary, const nlohmann::json& context);

}  // namespace isoskin
