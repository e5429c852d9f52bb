#include "isoskin/rig/rig_info.h"

#include <algorithm>
#include <cstdio>
#include <map>
#include <memory>
#include <sstream>

#include <nlohmann/json.hpp>

#include "isoskin/rig/rest_mesh.h"

namespace isoskin {

nlohmann::json rigInfoJson(const Rig& rig, const ImportReport& report) {
  using nlohmann::json;
  const SparseWeights& w = rig.weights;
  std::vector<size_t> carried(rig.joints.size(), 0);
  std::map<size_t, size_t> histogram;
  size_t maxInfluences = 0, overFour = 0;
  for (size_t v = 0; v < rig.vertexCount(); ++v) {
    const size_t n = w.influenceCount(v);
    ++histogram[n];
    maxInfluences = std::max(maxInfluences, n);
    overFour += n > 4 ? 1 : 0;
    for (uint32_t k = w.offsets[v]; k < w.offsets[v + 1]; ++k)
      ++carried[w.joints[k]];
  }
  json j;
  j["name"] = rig.name;
  j["source"] = rig.sourcePath;
  j["vertices"] = rig.vertexCount();
  j["welded_vertices"] = rig.welding.weldedCount;
  j["triangles"] = rig.triangles.size();
  j["bounding_diagonal"] = rig.boundingDiagonal();
  const std::shared_ptr<const RestMesh> mesh = restMeshOf(rig);
  const MeshTopology& t = mesh->topology;
  j["topology"] = {{"open_edges", t.boundaryEdges},
                   {"non_manifold_edges", t.nonManifoldEdges},
                   {"non_manifold_vertices", t.nonManifoldVertices},
                   {"collapsed_triangles", t.collapsedTriangles},
                   {"split_vertices", t.splitVertices},
                   {"pieces", t.components},
                   {"closed_pieces", t.closedComponents}};
  j["meshes"] = json::array();
  for (const SourceMesh& m : rig.meshes)
    j["meshes"].push_back({{"name", m.name},
                           {"first_vertex", m.firstVertex},
                           {"vertices", m.vertexCount},
                           {"triangles", m.triangleCount}});
  j["joints"] = json::array();
  for (size_t i = 0; i < rig.joints.size(); ++i) {
    const Joint& jt = rig.joints[i];
    j["joints"].push_back({{"index", i},
                           {"name", jt.name},
                           {"parent", jt.parent},
                           {"parent_name", jt.parent >= 0 ? rig.joints[jt.parent].name : ""},
                           {"weighted_vertices", carried[i]}});
  }
  j["clips"] = json::array();
  for (const AnimationClip& c : rig.clips)
    j["clips"].push_back(
        {{"name", c.name}, {"duration_s", c.duration}, {"channels", c.channels.size()}});
  json hist = json::object();
  for (const auto& [count, vertices] : histogram)
    hist[std::to_string(count)] = vertices;
  j["influences"] = {
      {"max", maxInfluences},
      {"mean", rig.vertexCount() ? double(w.joints.size()) / rig.vertexCount() : 0.0},
      {"vertices_by_count", hist},
      {"over_four", overFour},
      {"renormalised_vertices", report.renormalisedVertices},
      {"lowest_weight_sum", report.lowestWeightSum}};
  j["warnings"] = report.warnings;
  return j;
}

namespace {

void printTree(std::ostringstream& out, const Rig& rig, const std::vector<size_t>& carried,
               int joint, int depth) {
  out << "  " << std::string(static_cast<size_t>(2 * depth), ' ') << rig.joints[joint].name;
  if (carried[joint] == 0) out << "  (no vertices)";
  out << "\n";
  for (size_t c = 0; c < rig.joints.size(); ++c)
    if (rig.joints[c].parent == joint) printTree(out, rig, carried, static_cast<int>(c), depth + 1);
}

}  // namespace

std::string rigInfoText(const Rig& rig, const ImportReport& report) {
  const nlohmann::json j = rigInfoJson(rig, report);
  std::ostringstream out;
  out << (rig.sourcePath.empty() ? rig.name : rig.sourcePath) << "\n";
  out << "  vertices   " << rig.vertexCount() << " (" << rig.welding.weldedCount
      << " after welding seams)\n";
  out << "  triangles  " << rig.triangles.size() << "\n";
  out << "  meshes     " << rig.meshes.size() << "\n";
  out << "  joints     " << rig.joints.size() << "\n";
  const nlohmann::json& t = j["topology"];
  out << "  topology   " << t["pieces"].get<size_t>() << " piece(s), "
      << t["closed_pieces"].get<size_t>() << " closed; " << t["open_edges"].get<size_t>()
      << " open edges, " << t["non_manifold_edges"].get<size_t>() << " non-manifold edges, "
      << t["non_manifold_vertices"].get<size_t>() << " non-manifold vertices\n";
  char buf[128];
  std::snprintf(buf, sizeof buf, "  size       %.4g (bounding-box diagonal)\n",
                static_cast<double>(rig.boundingDiagonal()));
  out << buf;
  out << "  influences max " << j["influences"]["max"].get<size_t>() << ", mean "
      << j["influences"]["mean"].get<double>() << ", by count:";
  for (const auto& [count, vertices] : j["influences"]["vertices_by_count"].items())
    out << " " << count << ":" << vertices.get<size_t>();
  out << "\n\nhierarchy\n";
  std::vector<size_t> carried;
  for (const auto& jt : j["joints"])
    carried.push_back(jt["weighted_vertices"].get<size_t>());
  for (size_t r = 0; r < rig.joints.size(); ++r)
    if (rig.joints[r].parent < 0) printTree(out, rig, carried, static_cast<int>(r), 0);
  out << "\nclips\n";
  if (rig.clips.empty()) out << "  (none)\n";
  for (size_t c = 0; c < rig.clips.size(); ++c) {
    std::snprintf(buf, sizeof buf, "  %2zu  %-32s %8.3f s  %zu channels\n", c,
                  rig.clips[c].name.c_str(), static_cast<double>(rig.clips[c].duration),
                  rig.clips[c].channels.size());
    out << buf;
  }
  if (!report.warnings.empty()) {
    out << "\nwarnings\n";
    for (const std::string& w : report.warnings)
      out << "  " << w << "\n";
  }
  return out.str();
}

}  // namespace isoskin
