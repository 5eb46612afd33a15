// assemble.cpp — boundary fragments → closed, consistently oriented triangle mesh.
//   1. weld: fragment vertices → output vertices by their exact point (correctly rounded
//      coordinates are a function of the exact rational point, so equal points meet);
//   2. T-junctions: an edge whose twin is missing gets the vertices of the neighbouring
//      fragments that lie strictly inside it (exact on-line and betweenness tests, exact order);
//   3. re-merge: fragments of one face (same oriented plane and material) sharing an edge run
//      are joined while the union stays convex, and vertices left in the middle of a straight
//      edge on both of their faces are dropped, so outputs have about as many triangles as
//      the inputs (all tests exact);
//   4. triangulate each convex polygon by ear clipping that never cuts a degenerate ear;
//   5. sheets: where the solid touches itself along an edge or at a vertex, pair the faces
//      around each such edge by angle (from the support planes: the solid lies between a face
//      and its twin) and give each fan of faces around a vertex its own copy of the vertex, as
//      Manifold does.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <unordered_map>

#include "flat_map.h"
#include "internal.h"

namespace bspcsg::kernel {

namespace {
// Hash of a rounded output position (its coordinates' bits); never FlatMap64's empty key.
uint64_t RoundedKey(const double r[3]) {
  uint64_t a, b, c;
  std::memcpy(&a, &r[0], 8);
  std::memcpy(&b, &r[1], 8);
  std::memcpy(&c, &r[2], 8);
  uint64_t h = a * 0x9E3779B97F4A7C15ull ^ b * 0xC2B2AE3D27D4EB4Full ^ c * 0x165667B19E3779F9ull;
  h ^= h >> 29;
  return h == FlatMap64<uint32_t>::kEmpty ? 0 : h;
}

struct OutPoly {
  HalfSpace support;
  uint32_t tag;
  SmallVec<uint32_t, 8> v;   // output vertex ids (inline: no allocation per fragment)
  SmallVec<HalfSpace, 8> e;  // e[i]: edge plane of v[i] → v[i+1]
};

inline uint64_t EdgeKey(uint32_t a, uint32_t b) { return uint64_t(a) << 32 | b; }

// Exact equality of two vertices' points: X_a W_b = X_b W_a per coordinate (up to 2^352).
bool SamePoint(const VertexTable& verts, VertexId a, VertexId b) {
  if (a == b) return true;
  const Vertex& A = verts.Get(a);
  const Vertex& B = verts.Get(b);
  if (A.isGrid && B.isGrid) return A.grid == B.grid;
  using Int512 = boost::multiprecision::int512_t;
  const ExactPoint& P = verts.Exact(a);
  Int512 pX(P.X), pY(P.Y), pZ(P.Z), pW(P.W);
  const ExactPoint& Q = verts.Exact(b);  // (may grow the table: P is copied first)
  Int512 qX(Q.X), qY(Q.Y), qZ(Q.Z), qW(Q.W);
  return pX * qW == qX * pW && pY * qW == qY * pW && pZ * qW == qZ * pW;
}

// Sign of a_k − b_k for two exact points. The correctly rounded coordinates decide when they
// differ (rounding is monotone); equal roundings compare X_a W_b with X_b W_a in 512 bits.
int CompareCoord(const VertexTable& verts, VertexId a, VertexId b, int k) {
  if (a == b) return 0;
  const ExactPoint& P0 = verts.Exact(a);
  double ra = P0.rounded[k];
  const ExactPoint& Q0 = verts.Exact(b);  // (may grow the table: P0 is not used below)
  double rb = Q0.rounded[k];
  if (ra != rb) return ra < rb ? -1 : 1;
  using Int512 = boost::multiprecision::int512_t;
  const ExactPoint& P = verts.Exact(a);
  const ExactPoint& Q = verts.Exact(b);
  const exact::Int256& pk = k == 0 ? P.X : (k == 1 ? P.Y : P.Z);
  const exact::Int256& qk = k == 0 ? Q.X : (k == 1 ? Q.Y : Q.Z);
  Int512 l = Int512(pk) * Int512(Q.W), r = Int512(qk) * Int512(P.W);
  return l < r ? -1 : (l > r ? 1 : 0);
}
}  // namespace

namespace {
// Joins fragments that lie on one oriented plane with one material and share a run of edges,
// whenever the union is still convex (Hertel–Mehlhorn: the union of two convex polygons along a
// shared boundary run is convex iff both corners at the run's ends are convex or straight; each
// corner test is one exact Side). Clipping cuts a source face at every plane of the other tree
// it spans; this gives the pieces back, so outputs have about as many triangles as the inputs.
// Runs after T-junction removal, so shared boundaries are subdivided identically on both sides.
// Deterministic: polygons are visited in order and each grows as long as it can.
void MergeFragments(const VertexTable& verts, const std::vector<VertexId>& rep,
                    std::vector<OutPoly>* polysIn) {
  std::vector<OutPoly>& polys = *polysIn;
  constexpr uint32_t kShared = UINT32_MAX - 1;   // directed edge used twice: never merge across
  constexpr uint32_t kGone = UINT32_MAX;         // the edge's polygon was merged away
  FlatMap64<uint32_t> owner(polys.size() * 4);  // directed edge → the polygon that has it
  for (uint32_t i = 0; i < polys.size(); ++i) {
    const auto& v = polys[i].v;
    for (size_t k = 0; k < v.size(); ++k) {
      bool fresh;
      uint32_t* o = owner.Emplace(EdgeKey(v[k], v[(k + 1) % v.size()]), i, &fresh);
      if (!fresh) *o = kShared;
    }
  }
  std::vector<uint8_t> dead(polys.size(), 0);
  OutPoly merged;
  for (uint32_t i = 0; i < polys.size(); ++i) {
    if (dead[i]) continue;
    for (bool grew = true; grew;) {
      grew = false;
      OutPoly& A = polys[i];
      const size_t nA = A.v.size();
      for (size_t ka = 0; ka < nA && !grew; ++ka) {
        const uint32_t* it = owner.Find(EdgeKey(A.v[(ka + 1) % nA], A.v[ka]));
        if (!it || *it == kShared || *it == kGone || *it == i) continue;
        uint32_t j = *it;
        OutPoly& B = polys[j];
        if (dead[j] || B.support != A.support || B.tag != A.tag) continue;
        const size_t nB = B.v.size();
        size_t kb = 0;
        while (kb < nB && !(B.v[kb] == A.v[(ka + 1) % nA] && B.v[(kb + 1) % nB] == A.v[ka])) ++kb;
        if (kb == nB) continue;
        // The shared run: A's edges s..t, B's edges u..w (the same edges reversed).
        auto at = [](size_t i, long d, size_t n) {
          return size_t((long(i) + d % long(n) + long(n)) % long(n));
        };
        size_t s = ka, t = ka, u = kb, w = kb, len = 1;
        while (len + 1 < std::min(nA, nB) && A.v[at(t, 2, nA)] == B.v[at(u, -1, nB)])
          t = at(t, 1, nA), u = at(u, -1, nB), ++len;
        while (len + 1 < std::min(nA, nB) && A.v[at(s, -1, nA)] == B.v[at(w, 2, nB)])
          s = at(s, -1, nA), w = at(w, 1, nB), ++len;
        // Corners of the union at the run's ends: p0 = A[s] = B[w+1], pk = A[t+1] = B[u].
        if (verts.Side(A.e[at(s, -1, nA)], rep[B.v[at(w, 2, nB)]]) > 0) continue;
        if (verts.Side(B.e[at(u, -1, nB)], rep[A.v[at(t, 2, nA)]]) > 0) continue;
        merged.support = A.support;
        merged.tag = A.tag;
        merged.v.clear();
        merged.e.clear();
        for (size_t k = at(t, 1, nA); k != s; k = at(k, 1, nA)) {  // pk … before p0, along A
          merged.v.push_back(A.v[k]);
          merged.e.push_back(A.e[k]);
        }
        merged.v.push_back(A.v[s]);  // p0, leaving along B
        merged.e.push_back(B.e[at(w, 1, nB)]);
        for (size_t k = at(w, 2, nB); k != u; k = at(k, 1, nB)) {  // after p0 … before pk, B
          merged.v.push_back(B.v[k]);
          merged.e.push_back(B.e[k]);
        }
        if (merged.v.size() < 3) continue;
        auto drop = [&](const OutPoly& P) {
          for (size_t k = 0; k < P.v.size(); ++k) {
            uint32_t* e = owner.Find(EdgeKey(P.v[k], P.v[(k + 1) % P.v.size()]));
            if (e && *e != kShared) *e = kGone;
          }
        };
        drop(A);
        drop(B);
        for (size_t k = 0; k < merged.v.size(); ++k) {
          bool fresh;
          uint32_t* e =
              owner.Emplace(EdgeKey(merged.v[k], merged.v[(k + 1) % merged.v.size()]), i, &fresh);
          if (!fresh && *e != kShared) *e = i;
        }
        std::swap(A, merged);
        dead[j] = 1;
        B.v.clear();
        B.e.clear();
        grew = true;
      }
    }
  }
  size_t out = 0;
  for (size_t i = 0; i < polys.size(); ++i)
    if (!dead[i]) {
      if (out != i) polys[out] = std::move(polys[i]);
      ++out;
    }
  polys.resize(out);
}

// A vertex in the middle of a straight run on both faces that hold it (u → v → w on one, w → v →
// u on the other, and nothing else at v) is only there because clipping split the edge: drop it
// from both, keeping the edges paired. Collinearity is exact (v's neighbour on the previous
// edge's plane); fragments with fewer than three corners are left alone.
void DropStraightVertices(const VertexTable& verts, const std::vector<VertexId>& rep,
                          std::vector<OutPoly>* polysIn) {
  std::vector<OutPoly>& polys = *polysIn;
  struct Use {
    uint32_t poly, index;
  };
  std::vector<uint8_t> count(rep.size(), 0);
  std::vector<std::array<Use, 2>> uses(rep.size());
  // Per corner flags in one array: polygon i's corners are at first[i] .. first[i + 1).
  std::vector<uint32_t> first(polys.size() + 1, 0);
  for (uint32_t i = 0; i < polys.size(); ++i) first[i + 1] = first[i] + uint32_t(polys[i].v.size());
  std::vector<uint8_t> straight(first.back(), 0), drop(first.back(), 0);
  std::vector<uint8_t> enoughCorners(polys.size(), 0), dropsAny(polys.size(), 0);
  for (uint32_t i = 0; i < polys.size(); ++i) {
    const OutPoly& P = polys[i];
    const size_t n = P.v.size();
    uint8_t* st = &straight[first[i]];
    size_t corners = 0;
    for (uint32_t k = 0; k < n; ++k) {
      uint32_t v = P.v[k];
      if (count[v] < 2) uses[v][count[v]] = {i, k};
      if (count[v] < 255) ++count[v];
      size_t prev = (k + n - 1) % n, next = (k + 1) % n;
      st[k] = P.e[prev] == P.e[k] || verts.Side(P.e[prev], rep[P.v[next]]) == 0;
      corners += !st[k];
    }
    enoughCorners[i] = corners >= 3;
  }
  bool any = false;
  for (uint32_t v = 0; v < rep.size(); ++v) {
    if (count[v] != 2) continue;
    auto [p, k] = uses[v][0];
    auto [q, l] = uses[v][1];
    if (p == q || !enoughCorners[p] || !enoughCorners[q] || !straight[first[p] + k] ||
        !straight[first[q] + l])
      continue;
    const OutPoly& P = polys[p];
    const OutPoly& Q = polys[q];
    size_t np = P.v.size(), nq = Q.v.size();
    uint32_t u = P.v[(k + np - 1) % np], w = P.v[(k + 1) % np];
    if (Q.v[(l + nq - 1) % nq] != w || Q.v[(l + 1) % nq] != u) continue;
    drop[first[p] + k] = drop[first[q] + l] = 1;
    dropsAny[p] = dropsAny[q] = 1;
    any = true;
  }
  if (!any) return;
  SmallVec<uint32_t, 8> v;
  SmallVec<HalfSpace, 8> e;
  for (uint32_t i = 0; i < polys.size(); ++i) {
    if (!dropsAny[i]) continue;
    OutPoly& P = polys[i];
    const uint8_t* dr = &drop[first[i]];
    const size_t n = P.v.size();
    size_t start = 0;  // begin at a kept vertex, so each kept edge plane starts its run
    while (dr[start]) ++start;
    v.clear();
    e.clear();
    for (size_t c = 0; c < n; ++c) {
      size_t k = (start + c) % n;
      if (dr[k]) continue;
      v.push_back(P.v[k]);
      e.push_back(P.e[k]);
    }
    P.v.swap(v);
    P.e.swap(e);
  }
}

void SplitSheets(const PlaneTable& planes, const std::vector<HalfSpace>& support, TriMesh* mesh) {
  const size_t nt = mesh->triangles.size();
  auto from = [&](uint32_t h) { return mesh->triangles[h / 3][h % 3]; };
  auto to = [&](uint32_t h) { return mesh->triangles[h / 3][(h % 3 + 1) % 3]; };
  // Half-edges grouped by undirected edge: a chain per edge (in half-edge order) through
  // `next`, its first and last half-edge in the map. Groups are visited in order of their first
  // half-edge; each edge's pairing depends only on its own group.
  auto keyOf = [&](uint32_t h) {
    uint32_t a = from(h), b = to(h);
    return a < b ? EdgeKey(a, b) : EdgeKey(b, a);
  };
  FlatMap64<std::array<uint32_t, 2>> ends(nt * 2);  // edge → first, last half-edge
  std::vector<uint32_t> next(nt * 3, UINT32_MAX);
  for (uint32_t h = 0; h < nt * 3; ++h) {
    bool fresh;
    auto* e = ends.Emplace(keyOf(h), {h, h}, &fresh);
    if (!fresh) next[(*e)[1]] = h, (*e)[1] = h;
  }
  std::vector<uint32_t> twin(nt * 3, UINT32_MAX);
  std::vector<std::vector<uint32_t>> sheets;  // the paired faces of each non-manifold edge
  bool nonManifold = false;
  std::vector<uint32_t> hs;
  for (uint32_t first = 0; first < nt * 3; ++first) {
    const uint64_t key = keyOf(first);
    if ((*ends.Find(key))[0] != first) continue;
    hs.clear();
    for (uint32_t h = first; h != UINT32_MAX; h = next[h]) hs.push_back(h);
    if (hs.size() == 2 && from(hs[0]) == to(hs[1]) && to(hs[0]) == from(hs[1])) {
      twin[hs[0]] = hs[1], twin[hs[1]] = hs[0];
      continue;
    }
    nonManifold = true;
    if (hs.size() % 2) continue;  // cannot pair: leave as is
    // Angles of the faces around the axis a → b (a < b), from the faces' support planes, not
    // their apexes (a sliver's apex is nearly on the edge): a face running a → b lies to the
    // left of the edge seen along its normal, i.e. in direction n × (b − a).
    uint32_t a = uint32_t(key >> 32), b = uint32_t(key);
    const Vec3& A = mesh->vertices[a];
    const Vec3& B = mesh->vertices[b];
    auto normal = [&](uint32_t h, double n[3]) {
      const Plane& P = planes.Get(PlaneOf(support[h / 3]));
      double sg = IsFlipped(support[h / 3]) ? -1 : 1;
      for (int k = 0; k < 3; ++k) n[k] = sg * P.un[k];
    };
    // The axis: perpendicular to every face normal; from two non-parallel normals when there
    // are (always, unless all faces are coplanar), oriented along B − A.
    double ax[3] = {B[0] - A[0], B[1] - A[1], B[2] - A[2]};
    {
      double n0[3], best[3] = {0, 0, 0}, bestLen = 0;
      normal(hs[0], n0);
      for (uint32_t h : hs) {
        double n1[3];
        normal(h, n1);
        double c[3] = {n0[1] * n1[2] - n0[2] * n1[1], n0[2] * n1[0] - n0[0] * n1[2],
                       n0[0] * n1[1] - n0[1] * n1[0]};
        double l = std::sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2]);
        if (l > bestLen) bestLen = l, best[0] = c[0], best[1] = c[1], best[2] = c[2];
      }
      if (bestLen > 1e-6) {
        double sg = best[0] * ax[0] + best[1] * ax[1] + best[2] * ax[2] < 0 ? -1 : 1;
        for (int k = 0; k < 3; ++k) ax[k] = sg * best[k];
      }
    }
    double len = std::sqrt(ax[0] * ax[0] + ax[1] * ax[1] + ax[2] * ax[2]);
    for (double& x : ax) x /= len;
    double ref[3] = {1, 0, 0};
    if (std::fabs(ax[0]) > 0.9) ref[0] = 0, ref[1] = 1;
    double dd = ref[0] * ax[0] + ref[1] * ax[1] + ref[2] * ax[2];
    double u[3] = {ref[0] - dd * ax[0], ref[1] - dd * ax[1], ref[2] - dd * ax[2]};
    double ul = std::sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
    for (double& x : u) x /= ul;
    double w[3] = {ax[1] * u[2] - ax[2] * u[1], ax[2] * u[0] - ax[0] * u[2],
                   ax[0] * u[1] - ax[1] * u[0]};
    std::vector<std::pair<double, uint32_t>> around;
    for (uint32_t h : hs) {
      double n[3];
      normal(h, n);
      double sg = from(h) == a ? 1 : -1;
      double d[3] = {sg * (n[1] * ax[2] - n[2] * ax[1]), sg * (n[2] * ax[0] - n[0] * ax[2]),
                     sg * (n[0] * ax[1] - n[1] * ax[0])};
      around.push_back({std::atan2(d[0] * w[0] + d[1] * w[1] + d[2] * w[2],
                                   d[0] * u[0] + d[1] * u[1] + d[2] * u[2]),
                        h});
    }
    std::sort(around.begin(), around.end());
    // A face running b → a has the solid on its +angle side, one running a → b on its −angle
    // side: each backward face pairs with the next face counter-clockwise.
    const size_t n = around.size();
    size_t start = n;
    for (size_t i = 0; i < n && start == n; ++i)
      if (from(around[i].second) == b) start = i;
    bool ok = start < n;
    for (size_t k = 0; ok && k < n; k += 2) {
      uint32_t back = around[(start + k) % n].second, fwd = around[(start + k + 1) % n].second;
      if (from(back) != b || from(fwd) != a) ok = false;
    }
    if (!ok) {
      // Faces at equal angles (or a broken alternation): still pair every backward face with
      // a forward one, in angular order, so no edge is left open.
      std::vector<uint32_t> fw, bw;
      for (auto& [ang, h] : around) (from(h) == a ? fw : bw).push_back(h);
      if (fw.size() != bw.size()) continue;
      for (size_t k = 0; k < fw.size(); ++k) twin[bw[k]] = fw[k], twin[fw[k]] = bw[k];
      continue;
    }
    std::vector<uint32_t> cycle(n);  // backward, forward, backward, ... counter-clockwise
    for (size_t k = 0; k < n; ++k) cycle[k] = around[(start + k) % n].second;
    for (size_t k = 0; k < n; k += 2) twin[cycle[k]] = cycle[k + 1], twin[cycle[k + 1]] = cycle[k];
    sheets.push_back(std::move(cycle));
  }
  // Corners around each vertex joined across paired edges; a vertex with several fans is
  // non-manifold even when its edges are not.
  auto joinCorners = [&](Dsu& dsu) {
    for (uint32_t h = 0; h < nt * 3; ++h) {
      uint32_t t = twin[h];
      if (t == UINT32_MAX) continue;
      // Corner at from(h) in h's triangle joins the corner at to(t) (= from(h)) in t's triangle.
      dsu.Join(h, (t / 3) * 3 + (t % 3 + 1) % 3);
    }
  };
  Dsu dsu(nt * 3);
  joinCorners(dsu);
  // An edge whose sheets meet again around both of its ends (the surface touches itself along
  // the edge but each end vertex has one fan) cannot be separated by splitting vertices.
  // Pairing its faces across the other wedges (each forward face with the next backward one)
  // splits each end's fan in two; the mesh then is a 2-manifold there.
  bool repaired = false;
  for (const auto& cycle : sheets) {
    const size_t n = cycle.size();
    bool joinedA = true, joinedB = true;  // every pair in one class at a, at b
    for (size_t k = 2; k < n; k += 2) {
      joinedA &= dsu.Find(cycle[k + 1]) == dsu.Find(cycle[1]);  // forward: its corner at a
      joinedB &= dsu.Find(cycle[k]) == dsu.Find(cycle[0]);      // backward: its corner at b
    }
    if (!joinedA || !joinedB) continue;
    for (size_t k = 1; k < n; k += 2) {
      uint32_t fwd = cycle[k], back = cycle[(k + 1) % n];
      twin[fwd] = back, twin[back] = fwd;
    }
    repaired = true;
  }
  if (repaired) {
    dsu = Dsu(nt * 3);
    joinCorners(dsu);
  }
  std::vector<uint32_t> firstClass(mesh->vertices.size(), UINT32_MAX);
  std::unordered_map<uint32_t, uint32_t> copyOf;  // corner class → vertex id
  bool split = false;
  for (uint32_t c = 0; c < nt * 3; ++c) {
    uint32_t v = mesh->triangles[c / 3][c % 3];
    uint32_t cls = dsu.Find(c);
    if (firstClass[v] == UINT32_MAX) firstClass[v] = cls;
    if (firstClass[v] == cls) continue;
    auto it = copyOf.find(cls);
    uint32_t nv;
    if (it != copyOf.end()) {
      nv = it->second;
    } else {
      nv = uint32_t(mesh->vertices.size());
      mesh->vertices.push_back(mesh->vertices[v]);
      copyOf.emplace(cls, nv);
    }
    mesh->triangles[c / 3][c % 3] = nv;
    split = true;
  }
  (void)nonManifold;
  (void)split;
}
}  // namespace

