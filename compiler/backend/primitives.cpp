// primitives.cpp — material grouping, per-primitive renumbering and flat-normal vertex split.
#include "primitives.h"

#include <cmath>
#include <cstring>
#include <limits>
#include <map>
#include <unordered_map>

namespace bspcsg::backend {
namespace {

// Key of an output vertex: source vertex index plus the bit pattern of its float normal.
// Triangles of one face plane round to the same float normal (and share vertices); any other
// triangle gets its own copy, so every written normal is exactly its triangle's normal.
struct VertexKey {
  uint32_t vertex;
  uint32_t normalBits[3];
  bool operator==(const VertexKey& o) const {
    return vertex == o.vertex && std::memcmp(normalBits, o.normalBits, sizeof normalBits) == 0;
  }
};

struct VertexKeyHash {
  size_t operator()(const VertexKey& k) const {
    uint64_t h = k.vertex * 0x9E3779B97F4A7C15ull;
    for (uint32_t bits : k.normalBits) h = (h ^ bits) * 0x100000001B3ull;
    return static_cast<size_t>(h ^ (h >> 29));
  }
};

uint32_t FloatBits(float f) {
  uint32_t bits;
  std::memcpy(&bits, &f, sizeof bits);
  return bits;
}

bool ToFloat3(const Vec3& v, Float3* out) {
  constexpr double kFloatMax = std::numeric_limits<float>::max();
  for (int i = 0; i < 3; ++i) {
    if (!std::isfinite(v[i]) || std::fabs(v[i]) > kFloatMax) return false;
    (*out)[i] = static_cast<float>(v[i]);
  }
  return true;
}

}  // namespace

Vec3 TriangleNormal(const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 u{b[0] - a[0], b[1] - a[1], b[2] - a[2]};
  const Vec3 v{c[0] - a[0], c[1] - a[1], c[2] - a[2]};
  const Vec3 n{u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
  const double length = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
  if (!(length > 0) || !std::isfinite(length)) return {0, 0, 1};
  return {n[0] / length, n[1] / length, n[2] / length};
}

void Bounds(const std::vector<Float3>& points, Float3* min, Float3* max) {
  *min = {0, 0, 0};
  *max = {0, 0, 0};
  if (points.empty()) return;
  *min = points[0];
  *max = points[0];
  for (const Float3& p : points) {
    for (int i = 0; i < 3; ++i) {
      (*min)[i] = std::fmin((*min)[i], p[i]);
      (*max)[i] = std::fmax((*max)[i], p[i]);
    }
  }
}

bool CheckMesh(const TriMesh& mesh, std::vector<Color>* palette, std::string* error) {
  *palette = mesh.materials.empty() ? std::vector<Color>{Color{}} : mesh.materials;
  if (!mesh.triangleMaterial.empty() && mesh.triangleMaterial.size() != mesh.triangles.size()) {
    *error = "mesh has " + std::to_string(mesh.triangles.size()) + " triangles but " +
             std::to_string(mesh.triangleMaterial.size()) + " triangle materials";
    return false;
  }
  for (size_t i = 0; i < mesh.vertices.size(); ++i) {
    Float3 f;
    if (!ToFloat3(mesh.vertices[i], &f)) {
      *error = "vertex " + std::to_string(i) + " is not finite or does not fit a float";
      return false;
    }
  }
  for (size_t t = 0; t < mesh.triangles.size(); ++t) {
    const uint32_t material = mesh.triangleMaterial.empty() ? 0 : mesh.triangleMaterial[t];
    if (material >= palette->size()) {
      *error = "triangle " + std::to_string(t) + " uses material " + std::to_string(material) +
               " of " + std::to_string(palette->size());
      return false;
    }
    for (uint32_t v : mesh.triangles[t]) {
      if (v >= mesh.vertices.size()) {
        *error = "triangle " + std::to_string(t) + " uses vertex " + std::to_string(v) + " of " +
                 std::to_string(mesh.vertices.size());
        return false;
      }
    }
  }
  return true;
}

bool BuildPrimitives(const TriMesh& mesh, bool flatNormals, PrimitiveSet* out,
                     std::string* error) {
  out->primitives.clear();
  if (!CheckMesh(mesh, &out->palette, error)) return false;
  std::vector<Float3> floats(mesh.vertices.size());
  for (size_t i = 0; i < mesh.vertices.size(); ++i) ToFloat3(mesh.vertices[i], &floats[i]);

  std::map<uint32_t, size_t> primitiveOfMaterial;
  // Per primitive: source vertex (and normal) → output index.
  std::vector<std::unordered_map<VertexKey, uint32_t, VertexKeyHash>> vertexMaps;
  for (size_t t = 0; t < mesh.triangles.size(); ++t) {
    const uint32_t material = mesh.triangleMaterial.empty() ? 0 : mesh.triangleMaterial[t];
    const auto& tri = mesh.triangles[t];
    auto [it, inserted] = primitiveOfMaterial.emplace(material, out->primitives.size());
    if (inserted) {
      out->primitives.push_back(Primitive{material, {}, {}, {}});
      vertexMaps.emplace_back();
    }
    Primitive& prim = out->primitives[it->second];
    auto& vertexMap = vertexMaps[it->second];

    Float3 normal{0, 0, 0};
    if (flatNormals) {
      const Vec3 n =
          TriangleNormal(mesh.vertices[tri[0]], mesh.vertices[tri[1]], mesh.vertices[tri[2]]);
      // + 0.0f turns -0 into +0: the key compares bits, and -0 == +0 as a normal component.
      normal = {static_cast<float>(n[0]) + 0.0f, static_cast<float>(n[1]) + 0.0f,
                static_cast<float>(n[2]) + 0.0f};
    }
    for (uint32_t v : tri) {
      const VertexKey key{v, {FloatBits(normal[0]), FloatBits(normal[1]), FloatBits(normal[2])}};
      auto [vit, added] = vertexMap.emplace(key, static_cast<uint32_t>(prim.positions.size()));
      if (added) {
        prim.positions.push_back(floats[v]);
        if (flatNormals) prim.normals.push_back(normal);
      }
      prim.indices.push_back(vit->second);
    }
  }
  return true;
}

}  // namespace bspcsg::backend
