#include "isoskin/implicit/correction_report.h"

#include <algorithm>
#include <cinttypes>
#include <cstdio>
#include <iterator>
#include <map>
#include <numeric>

#include "isoskin/base/error.h"
#include "isoskin/fields/bones.h"
#include "isoskin/io/atomic_file.h"

namespace isoskin {
namespace {

// The name of each file vertex's dominant joint ("" for none).
std::vector<std::string> dominantNames(const Rig& rig) {
  const std::vector<int> dominant = dominantJoints(rig);
  std::vector<std::string> names(rig.vertexCount());
  for (size_t v = 0; v < names.size(); ++v) {
    const int j = dominant[rig.welding.toWelded[v]];
    if (j >= 0) names[v] = rig.joints[static_cast<size_t>(j)].name;
  }
  return names;
}

void checkSizes(const Rig& rig, const CorrectionFrame& frame) {
  const size_t n = rig.vertexCount();
  if (frame.corrections.size() != n || frame.base.size() != n || frame.restIso.size() != n)
    throw InputError(rig.name, "the correction table does not match the mesh's vertex count");
}

// The pairs grouped by the dominant bones of their two triangles, largest groups first, as
// table rows: the bones, the count, the group's most corrected vertex and its stop reasons.
// `bones`: dominantNames(rig).
std::string pairGroupsText(const std::vector<std::string>& bones, const QualityRest& rest,
                           const CorrectionFrame& frame, const std::vector<TrianglePair>& pairs,
                           const char* what, size_t top) {
  struct Group {
    size_t pairs = 0;
    std::array<size_t, kStopReasonCount> stops{};
    size_t worst = 0;  // most corrected vertex of the group's pairs
  };
  std::map<std::pair<std::string, std::string>, Group> groups;
  for (const TrianglePair& p : pairs) {
    const glm::uvec3& a = rest.triangles[p.first];
    const glm::uvec3& b = rest.triangles[p.second];
    std::pair<std::string, std::string> key{bones[a.x], bones[b.x]};
    if (key.second < key.first) std::swap(key.first, key.second);
    const bool fresh = groups.find(key) == groups.end();
    Group& g = groups[key];
    ++g.pairs;
    for (const glm::uvec3& t : {a, b})
      for (int k = 0; k < 3; ++k) {
        const size_t v = t[k];
        ++g.stops[static_cast<size_t>(frame.corrections[v].stop)];
        if (fresh || frame.corrections[v].magnitude > frame.corrections[g.worst].magnitude)
          g.worst = v;
      }
  }
  std::vector<std::pair<std::pair<std::string, std::string>, Group>> order(groups.begin(),
                                                                           groups.end());
  std::stable_sort(order.begin(), order.end(),
                   [](const auto& x, const auto& y) { return x.second.pairs > y.second.pairs; });
  std::string out;
  if (order.empty() || top == 0) return out;
  char line[512];
  std::snprintf(line, sizeof line, "%-20s %-20s %6s %-8s %s\n", "bone", "bone", what, "worst v",
                "stops of their vertices");
  out += line;
  for (size_t i = 0; i < std::min(top, order.size()); ++i) {
    const Group& g = order[i].second;
    std::snprintf(line, sizeof line, "%-20.20s %-20.20s %6zu %-8zu", order[i].first.first.c_str(),
                  order[i].first.second.c_str(), g.pairs, g.worst);
    out += line;
    for (int r = 0; r < kStopReasonCount; ++r)
      if (g.stops[size_t(r)] > 0) {
        std::snprintf(line, sizeof line, " %s %zu", stopReasonName(StopReason(r)),
                      g.stops[size_t(r)]);
        out += line;
      }
    out += "\n";
  }
  return out;
}

}  // namespace

CorrectionSummary summariseCorrections(const std::vector<Correction>& corrections,
                                       double diagonal) {
  CorrectionSummary s;
  s.vertices = corrections.size();
  s.diagonal = diagonal;
  if (corrections.empty()) return s;
  std::vector<double> magnitudes;
  magnitudes.reserve(corrections.size());
  double iterations = 0.0;
  for (const Correction& c : corrections) {
    magnitudes.push_back(c.magnitude);
    s.moved += c.magnitude > 1e-6 * diagonal ? 1 : 0;
    s.maxMagnitude = std::max(s.maxMagnitude, double(c.magnitude));
    s.meanMagnitude += c.magnitude;
    s.maxResidual = std::max(s.maxResidual, double(c.residual));
    s.meanResidual += c.residual;
    iterations += c.iterations;
    s.maxIterations = std::max(s.maxIterations, int(c.iterations));
    ++s.stops[static_cast<size_t>(c.stop)];
    s.meanConfidence += c.confidence;
    s.partlyTrusted += c.confidence < 1.0f ? 1 : 0;
    s.guarded += c.guarded ? 1 : 0;
    s.unfolded += c.unfolded ? 1 : 0;
    s.repaired += c.repaired ? 1 : 0;
    s.pushed += c.pushed ? 1 : 0;
    s.despiked += c.despiked ? 1 : 0;
  }
  const double n = double(corrections.size());
  s.meanMagnitude /= n;
  s.meanResidual /= n;
  s.meanIterations = iterations / n;
  s.meanConfidence /= n;
  std::sort(magnitudes.begin(), magnitudes.end());
  s.medianMagnitude = magnitudes[magnitudes.size() / 2];
  s.p95Magnitude = magnitudes[std::min(magnitudes.size() - 1, size_t(0.95 * n))];
  return s;
}

std::string correctionSummaryText(const Rig& rig, const CorrectionFrame& frame,
                                  const CorrectionSummary& s, size_t top) {
  checkSizes(rig, frame);
  std::string out;
  char line[512];
  const double pct = s.diagonal > 0.0 ? 100.0 / s.diagonal : 0.0;
  std::snprintf(line, sizeof line, "%zu vertices, %zu moved; stop reasons:", s.vertices, s.moved);
  out += line;
  for (int r = 0; r < kStopReasonCount; ++r) {
    std::snprintf(line, sizeof line, " %s %zu", stopReasonName(StopReason(r)), s.stops[size_t(r)]);
    out += line;
  }
  std::snprintf(
      line, sizeof line,
      "\ncorrection magnitude: max %.4g (%.3f%% of the diagonal), mean %.4g, median %.4g, "
      "p95 %.4g\n",
      s.maxMagnitude, s.maxMagnitude * pct, s.meanMagnitude, s.medianMagnitude, s.p95Magnitude);
  out += line;
  std::snprintf(line, sizeof line,
                "final |f - iso|: max %.4g, mean %.4g; iterations: mean %.1f, max %d\n",
                s.maxResidual, s.meanResidual, s.meanIterations, s.maxIterations);
  out += line;
  std::snprintf(line, sizeof line,
                "confidence: mean %.3f, below 1 at %zu vertices; taken back where skin crossed "
                "skin: %zu vertices; smoothed out of a fold: %zu vertices; put back to their "
                "side of a crease: %zu vertices; pushed back through skin they crossed: %zu "
                "vertices; smoothed out of a spike: %zu vertices\n",
                s.meanConfidence, s.partlyTrusted, s.guarded, s.unfolded, s.repaired, s.pushed,
                s.despiked);
  out += line;
  if (top == 0) return out;
  std::vector<size_t> order(frame.corrections.size());
  std::iota(order.begin(), order.end(), size_t(0));
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) {
    return frame.corrections[a].magnitude > frame.corrections[b].magnitude;
  });
  order.resize(std::min(top, order.size()));
  const std::vector<std::string> bones = dominantNames(rig);
  std::snprintf(line, sizeof line, "%-8s %-20s %9s %11s %7s %5s %-14s %9s\n", "vertex", "bone",
                "rest iso", "correction", "% diag", "iter", "stop", "|f - iso|");
  out += line;
  for (size_t v : order) {
    const Correction& c = frame.corrections[v];
    std::snprintf(line, sizeof line, "%-8zu %-20.20s %9.4f %11.4g %7.3f %5d %-14s %9.2e\n", v,
                  bones[v].c_str(), frame.restIso[v], c.magnitude, c.magnitude * pct,
                  int(c.iterations), stopReasonName(c.stop), c.residual);
    out += line;
  }
  return out;
}