TriMesh AssembleMesh(Core& core, const std::vector<Poly>& faces, double gridStep) {
  TriMesh mesh;
  // Output vertices by rounded position; a bucket holds the distinct exact points that round
  // to it (rare: sub-ulp neighbours stay distinct vertices, so the topology stays exact).
  // Output vertices with the same rounded position hash are chained through sameHash (newest
  // first) from the map; a match must have the same rounded position and the same exact point.
  FlatMap64<uint32_t> weldHead(faces.size() * 2);
  std::vector<uint32_t> sameHash;
  std::vector<VertexId> rep;  // output vertex → one exact vertex at that point
  std::vector<std::array<double, 3>> rounded;  // output vertex → its correctly rounded position
  std::vector<OutPoly> polys;
  polys.reserve(faces.size());
  // Most corners repeat a vertex id already seen (fragments share their split vertices): the
  // id's output vertex is remembered, so only a new id looks up the rounded position.
  std::vector<uint32_t> outOfId(core.verts.Size(), UINT32_MAX);
  for (const Poly& f : faces) {
    OutPoly p{f.support, f.tag, {}, {}};
    p.v.reserve(f.v.size()), p.e.reserve(f.v.size());
    for (size_t i = 0; i < f.v.size(); ++i) {
      uint32_t id = outOfId[f.v[i]];
      if (id == UINT32_MAX) {
        const double* rp = core.verts.Exact(f.v[i]).rounded;
        const double r[3] = {rp[0], rp[1], rp[2]};  // (SamePoint below may grow the table)
        const uint64_t key = RoundedKey(r);
        bool fresh;
        uint32_t* head = weldHead.Emplace(key, UINT32_MAX, &fresh);
        for (uint32_t c = *head; c != UINT32_MAX; c = sameHash[c]) {
          const std::array<double, 3>& q = rounded[c];
          if (q[0] == r[0] && q[1] == r[1] && q[2] == r[2] &&
              SamePoint(core.verts, rep[c], f.v[i])) {
            id = c;
            break;
          }
        }
        if (id == UINT32_MAX) {
          id = uint32_t(rep.size());
          rep.push_back(f.v[i]);
          rounded.push_back({r[0], r[1], r[2]});
          sameHash.push_back(*head);
          *head = id;
        }
        outOfId[f.v[i]] = id;
      }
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
  FlatMap64<int> directed(polys.size() * 4);
  for (const OutPoly& p : polys)
    for (size_t i = 0; i < p.v.size(); ++i) ++directed[EdgeKey(p.v[i], p.v[(i + 1) % p.v.size()])];
  std::vector<uint8_t> marked(rep.size(), 0);
  bool anyMarked = false;
  directed.ForEach([&](uint64_t key, int c) {
    uint32_t a = uint32_t(key >> 32), b = uint32_t(key);
    const int* it = directed.Find(EdgeKey(b, a));
    if (!it || *it != c) marked[a] = marked[b] = 1, anyMarked = true;
  });
  if (anyMarked) {
    // All edges at marked vertices, as adjacency lists in one array (adj[adjStart[x]..]).
    std::vector<uint32_t> adjStart(rep.size() + 1, 0), adj;
    for (int pass = 0; pass < 2; ++pass) {
      if (pass == 1) {
        for (size_t x = 0; x < rep.size(); ++x) adjStart[x + 1] += adjStart[x];
        adj.resize(adjStart[rep.size()]);
      }
      std::vector<uint32_t> fill(pass ? adjStart.begin() : adjStart.end(), adjStart.end());
      for (const OutPoly& p : polys)
        for (size_t i = 0; i < p.v.size(); ++i) {
          uint32_t a = p.v[i], b = p.v[(i + 1) % p.v.size()];
          if (!marked[a] && !marked[b]) continue;
          if (pass == 0) {
            ++adjStart[a + 1], ++adjStart[b + 1];
          } else {
            adj[fill[a]++] = b;
            adj[fill[b]++] = a;
          }
        }
    }
    std::vector<uint32_t> stack, found;
    SmallVec<uint32_t, 8> nv;
    SmallVec<HalfSpace, 8> ne;
    std::vector<uint32_t> seenAt(rep.size(), 0);  // the walk that last saw each vertex
    uint32_t walk = 0;
    // An edge and its twin lie on one line, so one walk serves both: the vertices found inside
    // each undirected edge, in order from its lower to its higher id (runs into `inside`).
    struct Run {
      uint32_t start, count;
    };
    FlatMap64<uint32_t> walked(polys.size() * 2);
    std::vector<Run> runs;
    std::vector<uint32_t> inside;
    // Exact order of two output vertices along coordinate k (their rounded positions first).
    auto compare = [&](uint32_t x, uint32_t y, int k) {
      if (x == y) return 0;
      const double rx = rounded[x][k], ry = rounded[y][k];
      if (rx != ry) return rx < ry ? -1 : 1;
      return CompareCoord(core.verts, rep[x], rep[y], k);
    };
    for (OutPoly& p : polys) {
      nv.clear();
      ne.clear();
      bool changed = false;
      for (size_t i = 0; i < p.v.size(); ++i) {
        const uint32_t a = p.v[i], b = p.v[(i + 1) % p.v.size()];
        nv.push_back(a);
        ne.push_back(p.e[i]);
        if (!marked[a] && !marked[b]) continue;
        const uint32_t lo = std::min(a, b), hi = std::max(a, b);
        bool fresh;
        uint32_t* runOf = walked.Emplace(EdgeKey(lo, hi), 0, &fresh);
        if (fresh) {
          // Order along the line exactly: by one coordinate in which lo and hi differ (along
          // a line every coordinate is affine in the line parameter).
          int axis = 0;
          while (axis < 2 && compare(lo, hi, axis) == 0) ++axis;
          const int dir = compare(lo, hi, axis);  // -1: the coordinate grows lo → hi
          // On the line: on the support and on the edge's plane (two planes through it). First
          // a float filter on the rounded positions that only rejects: w is off the line when
          // the cross product of hi - lo and w - lo is beyond its error bound (each rounded
          // coordinate is within 2^-53 relative of the exact one; 4x slack). A vertex of high
          // degree is walked once per edge at it, so most neighbours are rejected here.
          const std::array<double, 3>&L = rounded[lo], &H = rounded[hi];
          const double a[3] = {H[0] - L[0], H[1] - L[1], H[2] - L[2]};
          const double aMax = std::max({std::fabs(a[0]), std::fabs(a[1]), std::fabs(a[2])});
          const double mLoHi = std::max({std::fabs(L[0]), std::fabs(L[1]), std::fabs(L[2]),
                                         std::fabs(H[0]), std::fabs(H[1]), std::fabs(H[2])});
          auto offLine = [&](uint32_t w) {
            const std::array<double, 3>& W = rounded[w];
            const double b[3] = {W[0] - L[0], W[1] - L[1], W[2] - L[2]};
            const double bMax = std::max({std::fabs(b[0]), std::fabs(b[1]), std::fabs(b[2])});
            const double m = std::max({mLoHi, std::fabs(W[0]), std::fabs(W[1]), std::fabs(W[2])});
            const double e = 3 * m * 0x1p-52;  // error of a difference of rounded coordinates
            const double bound =
                4 * (2 * (aMax + bMax) * e + e * e + 0x1p-51 * aMax * bMax) + 1e-300;
            return std::fabs(a[1] * b[2] - a[2] * b[1]) > bound ||
                   std::fabs(a[2] * b[0] - a[0] * b[2]) > bound ||
                   std::fabs(a[0] * b[1] - a[1] * b[0]) > bound;
          };
          auto onLine = [&](uint32_t w) {
            if (offLine(w)) return false;
            return core.verts.Side(p.support, rep[w]) == 0 && core.verts.Side(p.e[i], rep[w]) == 0;
          };
          ++walk;
          stack.assign({lo, hi});
          seenAt[lo] = seenAt[hi] = walk;
          found.clear();
          while (!stack.empty()) {
            uint32_t x = stack.back();
            stack.pop_back();
            for (uint32_t j = adjStart[x]; j < adjStart[x + 1]; ++j) {
              uint32_t w = adj[j];
              if (seenAt[w] == walk) continue;
              seenAt[w] = walk;
              // Walk the whole run of edges on this line: a covering edge on the other side may
              // start beyond this edge's ends.
              if (!onLine(w)) continue;
              if (compare(w, lo, axis) == -dir && compare(w, hi, axis) == dir)
                found.push_back(w);  // strictly between lo and hi
              stack.push_back(w);
            }
          }
          std::sort(found.begin(), found.end(),
                    [&](uint32_t x, uint32_t y) { return compare(x, y, axis) == dir; });
          *runOf = uint32_t(runs.size());
          runs.push_back({uint32_t(inside.size()), uint32_t(found.size())});
          inside.insert(inside.end(), found.begin(), found.end());
        }
        const Run r = runs[*runOf];
        if (r.count == 0) continue;
        for (uint32_t c = 0; c < r.count; ++c) {
          nv.push_back(inside[a == lo ? r.start + c : r.start + r.count - 1 - c]);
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

  // 2b. Re-merge fragments of one source face (see MergeFragments).
  MergeFragments(core.verts, rep, &polys);

  DropStraightVertices(core.verts, rep, &polys);

  // 3. Output vertices (those still used, in weld order) and triangles.
  std::vector<uint32_t> outId(rep.size(), UINT32_MAX);
  for (const OutPoly& p : polys)
    for (uint32_t v : p.v) outId[v] = 0;
  for (size_t i = 0; i < rep.size(); ++i) {
    if (outId[i] == UINT32_MAX) continue;
    outId[i] = uint32_t(mesh.vertices.size());
    const double* x = rounded[i].data();
    mesh.vertices.push_back({x[0] * gridStep, x[1] * gridStep, x[2] * gridStep});
  }
  std::vector<HalfSpace> triSupport;  // each triangle's oriented support plane
  HalfSpace diagonal = 0xFFFFFFFEu;   // fresh ids for cut diagonals: never equal to a plane
  std::vector<uint32_t> v;
  std::vector<HalfSpace> e;
  for (OutPoly& p : polys) {
    v.assign(p.v.begin(), p.v.end());
    e.assign(p.e.begin(), p.e.end());
    // Consecutive edges on one line but on different planes (a 180-degree "corner"): give them
    // one plane id, so the ear rule below sees the middle vertex as lying on an edge. Exact:
    // v[i+1] lies on e[i-1]'s plane (and on the support), so on the line of edge i-1.
    for (size_t round = 0; round < 2; ++round)
      for (size_t i = 0; i < v.size(); ++i) {
        size_t prev = (i + v.size() - 1) % v.size(), next = (i + 1) % v.size();
        if (e[prev] != e[i] && core.verts.Side(e[prev], rep[v[next]]) == 0) e[i] = e[prev];
      }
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
      mesh.triangles.push_back({outId[v[prev]], outId[v[pick]], outId[v[next]]});
      mesh.triangleMaterial.push_back(p.tag);
      triSupport.push_back(p.support);
      e[prev] = diagonal--;
      v.erase(v.begin() + pick);
      e.erase(e.begin() + pick);
    }
    if (v.size() == 3 && !(e[0] == e[1] && e[1] == e[2])) {
      mesh.triangles.push_back({outId[v[0]], outId[v[1]], outId[v[2]]});
      mesh.triangleMaterial.push_back(p.tag);
      triSupport.push_back(p.support);
    }
  }
  SplitSheets(core.planes, triSupport, &mesh);
  return mesh;
}

}  // namespace bspcsg::kernel
