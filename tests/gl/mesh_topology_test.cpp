// boundsSolid: closed, outward-wound meshes (where back-face culling is exact) and the ways
// a mesh can fail to be one.

#include <gtest/gtest.h>

#include <utility>

#include "gl/mesh_topology.h"
#include "illum/primitives.h"

using namespace illum;

namespace {

// A regular tetrahedron's corners, faces counter-clockwise seen from outside.
Mesh tetrahedron(glm::vec3 centre = glm::vec3(0.0f), float s = 1.0f) {
  Mesh m;
  m.positions = {centre + s * glm::vec3(1, 1, 1), centre + s * glm::vec3(1, -1, -1),
                 centre + s * glm::vec3(-1, 1, -1), centre + s * glm::vec3(-1, -1, 1)};
  m.triangles = {{0, 3, 1}, {0, 1, 2}, {0, 2, 3}, {1, 3, 2}};
  return m;
}

Mesh flipped(Mesh m) {
  for (glm::uvec3& t : m.triangles) std::swap(t.y, t.z);
  return m;
}

Mesh merged(const Mesh& a, const Mesh& b) {
  Mesh m = a;
  const unsigned base = static_cast<unsigned>(m.positions.size());
  m.positions.insert(m.positions.end(), b.positions.begin(), b.positions.end());
  for (glm::uvec3 t : b.triangles) m.triangles.push_back(t + glm::uvec3(base));
  return m;
}

}  // namespace

TEST(MeshTopology, GeneratedSolidsBoundSolids) {
  // Their grids duplicate the seam's vertices, collapse rows at the poles and the discs'
  // centres, and split the cube into six grids: all paired by position.
  EXPECT_TRUE(boundsSolid(makeSphere(1.0f, 16)));
  EXPECT_TRUE(boundsSolid(makeSphere(2.5f, 64)));
  EXPECT_TRUE(boundsSolid(makeTorus(1.5f, 0.6f, 48)));
  EXPECT_TRUE(boundsSolid(makeTorus(2.2f, 0.9f, 1000)));  // the benchmark's million triangles
  EXPECT_TRUE(boundsSolid(makeCube(2.0f, 1)));
  EXPECT_TRUE(boundsSolid(makeCube(2.0f, 5)));
  EXPECT_TRUE(boundsSolid(makeCylinder(1.0f, 2.0f, 24)));
  EXPECT_TRUE(boundsSolid(makeCone(1.0f, 2.0f, 24)));
  EXPECT_TRUE(boundsSolid(tetrahedron()));
}

TEST(MeshTopology, OpenMeshesDoNot) {
  EXPECT_FALSE(boundsSolid(makePlane(2.0f, 4)));
  Mesh tube = makeCylinder(1.0f, 2.0f, 24);
  tube.triangles.resize(2 * 24 * 6);  // the side alone: its 24 x 6 grid, no discs
  EXPECT_FALSE(boundsSolid(tube));
  Mesh open = tetrahedron();
  open.triangles.pop_back();
  EXPECT_FALSE(boundsSolid(open));
  EXPECT_FALSE(boundsSolid(Mesh()));
}

TEST(MeshTopology, WindingMustBeConsistentAndOutward) {
  EXPECT_FALSE(boundsSolid(flipped(makeSphere(1.0f, 16))));  // wound inward
  EXPECT_FALSE(boundsSolid(flipped(tetrahedron())));
  Mesh oneFlipped = makeTorus(1.5f, 0.6f, 24);
  std::swap(oneFlipped.triangles[100].y, oneFlipped.triangles[100].z);
  EXPECT_FALSE(boundsSolid(oneFlipped));
  Mesh seamFlipped = makeSphere(1.0f, 16);  // a triangle on the seam: paired by position
  std::swap(seamFlipped.triangles[2 * (16 + 15)].y, seamFlipped.triangles[2 * (16 + 15)].z);
  EXPECT_FALSE(boundsSolid(seamFlipped));
}

TEST(MeshTopology, EveryPartIsChecked) {
  // Two separate solids; one of them inverted: the total volume is positive, yet the small
  // one shows its inside from outside.
  EXPECT_TRUE(boundsSolid(merged(tetrahedron(), tetrahedron(glm::vec3(5, 0, 0), 0.5f))));
  EXPECT_FALSE(boundsSolid(merged(tetrahedron(), flipped(tetrahedron(glm::vec3(5, 0, 0), 0.5f)))));
}

TEST(MeshTopology, FlatOrNonManifoldMeshesDoNot) {
  Mesh twoSided;  // a triangle and its back: closed, but no volume
  twoSided.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  twoSided.triangles = {{0, 1, 2}, {0, 2, 1}};
  EXPECT_FALSE(boundsSolid(twoSided));
  Mesh fin = tetrahedron();  // a third triangle on the edge 0-1
  fin.positions.push_back({3, 3, 3});
  fin.triangles.push_back({0, 1, 4});
  EXPECT_FALSE(boundsSolid(fin));
  Mesh bad = tetrahedron();
  bad.triangles.push_back({0, 1, 9});  // index out of range
  EXPECT_FALSE(boundsSolid(bad));
}

TEST(MeshTopology, BoundsAreTheExtremesOfThePositions) {
  glm::vec3 lo, hi;
  tetrahedron(glm::vec3(1, 2, 3), 0.5f).bounds(lo, hi);
  EXPECT_EQ(lo, glm::vec3(0.5f, 1.5f, 2.5f));
  EXPECT_EQ(hi, glm::vec3(1.5f, 2.5f, 3.5f));
  Mesh().bounds(lo, hi);
  EXPECT_EQ(lo, glm::vec3(0.0f));
  EXPECT_EQ(hi, glm::vec3(0.0f));
}