std::string selfIntersectionText(const Rig& rig, const QualityRest& rest,
                                 const CorrectionFrame& frame, size_t top) {
  checkSizes(rig, frame);
  std::vector<glm::vec3> corrected(frame.base.size());
  for (size_t v = 0; v < corrected.size(); ++v)
    corrected[v] = frame.base[v] + frame.corrections[v].displacement;
  const std::vector<TrianglePair> before = newIntersectingPairs(rest, frame.base);
  const std::vector<TrianglePair> after = newIntersectingPairs(rest, corrected);
  std::vector<TrianglePair> added, kept;
  std::set_difference(after.begin(), after.end(), before.begin(), before.end(),
                      std::back_inserter(added));
  std::set_intersection(before.begin(), before.end(), after.begin(), after.end(),
                        std::back_inserter(kept));
  char line[512];
  std::snprintf(line, sizeof line,
                "new self-intersecting pairs: base %zu, corrected %zu (the correction adds %zu, "
                "removes %zu, leaves %zu)\n",
                before.size(), after.size(), added.size(), before.size() - kept.size(),
                kept.size());
  const std::vector<std::string> bones = dominantNames(rig);
  return line + pairGroupsText(bones, rest, frame, added, "added", top) +
         pairGroupsText(bones, rest, frame, kept, "left", top);
}

