// bspcsg/mesh.h — the mesh types that flow between stages.
// PolyMesh: polygon soup in model units (primitives, importers → kernel).
// TriMesh: closed triangle mesh (kernel → back ends), with per-triangle material.
#pragma once
#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace bspcsg {

using Vec3 = std::array<double, 3>;

struct Color {
  float r = 0.976f, g = 0.843f, b = 0.173f, a = 1.0f;  // OpenSCAD's default yellow
  bool operator==(const Color&) const = default;
};

// Faces list vertex indices counter-clockwise as seen from outside (outward normals).
struct PolyMesh {
  std::vector<Vec3> vertices;
  std::vector<std::vector<uint32_t>> faces;
};

struct TriMesh {
  std::vector<Vec3> vertices;
  std::vector<std::array<uint32_t, 3>> triangles;
  std::vector<uint32_t> triangleMaterial;  // per triangle index into materials; empty: all 0
  std::vector<Color> materials;            // empty: one default material
};

// Edge check of a mesh by vertex index: every undirected edge in exactly two triangles,
// used once in each direction.
struct EdgeReport {
  size_t edges = 0;
  size_t boundaryEdges = 0;     // used once
  size_t nonManifoldEdges = 0;  // used more than twice
  size_t misorientedEdges = 0;  // used twice in the same direction
  size_t degenerateTriangles = 0;  // repeated vertex index
  bool ClosedManifold() const {
    return boundaryEdges == 0 && nonManifoldEdges == 0 && misorientedEdges == 0 &&
           degenerateTriangles == 0;
  }
};

EdgeReport CheckEdges(const TriMesh& mesh);
double SignedVolume(const TriMesh& mesh);
// The same for polygon faces (fanned), about the first corner of the first face rather than the
// origin, so that a mesh far from the origin keeps its digits. 0 for no faces.
double SignedVolume(const PolyMesh& mesh);
// Fan-triangulates every face (no geometry checks).
TriMesh Triangulate(const PolyMesh& mesh);

}  // namespace bspcsg
