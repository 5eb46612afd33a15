#include <gtest/gtest.h>

#include "bspcsg/mesh.h"

using namespace bspcsg;

static TriMesh UnitTetra() {
  TriMesh m;
  m.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  m.triangles = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  return m;
}

TEST(MeshCheck, TetraIsClosedWithVolumeOneSixth) {
  TriMesh m = UnitTetra();
  EXPECT_TRUE(CheckEdges(m).ClosedManifold());
  EXPECT_DOUBLE_EQ(SignedVolume(m), 1.0 / 6.0);
}

TEST(MeshCheck, MissingFaceIsOpen) {
  TriMesh m = UnitTetra();
  m.triangles.pop_back();
  EdgeReport r = CheckEdges(m);
  EXPECT_EQ(r.boundaryEdges, 3u);
  EXPECT_FALSE(r.ClosedManifold());
}

TEST(MeshCheck, FlippedFaceIsMisoriented) {
  TriMesh m = UnitTetra();
  std::swap(m.triangles[3][1], m.triangles[3][2]);
  EXPECT_EQ(CheckEdges(m).misorientedEdges, 3u);
}