void writeCorrectionsCsv(const std::string& path, const Rig& rig, const CorrectionFrame& frame) {
  checkSizes(rig, frame);
  const std::vector<std::string> bones = dominantNames(rig);
  const double diagonal = rig.boundingDiagonal();
  AtomicFile file(path);
  std::ostream& out = file.stream();
  out << "vertex,welded,bone,rest_iso,base_x,base_y,base_z,final_x,final_y,final_z,dx,dy,dz,"
         "magnitude,relative,iterations,stop,residual,confidence,guarded,unfolded,repaired,"
         "pushed,despiked\n";
  char row[512];
  for (size_t v = 0; v < frame.corrections.size(); ++v) {
    const Correction& c = frame.corrections[v];
    const glm::vec3 b = frame.base[v], f = b + c.displacement;
    std::snprintf(row, sizeof row,
                  "%zu,%u,%s,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%d,%s,%."
                  "9g,%.9g,%d,%d,%d,%d,%d\n",
                  v, rig.welding.toWelded[v], bones[v].c_str(), frame.restIso[v], b.x, b.y, b.z,
                  f.x, f.y, f.z, c.displacement.x, c.displacement.y, c.displacement.z, c.magnitude,
                  c.magnitude / diagonal, int(c.iterations), stopReasonName(c.stop), c.residual,
                  c.confidence, int(c.guarded), int(c.unfolded), int(c.repaired), int(c.pushed),
                  int(c.despiked));
    out << row;
  }
  file.commit();
}

nlohmann::json correctionsJson(const Rig& rig, const CorrectionFrame& frame,
                               const CorrectionSummary& s, const nlohmann::json& context) {
  checkSizes(rig, frame);
  nlohmann::json j = context.is_object() ? context : nlohmann::json::object();
  j["summary"] = {{"vertices", s.vertices},
                  {"moved", s.moved},
                  {"diagonal", s.diagonal},
                  {"max_magnitude", s.maxMagnitude},
                  {"mean_magnitude", s.meanMagnitude},
                  {"median_magnitude", s.medianMagnitude},
                  {"p95_magnitude", s.p95Magnitude},
                  {"max_residual", s.maxResidual},
                  {"mean_residual", s.meanResidual},
                  {"mean_iterations", s.meanIterations},
                  {"max_iterations", s.maxIterations},
                  {"mean_confidence", s.meanConfidence},
                  {"partly_trusted", s.partlyTrusted},
                  {"guarded", s.guarded},
                  {"unfolded", s.unfolded},
                  {"repaired", s.repaired},
                  {"pushed", s.pushed},
                  {"despiked", s.despiked}};
  nlohmann::json stops = nlohmann::json::object();
  for (int r = 0; r < kStopReasonCount; ++r)
    stops[stopReasonName(StopReason(r))] = s.stops[size_t(r)];
  j["stops"] = stops;
  const std::vector<std::string> bones = dominantNames(rig);
  nlohmann::json rows = nlohmann::json::array();
  for (size_t v = 0; v < frame.corrections.size(); ++v) {
    const Correction& c = frame.corrections[v];
    const glm::vec3 b = frame.base[v], f = b + c.displacement;
    rows.push_back({{"vertex", v},
                    {"welded", rig.welding.toWelded[v]},
                    {"bone", bones[v]},
                    {"rest_iso", frame.restIso[v]},
                    {"base", {b.x, b.y, b.z}},
                    {"final", {f.x, f.y, f.z}},
                    {"displacement", {c.displacement.x, c.displacement.y, c.displacement.z}},
                    {"magnitude", c.magnitude},
                    {"iterations", c.iterations},
                    {"stop", stopReasonName(c.stop)},
                    {"residual", c.residual},
                    {"confidence", c.confidence},
                    {"guarded", c.guarded},
                    {"unfolded", c.unfolded},
                    {"repaired", c.repaired},
                    {"pushed", c.pushed},
                    {"despiked", c.despiked}});
  }
  j["vertices"] = std::move(rows);
  return j;
}

}  // namespace isoskin
