// io/mesh_check.cpp — closed-mesh validation of input meshes (edge use counts, signed volume).
#include "mesh_check.h"

#include <algorithm>
#include <array>

#include "mesh_io.h"

namespace bspcsg::io {

ClosedMeshReport CheckClosedMesh(const PolyMesh& mesh) {
  ClosedMeshReport r;
  r.faces = mesh.faces.size();
  // Every edge use as (key, backward): key (min, max) vertex, backward when it runs max→min;
  // sorted, each key's run counts its uses both ways (a sort beats a hash map here).
  struct Use {
    uint64_t key;
    uint32_t backward;
    bool operator<(const Use& o) const { return key < o.key; }
  };
  std::vector<Use> useList;
  size_t corners = 0;
  for (const auto& f : mesh.faces) corners += f.size();
  useList.reserve(corners);
  double volume6 = 0;
  for (const auto& f : mesh.faces) {
    for (size_t i = 0; i < f.size(); ++i) {
      uint32_t a = f[i], b = f[(i + 1) % f.size()];
      if (a == b) continue;
      bool forward = a < b;
      uint64_t key = forward ? (uint64_t(a) << 32 | b) : (uint64_t(b) << 32 | a);
      useList.push_back({key, forward ? 0u : 1u});
    }
    bool valid = f.size() >= 3;
    for (uint32_t v : f) valid = valid && v < mesh.vertices.size();
    if (!valid) continue;  // ValidateClosedMesh reports these
    const Vec3& o = mesh.vertices[f[0]];
    for (size_t i = 2; i < f.size(); ++i) {
      const Vec3& b = mesh.vertices[f[i - 1]];
      const Vec3& c = mesh.vertices[f[i]];
      volume6 += o[0] * (b[1] * c[2] - b[2] * c[1]) - o[1] * (b[0] * c[2] - b[2] * c[0]) +
                 o[2] * (b[0] * c[1] - b[1] * c[0]);
    }
  }
  r.signedVolume = volume6 / 6.0;
  std::sort(useList.begin(), useList.end());
  // The example is the smallest offending edge of the worst kind, so messages are deterministic.
  uint64_t best[3] = {UINT64_MAX, UINT64_MAX, UINT64_MAX};  // non-manifold, boundary, misoriented
  uint32_t bestUses = 0;
  r.edges = 0;
  for (size_t i = 0, j; i < useList.size(); i = j) {
    const uint64_t key = useList[i].key;
    uint32_t c[2] = {0, 0};
    for (j = i; j < useList.size() && useList[j].key == key; ++j) ++c[useList[j].backward];
    ++r.edges;
    uint32_t total = c[0] + c[1];
    if (total > 2 && c[0] == c[1]) {
      ++r.singularEdges;  // as many uses each way: closed solids touching along the edge
    } else if (total > 2) {
      ++r.nonManifoldEdges;
      if (key < best[0]) best[0] = key, bestUses = total;
    } else if (total == 1) {
      ++r.boundaryEdges;
      best[1] = std::min(best[1], key);
    } else if (c[0] != 1) {
      ++r.misorientedEdges;
      best[2] = std::min(best[2], key);
    }
  }
  for (int kind = 0; kind < 3; ++kind) {
    if (best[kind] == UINT64_MAX) continue;
    r.example = "between vertices " + std::to_string(best[kind] >> 32) + " and " +
                std::to_string(best[kind] & 0xffffffffu);
    if (kind == 0) r.example += ", in " + std::to_string(bestUses) + " faces";
    break;
  }
  return r;
}

namespace {
std::string Count(size_t n, const char* what) {
  return std::to_string(n) + " " + what + (n == 1 ? "" : "s");
}
}  // namespace

bool ValidateClosedMesh(const PolyMesh& mesh, std::string* problem, bool* insideOut) {
  if (insideOut) *insideOut = false;
  if (mesh.faces.empty()) {
    *problem = "mesh has no faces";
    return false;
  }
  for (size_t i = 0; i < mesh.faces.size(); ++i) {
    const auto& f = mesh.faces[i];
    if (f.size() < 3) {
      *problem = "face " + std::to_string(i) + " has fewer than 3 vertices";
      return false;
    }
    for (uint32_t v : f)
      if (v >= mesh.vertices.size()) {
        *problem = "face " + std::to_string(i) + " has vertex index " + std::to_string(v) +
                   " out of range (" + std::to_string(mesh.vertices.size()) + " vertices)";
        return false;
      }
  }
  ClosedMeshReport r = CheckClosedMesh(mesh);
  if (r.nonManifoldEdges > 0) {
    *problem = "mesh is not manifold: " + Count(r.nonManifoldEdges, "edge") +
               " in more than two faces (" + r.example + ")";
    return false;
  }
  if (r.boundaryEdges > 0) {
    *problem =
        "mesh is not closed: " + Count(r.boundaryEdges, "boundary edge") + " (" + r.example + ")";
    return false;
  }
  if (r.misorientedEdges > 0) {
    *problem = "inconsistent face orientation: " + Count(r.misorientedEdges, "edge") +
               " used twice in the same direction (" + r.example + ")";
    return false;
  }
  if (r.signedVolume == 0) {
    *problem = "mesh encloses zero volume";
    return false;
  }
  if (insideOut) *insideOut = r.signedVolume < 0;
  return true;
}

void ReverseFaces(PolyMesh* mesh) {
  for (auto& f : mesh->faces) std::reverse(f.begin(), f.end());
}

bool ReadClosedMesh(const std::string& path, PolyMesh* out, std::string* error,
                    std::string* warning) {
  warning->clear();
  PolyMesh mesh;
  if (!ReadMesh(path, &mesh, error)) return false;
  std::string problem;
  bool insideOut = false;
  if (!ValidateClosedMesh(mesh, &problem, &insideOut)) {
    *error = path + ": error: " + problem;
    return false;
  }
  if (insideOut) {
    ReverseFaces(&mesh);
    *warning = path + ": warning: mesh is inside out (negative volume); its faces were reversed";
  }
  *out = std::move(mesh);
  return true;
}

}  // namespace bspcsg::io
