#include "isoskin/rig/rest_mesh.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>

#include <gtest/gtest.h>

#include "isoskin/rig/default_rig.h"
#include "isoskin/rig/rig_import.h"
#include "isoskin/rig/weld.h"
#include "test_models.h"

namespace isoskin {
namespace {

/// A rig with only geometry, every position its own welded vertex.
Rig meshRig(const std::vector<glm::vec3>& positions, const std::vector<glm::uvec3>& triangles) {
  Rig rig;
  rig.restPositions = positions;
  rig.triangles = triangles;
  rig.welding = weldByPosition(rig.restPositions, 0.0f);
  return rig;
}

std::vector<uint32_t> row(const VertexRows& rows, size_t v) {
  return std::vector<uint32_t>(rows.ids.begin() + rows.offsets[v],
                               rows.ids.begin() + rows.offsets[v + 1]);
}

/// Per welded edge (x < y): how many triangles use it and the sum of their directions (+1 for
/// x -> y), counted here from the welded triangles, independently of the half-edge mesh.
std::map<std::pair<uint32_t, uint32_t>, std::pair<int, int>> edgeUses(const RestMesh& mesh) {
  std::map<std::pair<uint32_t, uint32_t>, std::pair<int, int>> uses;
  for (const glm::uvec3& t : mesh.triangles) {
    if (t.x == t.y || t.y == t.z || t.z == t.x) continue;
    for (int c = 0; c < 3; ++c) {
      const uint32_t a = t[c], b = t[(c + 1) % 3];
      auto& u = uses[{std::min(a, b), std::max(a, b)}];
      ++u.first;
      u.second += a < b ? 1 : -1;
    }
  }
  return uses;
}

/// The unit octahedron, wound counter-clockwise seen from outside: +x, -x, +y, -y, +z, -z.
std::vector<glm::vec3> octahedronPositions() {
  return {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
}
std::vector<glm::uvec3> octahedronTriangles() {
  return {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4}, {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}};
}

TEST(RestMesh, TheArmIsAClosedManifoldBuiltOnceAtCreation) {
  const Rig arm = makeArmRig();
  ASSERT_NE(arm.mesh, nullptr);
  const std::shared_ptr<const RestMesh> mesh = restMeshOf(arm);
  EXPECT_EQ(mesh, arm.mesh);  // the rig's own, not a new one
  EXPECT_EQ(mesh->positions.size(), arm.welding.weldedCount);
  for (size_t v = 0; v < mesh->fan.size(); ++v)
    ASSERT_EQ(mesh->fan[v], VertexFan::Closed) << v;
  EXPECT_EQ(mesh->fans.size(40 * 32), 6u);   // a side vertex
  EXPECT_EQ(mesh->fans.size(81 * 32), 32u);  // a cap centre
  EXPECT_EQ(mesh->edges.size(), 3 * arm.triangles.size() / 2);
  const MeshTopology& t = mesh->topology;
  EXPECT_EQ(t.boundaryEdges + t.nonManifoldEdges + t.nonManifoldVertices + t.collapsedTriangles +
                t.splitTriangles + t.splitVertices,
            0u);
  EXPECT_EQ(t.components, 1u);
  EXPECT_EQ(t.closedComponents, 1u);
  EXPECT_TRUE(topologyWarnings(t).empty());
  // Outward unit normals: on the side, radial.
  const glm::vec3 n = mesh->normals[40 * 32];
  EXPECT_NEAR(glm::length(n), 1.0f, 1e-6f);
  EXPECT_GT(glm::dot(n, glm::normalize(glm::vec3(mesh->positions[40 * 32].x,
                                                 mesh->positions[40 * 32].y, 0.0f))),
            0.99f);
}

TEST(RestMesh, AnEditedRigGetsANewMesh) {
  Rig arm = makeArmRig();
  const std::shared_ptr<const RestMesh> before = restMeshOf(arm);
  std::swap(arm.triangles[0].y, arm.triangles[0].z);  // one triangle wound the wrong way
  const std::shared_ptr<const RestMesh> after = restMeshOf(arm);
  EXPECT_NE(after, before);
  EXPECT_EQ(before->topology.closedComponents, 1u);
  EXPECT_EQ(after->topology.closedComponents, 0u);
  EXPECT_EQ(after->topology.nonManifoldEdges, 3u);  // its three edges are used twice one way
  arm.restPositions[5].x += 1.0f;                   // a moved vertex
  EXPECT_NE(restMeshOf(arm)->positions[5], before->positions[5]);
}

TEST(RestMesh, ClosedFanStartsInTheFirstTriangleAndTurnsCounterClockwise) {
  // A hexagon around vertex 0 in the plane z = 0, seen from +z; its triangles listed from the
  // fourth on: the ring starts at the corner after 0 in the file's first triangle (0, 4, 5).
  std::vector<glm::vec3> p{{0, 0, 0}};
  for (int i = 0; i < 6; ++i) {
    const float a = 3.14159265f * static_cast<float>(i) / 3.0f;
    p.emplace_back(std::cos(a), std::sin(a), 0.0f);
  }
  std::vector<glm::uvec3> t;
  for (uint32_t k = 0; k < 6; ++k) {
    const uint32_t i = (k + 3) % 6;
    t.emplace_back(0, 1 + i, 1 + (i + 1) % 6);
  }
  // Close the fan's outside with a cone apex below, so vertex 0 is not on the boundary.
  p.emplace_back(0.0f, 0.0f, -1.0f);
  for (uint32_t i = 0; i < 6; ++i)
    t.emplace_back(7, 1 + (i + 1) % 6, 1 + i);
  const RestMesh mesh = buildRestMesh(meshRig(p, t));
  ASSERT_EQ(mesh.fan[0], VertexFan::Closed);
  EXPECT_EQ(row(mesh.fans, 0), (std::vector<uint32_t>{4, 5, 6, 1, 2, 3}));
  EXPECT_EQ(row(mesh.neighbours, 0), (std::vector<uint32_t>{1, 2, 3, 4, 5, 6}));
  EXPECT_EQ(mesh.fan[7], VertexFan::Closed);
  EXPECT_EQ(mesh.topology.closedComponents, 1u);
  EXPECT_NEAR(mesh.normals[0].z, 1.0f, 1e-6f);
}

TEST(RestMesh, ThreeTrianglesOnOneEdgeAreKeptAndReported) {
  // Edge 0-1 with three triangles (a fin): OpenMesh refuses the third as given.
  const std::vector<glm::vec3> p{{0, 0, 0}, {1, 0, 0}, {0.5f, 1, 0}, {0.5f, -1, 0}, {0.5f, 0, 1}};
  const std::vector<glm::uvec3> t{{0, 1, 2}, {1, 0, 3}, {0, 1, 4}};
  testing::internal::CaptureStderr();
  const RestMesh mesh = buildRestMesh(meshRig(p, t));
  EXPECT_EQ(testing::internal::GetCapturedStderr(), "");  // add_face never got to complain
  const MeshTopology& top = mesh.topology;
  EXPECT_EQ(top.nonManifoldEdges, 1u);
  EXPECT_EQ(top.boundaryEdges, 6u);
  EXPECT_EQ(top.splitTriangles, 1u);
  EXPECT_EQ(top.splitVertices, 1u);
  EXPECT_EQ(top.components, 1u);
  EXPECT_EQ(top.closedComponents, 0u);
  // Nothing is lost: every triangle's edges are in the one-rings, on welded ids.
  EXPECT_EQ(row(mesh.neighbours, 0), (std::vector<uint32_t>{1, 2, 3, 4}));
  EXPECT_EQ(row(mesh.neighbours, 1), (std::vector<uint32_t>{0, 2, 3, 4}));
  EXPECT_EQ(row(mesh.neighbours, 4), (std::vector<uint32_t>{0, 1}));
  EXPECT_EQ(mesh.edges.size(), 7u);
  EXPECT_EQ(mesh.fan[0], VertexFan::NonManifold);
  EXPECT_EQ(mesh.fan[1], VertexFan::NonManifold);
  for (uint32_t v : {2u, 3u, 4u})
    EXPECT_EQ(mesh.fan[v], VertexFan::Open) << v;
  EXPECT_EQ(top.nonManifoldVertices, 2u);
  // The apex of the third triangle has its normal.
  EXPECT_NEAR(mesh.normals[4].y, -1.0f, 1e-6f);
  const std::vector<std::string> warnings = topologyWarnings(top);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("1 edge(s) have three or more triangles"), std::string::npos);
  EXPECT_NE(warnings[0].find("2 vertex(es) are not one fan"), std::string::npos);
}

TEST(RestMesh, ABowTieVertexIsNonManifold) {
  // Two triangles that share only vertex 0: OpenMesh takes both, with two gaps at 0.
  const std::vector<glm::vec3> p{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {-1, 0, 0}, {-1, -1, 0}};
  const RestMesh mesh = buildRestMesh(meshRig(p, {{0, 1, 2}, {0, 3, 4}}));
  EXPECT_EQ(mesh.fan[0], VertexFan::NonManifold);
  EXPECT_EQ(mesh.fans.size(0), 0u);
  EXPECT_EQ(row(mesh.neighbours, 0), (std::vector<uint32_t>{1, 2, 3, 4}));
  EXPECT_EQ(mesh.topology.nonManifoldVertices, 1u);
  EXPECT_EQ(mesh.topology.nonManifoldEdges, 0u);
  EXPECT_EQ(mesh.topology.splitVertices, 0u);
  EXPECT_EQ(mesh.topology.components, 1u);  // joined through the shared vertex
  EXPECT_EQ(topologyWarnings(mesh.topology).size(), 1u);
}

TEST(RestMesh, ClosedSurfacesPinchedAtOneVertexStayClosed) {
  // Two octahedra touching at a vertex (+x of the first is -x of the second). The second one's
  // triangles at the pinch go in on one split copy, so it stays a whole closed sheet; every
  // edge has two triangles wound opposite ways: one closed piece (with the volume of both).
  std::vector<glm::vec3> p = octahedronPositions();
  std::vector<glm::uvec3> t = octahedronTriangles();
  const std::vector<uint32_t> second{6, 0, 7, 8, 9, 10};  // vertex 0 is the second's -x
  for (const glm::vec3& q : octahedronPositions())
    if (q.x > -0.5f) p.push_back(q + glm::vec3(2, 0, 0));
  for (const glm::uvec3& tri : octahedronTriangles())
    t.emplace_back(second[tri.x], second[tri.y], second[tri.z]);
  ASSERT_EQ(p.size(), 11u);
  const RestMesh mesh = buildRestMesh(meshRig(p, t));
  EXPECT_EQ(mesh.fan[0], VertexFan::NonManifold);
  EXPECT_EQ(mesh.topology.splitVertices, 1u);
  EXPECT_EQ(mesh.topology.nonManifoldEdges, 0u);
  EXPECT_EQ(mesh.topology.components, 1u);
  EXPECT_EQ(mesh.topology.closedComponents, 1u);
  for (uint32_t v = 1; v < 11; ++v)
    EXPECT_EQ(mesh.fan[v], VertexFan::Closed) << v;
}

TEST(RestMesh, AFinOnAClosedSurfaceLeavesTheOtherFansClosed) {
  // The octahedron with a fin on edge 0 -> 2, listed first: the octahedron's triangle
  // (0, 2, 4) then goes in on a copy of vertex 0. Vertex 4's half-edge fan has a gap between
  // vertex 0 and that copy; in the welded mesh its fan is closed, and its ring starts at the
  // corner after 4 in its first triangle (0, 2, 4).
  std::vector<glm::vec3> p = octahedronPositions();
  p.emplace_back(1, 1, -1);  // vertex 6, the fin's tip
  std::vector<glm::uvec3> t{{0, 2, 6}};
  for (const glm::uvec3& tri : octahedronTriangles())
    t.push_back(tri);
  const RestMesh mesh = buildRestMesh(meshRig(p, t));
  EXPECT_EQ(mesh.topology.splitTriangles, 1u);
  EXPECT_EQ(mesh.topology.nonManifoldEdges, 1u);  // 0-2: three triangles
  EXPECT_EQ(mesh.topology.boundaryEdges, 2u);     // the fin's other two
  ASSERT_EQ(mesh.fan[4], VertexFan::Closed);
  EXPECT_EQ(row(mesh.fans, 4), (std::vector<uint32_t>{0, 2, 1, 3}));
  for (uint32_t v : {1u, 3u, 5u})
    EXPECT_EQ(mesh.fan[v], VertexFan::Closed) << v;
  EXPECT_EQ(mesh.fan[0], VertexFan::NonManifold);
  EXPECT_EQ(mesh.fan[2], VertexFan::NonManifold);
  EXPECT_EQ(mesh.fan[6], VertexFan::Open);
  EXPECT_EQ(mesh.topology.closedComponents, 0u);
}

TEST(RestMesh, CollapsedTrianglesStayOutButLinkTheirCorners) {
  // The octahedron and a sliver whose corners 6 and 7 weld together, hanging off vertex 4.
  std::vector<glm::vec3> p = octahedronPositions();
  p.emplace_back(0, 0, 3);
  p.emplace_back(0, 0, 3);
  std::vector<glm::uvec3> t = octahedronTriangles();
  t.emplace_back(4, 6, 7);
  Rig rig = meshRig(p, t);
  std::vector<std::string> warnings;
  weldAndBuildMesh(rig, warnings);
  ASSERT_EQ(rig.welding.weldedCount, 7u);
  ASSERT_NE(rig.mesh, nullptr);
  const RestMesh& mesh = *rig.mesh;
  EXPECT_EQ(mesh.topology.collapsedTriangles, 1u);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("1 triangle(s) collapse"), std::string::npos);
  EXPECT_EQ(row(mesh.neighbours, 6), (std::vector<uint32_t>{4}));
  EXPECT_EQ(mesh.fan[6], VertexFan::Isolated);  // in no triangle with area
  EXPECT_EQ(mesh.fan[4], VertexFan::Closed);
  EXPECT_EQ(mesh.topology.components, 1u);
  EXPECT_EQ(mesh.topology.closedComponents, 0u);  // a collapsed triangle is no clean surface
}

