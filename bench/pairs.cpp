// bench/pairs.cpp — times read → BSP → merge → boundary → mesh for mesh pairs, per phase.
// Usage: bspcsg_bench_pairs [--reps N] OP A.obj B.obj [tx ty tz [scale [rotz_deg]]] ...
// B is transformed by scale, then rotation about z, then translation.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>
#include <map>

#include "bspcsg/kernel.h"
#include "bspcsg/mesh.h"
#include "io/mesh_io.h"

using namespace bspcsg;

static double Now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

int main(int argc, char** argv) {
  if (argc < 4) {
    std::fprintf(stderr, "usage: %s OP A B [tx ty tz [scale [rotz]]]\n", argv[0]);
    return 2;
  }
  std::string opName = argv[1];
  Op op = opName == "union" ? Op::kUnion
          : opName == "intersection" ? Op::kIntersection
          : opName == "difference" ? Op::kDifference : Op::kXor;
  PolyMesh a, b;
  std::string err;
  double t0 = Now();
  if (!io::ReadMesh(argv[2], &a, &err) || !io::ReadMesh(argv[3], &b, &err)) {
    std::fprintf(stderr, "%s\n", err.c_str());
    return 1;
  }
  double tx = argc > 4 ? atof(argv[4]) : 0, ty = argc > 5 ? atof(argv[5]) : 0,
         tz = argc > 6 ? atof(argv[6]) : 0, sc = argc > 7 ? atof(argv[7]) : 1,
         rz = argc > 8 ? atof(argv[8]) * M_PI / 180 : 0;
  for (auto& v : b.vertices) {
    double x = v[0] * sc, y = v[1] * sc, z = v[2] * sc;
    v = {std::cos(rz) * x - std::sin(rz) * y + tx, std::sin(rz) * x + std::cos(rz) * y + ty, z + tz};
  }
  double tRead = Now() - t0;
  Box box;
  for (auto& v : a.vertices) box.Extend(v);
  for (auto& v : b.vertices) box.Extend(v);
  Kernel k(box);
  Solid sa, sb;
  double t1 = Now();
  if (k.FromMesh(a, 0, &sa, &err) != Status::kOk || k.FromMesh(b, 1, &sb, &err) != Status::kOk) {
    std::fprintf(stderr, "error: %s\n", err.c_str());
    return 1;
  }
  double t2 = Now();
  Solid r = k.Boolean(op, sa, sb);
  double t3 = Now();
  TriMesh m = k.ToMesh(r);
  double t4 = Now();
  EdgeReport rep = CheckEdges(m);
  auto& st = k.Stats();
  SolidSizes za = k.Sizes(sa), zb = k.Sizes(sb), zr = k.Sizes(r);
  std::printf("read %.3f build %.3f merge %.3f boundary %.3f mesh %.3f total %.3f\n", tRead, t2 - t1,
              st.secondsMerge, st.secondsBoundary, t4 - t3, t4 - t0);
  std::printf("A tree %llu/%llu h%u  B tree %llu/%llu h%u  R tree %llu/%llu h%u\n",
              (unsigned long long)za.treeSize, (unsigned long long)za.collapsedSize, za.height,
              (unsigned long long)zb.treeSize, (unsigned long long)zb.collapsedSize, zb.height,
              (unsigned long long)zr.treeSize, (unsigned long long)zr.collapsedSize, zr.height);
  std::printf("lp calls %llu hits %llu solves %llu pruned %llu uncertified %llu merges %llu exact %llu\n",
              (unsigned long long)st.lpCalls, (unsigned long long)st.lpWitnessHits,
              (unsigned long long)st.lpSolves, (unsigned long long)st.prunedRegions,
              (unsigned long long)st.uncertified, (unsigned long long)st.mergeCalls,
              (unsigned long long)st.exactFallbacks);
  std::printf("triangles %zu volume %.9g closed %d (boundary %zu nonmanifold %zu misoriented %zu degenerate %zu)\n",
              m.triangles.size(), SignedVolume(m), rep.ClosedManifold(), rep.boundaryEdges,
              rep.nonManifoldEdges, rep.misorientedEdges, rep.degenerateTriangles);
  if (getenv("EDGEDBG")) {
    std::map<std::pair<uint32_t, uint32_t>, int> cnt;
    for (auto& t : m.triangles)
      for (int i = 0; i < 3; ++i) cnt[{t[i], t[(i + 1) % 3]}]++;
    int shown = 0;
    for (auto& [e, c] : cnt) {
      if (cnt.count({e.second, e.first})) continue;
      if (shown++ > 6) break;
      auto& a = m.vertices[e.first];
      auto& b = m.vertices[e.second];
      std::printf("open %u->%u  (%.17g %.17g %.17g) -> (%.17g %.17g %.17g)\n", e.first, e.second, a[0], a[1], a[2], b[0], b[1], b[2]);
      for (size_t w = 0; w < m.vertices.size(); ++w) {
        auto& x = m.vertices[w];
        double d[3] = {b[0]-a[0], b[1]-a[1], b[2]-a[2]};
        double l2 = d[0]*d[0]+d[1]*d[1]+d[2]*d[2];
        double t = ((x[0]-a[0])*d[0]+(x[1]-a[1])*d[1]+(x[2]-a[2])*d[2])/l2;
        double q[3] = {a[0]+t*d[0]-x[0], a[1]+t*d[1]-x[1], a[2]+t*d[2]-x[2]};
        double dist = std::sqrt(q[0]*q[0]+q[1]*q[1]+q[2]*q[2]);
        if (dist < 1e-6 && t > -0.5 && t < 1.5 && w != e.first && w != e.second) std::printf("    near vertex %zu t=%.6f dist=%.3g\n", w, t, dist);
      }
      // other open edges touching either end
      for (auto& [f, d] : cnt) {
        if (cnt.count({f.second, f.first})) continue;
        if (f.first == e.first || f.second == e.first || f.first == e.second || f.second == e.second)
          std::printf("    touching %u->%u\n", f.first, f.second);
      }
    }
  }
  return 0;
}
