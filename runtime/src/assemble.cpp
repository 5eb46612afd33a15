// assemble.cpp — boundary fragments → closed, consistently oriented triangle mesh.
//   1. weld: fragment vertices → output vertices by their exact point (correctly rounded
//      coordinates are a function of the exact rational point, so equal points meet);
//   2. T-junctions: an edge whose twin is missing gets the vertices of the neighbouring
//      fragments that lie exactly on it (exact on-line test, ordered along the edge);
//   3. triangulate each convex fragment by ear clipping that never cuts a degenerate ear.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <unordered_map>

#include "internal.h"

namespace bspcsg::kernel {

namespace {
struct Key3Hash {
  size_t operator()(const std::array<double, 3>& k) const {
    uint64_t a, b, c;
    std::memcpy(&a, &k[0], 8);
    std::memcpy(&b, &k[1], 8);
    std::memcpy(&c, &k[2], 8);
    uint64_t h = a * 0x9E3779B97F4A7C15ull ^ b * 0xC2B2AE3D27D4EB4Full ^ c * 0x165667B19E3779F9ull;
    return size_t(h ^ (h >> 29));
  }
};

struct OutPoly {
  HalfSpace support;
  uint32_t tag;
  std::vector<uint32_t> v;     // output vertex ids
  std::vector<HalfSpace> e;    // e[i]: edge plane of v[i] → v[i+1]
};

inline uint64_t EdgeKey(uint32_t a, uint32_t b) { return uint64_t(a) << 32 | b; }
}  // namespace

TriMesh AssembleMesh(Core& core, const std::vector<Poly>& faces, double gridStep) {
  TriMesh mesh;
  std::unordered_map<std::array<double, 3>, uint32_t, Key3Hash> weld;
  std::vector<VertexId> rep;  // output vertex → one exact vertex at that point
  std::vector<OutPoly> polys;
  polys.reserve(faces.size());
  for (const Poly& f : faces) {
    OutPoly p{f.support, f.tag, {}, {}};
    for (size_t i = 0; i < f.v.size(); ++i) {
      const double* r = core.verts.Exact(f.v[i]).rounded;
      std::array<double, 3> key = {r[0], r[1], r[2]};
      auto [it, fresh] = weld.emplace(key, uint32_t(rep.size()));
      if (fresh) rep.push_back(f.v[i]);
      uint32_t id = it->second;
      if (!p.v.empty() && p.v.back() == id) {
        p.e.back() = f.e[i];  // zero-length edge after rounding: keep the later edge plane
        continue;
      }
      p.v.push_back(id);
      p.e.push_back(f.e[i]);
    }
    while (p.v.size() > 1 && p.v.front() == p.v.back()) {
      p.v.pop_back();
      p.e.pop_back();
    }
    if (p.v.size() >= 3) polys.push_back(std::move(p));
  }

  // 2. T-junctions. Directed edges are counted with multiplicity; an edge whose reverse count
  // differs marks its end vertices. Every edge at a marked vertex is then split at the vertices
  // lying exactly on it, found by walking from its ends along all edges on the same line.
  std::unordered_map<uint64_t, int> directed;
  directed.reserve(polys.size() * 4);
  for (const OutPoly& p : polys)
    for (size_t i = 0; i < p.v.size(); ++i) ++directed[EdgeKey(p.v[i], p.v[(i + 1) % p.v.size()])];
  std::vector<uint8_t> marked(rep.size(), 0);
  bool anyMarked = false;
  for (const auto& [key, c] : directed) {
    uint32_t a = uint32_t(key >> 32), b = uint32_t(key);
    auto it = directed.find(EdgeKey(b, a));
    if (it == directed.end() || it->second != c) marked[a] = marked[b] = 1, anyMarked = true;
  }
  if (anyMarked) {
    std::unordered_map<uint32_t, std::vector<uint32_t>> adj;  // all edges at marked vertices
    for (const OutPoly& p : polys)
      for (size_t i = 0; i < p.v.size(); ++i) {
        uint32_t a = p.v[i], b = p.v[(i + 1) % p.v.size()];
        if (!marked[a] && !marked[b]) continue;
        adj[a].push_back(b);
        adj[b].push_back(a);
      }
    std::vector<uint32_t> stack, found;
    std::unordered_map<uint32_t, uint8_t> seen;
    for (OutPoly& p : polys) {
      std::vector<uint32_t> nv;
      std::vector<HalfSpace> ne;
      bool changed = false;
      for (size_t i = 0; i < p.v.size(); ++i) {
        uint32_t a = p.v[i], b = p.v[(i + 1) % p.v.size()];
        nv.push_back(a);
        ne.push_back(p.e[i]);
        if (!marked[a] && !marked[b]) continue;
        const Vertex& A = core.verts.Get(rep[a]);
        const Vertex& B = core.verts.Get(rep[b]);
        double d[3] = {B.x[0] - A.x[0], B.x[1] - A.x[1], B.x[2] - A.x[2]};
        double len2 = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
        auto param = [&](uint32_t w) {
          const double* x = core.verts.Get(rep[w]).x;
          return ((x[0] - A.x[0]) * d[0] + (x[1] - A.x[1]) * d[1] + (x[2] - A.x[2]) * d[2]) /
                 len2;
        };
        auto onLine = [&](uint32_t w) {
          return core.verts.Side(p.support, rep[w]) == 0 && core.verts.Side(p.e[i], rep[w]) == 0;
        };
        seen.clear();
        stack.assign({a, b});
        seen[a] = seen[b] = 1;
        found.clear();
        while (!stack.empty()) {
          uint32_t x = stack.back();
          stack.pop_back();
          auto it = adj.find(x);
          if (it == adj.end()) continue;
          for (uint32_t w : it->second) {
            if (seen.count(w)) continue;
            seen[w] = 1;
            double t = param(w);
            // Walk the whole run of edges on this line: a covering edge on the other side may
            // start beyond this edge's ends.
            if (!onLine(w)) continue;
            if (t > 0 && t < 1) found.push_back(w);
            stack.push_back(w);
          }
        }
        if (found.empty()) continue;
        std::sort(found.begin(), found.end(),
                  [&](uint32_t x, uint32_t y) { return param(x) < param(y); });
        for (uint32_t w : found) {
          nv.push_back(w);
          ne.push_back(p.e[i]);
        }
        changed = true;
      }
      if (changed) {
        p.v.swap(nv);
        p.e.swap(ne);
      }
    }
  }

  // 3. Output vertices and triangles.
  mesh.vertices.resize(rep.size());
  for (size_t i = 0; i < rep.size(); ++i) {
    const double* x = core.verts.Exact(rep[i]).rounded;
    mesh.vertices[i] = {x[0] * gridStep, x[1] * gridStep, x[2] * gridStep};
  }
  HalfSpace diagonal = 0xFFFFFFFEu;  // fresh ids for cut diagonals: never equal to a plane
  std::vector<uint32_t> v;
  std::vector<HalfSpace> e;
  for (OutPoly& p : polys) {
    v = p.v;
    e = p.e;
    while (v.size() > 3) {
      size_t n = v.size(), pick = n;
      for (size_t i = 0; i < n && pick == n; ++i) {
        size_t prev = (i + n - 1) % n, next = (i + 1) % n;
        bool corner = e[prev] != e[i];
        bool prevMid = e[(prev + n - 1) % n] == e[prev];
        bool nextMid = e[i] == e[next];
        if (corner && (prevMid || nextMid)) pick = i;
      }
      for (size_t i = 0; i < n && pick == n; ++i)
        if (e[(i + n - 1) % n] != e[i]) pick = i;
      if (pick == n) break;  // all collinear: degenerate fragment
      size_t prev = (pick + n - 1) % n, next = (pick + 1) % n;
      mesh.triangles.push_back({v[prev], v[pick], v[next]});
      mesh.triangleMaterial.push_back(p.tag);
      e[prev] = diagonal--;
      v.erase(v.begin() + pick);
      e.erase(e.begin() + pick);
    }
    if (v.size() == 3) {
      mesh.triangles.push_back({v[0], v[1], v[2]});
      mesh.triangleMaterial.push_back(p.tag);
    }
  }
  return mesh;
}

}  // namespace bspcsg::kernel