TEST(RestMesh, BadIndicesAreRefusedNotACrash) {
  Rig rig = meshRig({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {{0, 1, 3}});
  EXPECT_THROW(buildRestMesh(rig), std::invalid_argument);
  std::vector<std::string> warnings;
  weldAndBuildMesh(rig, warnings);
  EXPECT_EQ(rig.mesh, nullptr);  // validateRig names the problem
}

class SharedModelMesh : public testing::TestWithParam<const char*> {};

TEST_P(SharedModelMesh, CountsMatchAnIndependentEdgeCount) {
  ISOSKIN_REQUIRE_MODELS();
  ImportReport report;
  testing::internal::CaptureStderr();
  const Rig rig = importRig(test::modelPath(GetParam()), report);
  EXPECT_EQ(testing::internal::GetCapturedStderr(), "");
  ASSERT_NE(rig.mesh, nullptr);
  const RestMesh& mesh = *rig.mesh;
  size_t boundary = 0, nonManifold = 0;
  for (const auto& [edge, use] : edgeUses(mesh)) {
    boundary += use.first == 1 ? 1 : 0;
    nonManifold += use.first > 2 || (use.first == 2 && use.second != 0) ? 1 : 0;
    // Every triangle edge is in both one-rings.
    const std::vector<uint32_t> a = row(mesh.neighbours, edge.first);
    ASSERT_TRUE(std::binary_search(a.begin(), a.end(), edge.second));
  }
  EXPECT_EQ(mesh.edges.size(), edgeUses(mesh).size());
  EXPECT_EQ(mesh.topology.boundaryEdges, boundary);
  EXPECT_EQ(mesh.topology.nonManifoldEdges, nonManifold);
  size_t collapsed = 0;
  for (const glm::uvec3& t : mesh.triangles)
    collapsed += t.x == t.y || t.y == t.z || t.z == t.x ? 1 : 0;
  EXPECT_EQ(mesh.topology.collapsedTriangles, collapsed);
  // The importer says so when the mesh is not manifold.
  const bool warned =
      std::any_of(report.warnings.begin(), report.warnings.end(),
                  [](const std::string& w) { return w.find("not manifold") != std::string::npos; });
  EXPECT_EQ(warned, nonManifold > 0 || mesh.topology.nonManifoldVertices > 0);
  const MeshTopology& t = mesh.topology;
  std::printf(
      "%s: %zu open edges, %zu non-manifold edges, %zu non-manifold vertices, %zu "
      "collapsed, %zu split triangles on %zu copies, %zu pieces (%zu closed)\n",
      GetParam(), t.boundaryEdges, t.nonManifoldEdges, t.nonManifoldVertices, t.collapsedTriangles,
      t.splitTriangles, t.splitVertices, t.components, t.closedComponents);
}

// mannequiny has open edges and non-manifold ones; the robot also has collapsed triangles.
INSTANTIATE_TEST_SUITE_P(Models, SharedModelMesh,
                         testing::Values("mannequiny/mannequiny.glb", "quaternius_robot/robot.glb",
                                         "fox/Fox.glb", "cesium_man/cesium_man.gltf"));

}  // namespace
}  // namespace isoskin
