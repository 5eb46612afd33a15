// primitives.h — TriMesh → render-ready primitives: triangles grouped by material (first-use
// order), float32 vertices renumbered per primitive in first-use order, and optionally flat
// normals with vertices split so that a vertex is shared only by triangles of one normal.
// Shared by the glTF, Draco and PNG back ends.
#pragma once
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "bspcsg/mesh.h"

namespace bspcsg::backend {

using Float3 = std::array<float, 3>;

struct Primitive {
  uint32_t material = 0;           // index into the palette
  std::vector<Float3> positions;   // float32, as written
  std::vector<Float3> normals;     // empty unless flat normals were asked for
  std::vector<uint32_t> indices;   // 3 per triangle, into positions
  size_t TriangleCount() const { return indices.size() / 3; }
};

struct PrimitiveSet {
  std::vector<Primitive> primitives;
  std::vector<Color> palette;  // mesh.materials, or one default material when it is empty
};

// Fails (false, *error) on a malformed mesh: triangleMaterial of the wrong size, a material or
// vertex index out of range, or a coordinate that is not finite or does not fit a float.
bool BuildPrimitives(const TriMesh& mesh, bool flatNormals, PrimitiveSet* out, std::string* error);

// The checks of BuildPrimitives without building anything; *palette as BuildPrimitives gives it.
bool CheckMesh(const TriMesh& mesh, std::vector<Color>* palette, std::string* error);

// Unit normal of a triangle in double precision; (0,0,1) for a zero-area triangle.
Vec3 TriangleNormal(const Vec3& a, const Vec3& b, const Vec3& c);

// Per-component min and max of a point list (zeros when empty).
void Bounds(const std::vector<Float3>& points, Float3* min, Float3* max);

}  // namespace bspcsg::backend
