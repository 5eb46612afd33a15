// geom/soup.cpp — soup → PolyMesh indexing with OpenSCAD's first-appearance vertex order.
#include "geom/soup.h"

#include <map>

namespace bspcsg::geom {

PolyMesh IndexSoup(const Soup& soup) {
  PolyMesh mesh;
  std::map<Vec3, uint32_t> index;  // keys normalised so that -0 and +0 compare equal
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
