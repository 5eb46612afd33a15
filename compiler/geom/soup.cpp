// geom/soup.cpp — soup → PolyMesh indexing with OpenSCAD's first-appearance vertex order.
#include "geom/soup.h"

#include <cstring>
#include <unordered_map>

namespace bspcsg::geom {

namespace {
struct BitsHash {  // keys are normalised (+0.0 for -0), so equal keys have equal bits
  size_t operator()(const Vec3& v) const {
    uint64_t h = 0x9e3779b97f4a7c15ull;
    for (double d : v) {
      uint64_t b;
      std::memcpy(&b, &d, sizeof b);
      h = (h ^ b) * 0xff51afd7ed558ccdull;
      h ^= h >> 32;
    }
    return h;
  }
};
}  // namespace

PolyMesh IndexSoup(const Soup& soup) {
  PolyMesh mesh;
  std::unordered_map<Vec3, uint32_t, BitsHash> index;  // -0 and +0 normalised to +0
  index.reserve(soup.size());
  for (const auto& face : soup) {
    std::vector<uint32_t> ids;
    ids.reserve(face.size());
    for (const Vec3& p : face) {
      Vec3 key{p[0] + 0.0, p[1] + 0.0, p[2] + 0.0};
      auto [it, inserted] = index.try_emplace(key, static_cast<uint32_t>(mesh.vertices.size()));
      if (inserted) mesh.vertices.push_back(p);
      if (ids.empty() || ids.back() != it->second) ids.push_back(it->second);
    }
    while (ids.size() > 1 && ids.front() == ids.back()) ids.pop_back();
    if (ids.size() >= 3) mesh.faces.push_back(std::move(ids));
  }
  return mesh;
}

}  // namespace bspcsg::geom
