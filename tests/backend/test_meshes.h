// test_meshes.h — closed, outward-oriented meshes made in code for the backend tests.
#pragma once
#include "bspcsg/mesh.h"

namespace bspcsg::backend::testing {

// Axis-aligned cube [0,size]^3: 12 triangles; top and bottom (z faces) use material 1 (red,
// opaque), the four sides material 0 (blue, or translucent when sideAlpha < 1).
TriMesh TwoMaterialCube(double size = 10, float sideAlpha = 1.0f);
// Tetrahedron with one default material (materials empty).
TriMesh Tetra();
// A flat slab [0,1]^2 x [0,0.1] whose top and bottom are n x n vertex grids: 2n^2 vertices,
// 4(n-1)^2 + 8(n-1) triangles, one material. n = 190: 72200 vertices (uint32 indices).
TriMesh GridSlab(int n);
inline constexpr int kBigGrid = 190;

}  // namespace bspcsg::backend::testing
