// Differential property test: random solids combined by random op trees of depth >= 4;
// BSP membership at random points equals the boolean combination of exact per-input
// point-in-solid tests (ray parity on the snapped grid meshes with exact orientation).
#include <gtest/gtest.h>

#include <functional>
#include <random>
#include <cstdio>
#include <map>
#include <cstdlib>
#include <string>

#include "bspcsg/kernel.h"
#include "shapes.h"

using namespace bspcsg;
using namespace bspcsg::testing;

namespace {
using I128 = __int128;
using G = std::array<int64_t, 3>;

int Orient(const G& a, const G& b, const G& c, const G& d) {
  I128 ax = b[0] - a[0], ay = b[1] - a[1], az = b[2] - a[2];
  I128 bx = c[0] - a[0], by = c[1] - a[1], bz = c[2] - a[2];
  I128 cx = d[0] - a[0], cy = d[1] - a[1], cz = d[2] - a[2];
  I128 v = ax * (by * cz - bz * cy) - ay * (bx * cz - bz * cx) + az * (bx * cy - by * cx);
  return (v > 0) - (v < 0);
}

struct GridMesh {
  std::vector<std::array<G, 3>> tris;
};

GridMesh Snap(const Kernel& k, const PolyMesh& m) {
  GridMesh g;
  for (const auto& f : m.faces)
    for (size_t i = 2; i < f.size(); ++i)
      g.tris.push_back({k.ToGrid(m.vertices[f[0]]), k.ToGrid(m.vertices[f[i - 1]]),
                        k.ToGrid(m.vertices[f[i]])});
  return g;
}

bool OnTriangle(const std::array<G, 3>& t, const G& p) {
  if (Orient(t[0], t[1], t[2], p) != 0) return false;
  // Coplanar: inside test by projecting away the dominant axis of the normal.
  I128 n[3];
  I128 u[3], v[3];
  for (int i = 0; i < 3; ++i) u[i] = t[1][i] - t[0][i], v[i] = t[2][i] - t[0][i];
  n[0] = u[1] * v[2] - u[2] * v[1];
  n[1] = u[2] * v[0] - u[0] * v[2];
  n[2] = u[0] * v[1] - u[1] * v[0];
  auto absI = [](I128 x) { return x < 0 ? -x : x; };
  int drop = 0;
  for (int i = 1; i < 3; ++i)
    if (absI(n[i]) > absI(n[drop])) drop = i;
  if (n[drop] == 0) return false;
  int i0 = (drop + 1) % 3, i1 = (drop + 2) % 3;
  auto o2 = [&](const G& a, const G& b, const G& c) {
    I128 w = I128(b[i0] - a[i0]) * (c[i1] - a[i1]) - I128(b[i1] - a[i1]) * (c[i0] - a[i0]);
    return (w > 0) - (w < 0);
  };
  int s0 = o2(t[0], t[1], p), s1 = o2(t[1], t[2], p), s2 = o2(t[2], t[0], p);
  return (s0 >= 0 && s1 >= 0 && s2 >= 0) || (s0 <= 0 && s1 <= 0 && s2 <= 0);
}

// -1 on boundary, 0 outside, 1 inside.
int Inside(const GridMesh& m, const G& p, std::mt19937_64& rng) {
  for (const auto& t : m.tris)
    if (OnTriangle(t, p)) return -1;
  for (int attempt = 0; attempt < 64; ++attempt) {
    std::uniform_int_distribution<int64_t> d(-(1 << 20), 1 << 20);
    G q = {p[0] + d(rng) * 1024, p[1] + d(rng) * 1024, p[2] + d(rng) * 1024};
    int crossings = 0;
    bool degenerate = false;
    for (const auto& t : m.tris) {
      int sp = Orient(t[0], t[1], t[2], p), sq = Orient(t[0], t[1], t[2], q);
      if (sp == 0 || sq == 0) {
        if (sp != sq) {  // the ray meets the triangle's plane exactly at an end: retry
          int e0 = Orient(p, q, t[0], t[1]), e1 = Orient(p, q, t[1], t[2]), e2 = Orient(p, q, t[2], t[0]);
          if ((e0 >= 0 && e1 >= 0 && e2 >= 0) || (e0 <= 0 && e1 <= 0 && e2 <= 0)) degenerate = true;
        }
        continue;
      }
      if (sp == sq) continue;
      int e0 = Orient(p, q, t[0], t[1]), e1 = Orient(p, q, t[1], t[2]), e2 = Orient(p, q, t[2], t[0]);
      if (e0 == 0 || e1 == 0 || e2 == 0) {
        degenerate = true;
        break;
      }
      if (e0 == e1 && e1 == e2) ++crossings;
    }
    if (!degenerate) return crossings & 1;
  }
  ADD_FAILURE() << "ray casting kept hitting degenerate cases";
  return -1;
}

PolyMesh SphereMesh(int rings, int segs) {
  PolyMesh m;
  m.vertices.push_back({0, 0, 1});
  for (int r = 1; r < rings; ++r) {
    double phi = M_PI * r / rings;
    for (int s = 0; s < segs; ++s) {
      double th = 2 * M_PI * s / segs;
      m.vertices.push_back({std::sin(phi) * std::cos(th), std::sin(phi) * std::sin(th), std::cos(phi)});
    }
  }
  m.vertices.push_back({0, 0, -1});
  uint32_t south = uint32_t(m.vertices.size() - 1);
  auto at = [&](int r, int s) { return uint32_t(1 + (r - 1) * segs + (s % segs)); };
  for (int s = 0; s < segs; ++s) m.faces.push_back({0, at(1, s), at(1, s + 1)});
  for (int r = 1; r + 1 < rings; ++r)
    for (int s = 0; s < segs; ++s) {
      m.faces.push_back({at(r, s), at(r + 1, s), at(r + 1, s + 1)});
      m.faces.push_back({at(r, s), at(r + 1, s + 1), at(r, s + 1)});
    }
  for (int s = 0; s < segs; ++s) m.faces.push_back({south, at(rings - 1, s + 1), at(rings - 1, s)});
  return m;
}

PolyMesh Transform(PolyMesh m, double angle, Vec3 axisScale, Vec3 shift) {
  for (auto& v : m.vertices) {
    double x = v[0] * axisScale[0], y = v[1] * axisScale[1], z = v[2] * axisScale[2];
    double c = std::cos(angle), s = std::sin(angle);
    v = {c * x - s * y + shift[0], s * x + c * y + shift[1], z + shift[2]};
  }
  return m;
}

struct Scenario {
  std::vector<PolyMesh> inputs;
  // Op tree as postfix: values >= 0 are inputs, negative are ops (-1 - Op).
  std::vector<int> program;
};

Scenario RandomScenario(std::mt19937_64& rng, int kind) {
  Scenario sc;
  std::uniform_int_distribution<int> q(0, 8);  // coarse lattice: coincident faces on purpose
  auto lat = [&] { return q(rng) * 0.5; };
  int n = 5 + int(rng() % 3);
  for (int i = 0; i < n; ++i) {
    int shape = kind == 0 ? 0 : int(rng() % 4);
    if (shape == 0 || shape == 3) {
      Vec3 a{lat(), lat(), lat()}, b{lat(), lat(), lat()};
      for (int k = 0; k < 3; ++k) {
        if (a[k] > b[k]) std::swap(a[k], b[k]);
        if (a[k] == b[k]) b[k] += 0.5;
      }
      if (shape == 3 && i > 0 && rng() % 2) {  // an exact copy or a sliver of an earlier box
        sc.inputs.push_back(sc.inputs[rng() % sc.inputs.size()]);
        continue;
      }
      sc.inputs.push_back(BoxMesh(a, b));
    } else if (shape == 1) {
      sc.inputs.push_back(OctaMesh({lat(), lat(), lat()}, {0.5 + lat() / 2, 0.5 + lat() / 2, 0.5 + lat() / 2}));
    } else {
      double ang = double(rng() % 1000) / 1000.0 * 6.28;
      sc.inputs.push_back(Transform(SphereMesh(5, 7), ang, {1 + lat() / 4, 1, 0.7 + lat() / 8},
                                    {1 + lat() / 2, 1 + lat() / 2, 1 + lat() / 2}));
    }
  }
  // Random op tree of depth >= 4 over all inputs: left-deep chain with a random nesting.
  std::function<void(int, int)> emit = [&](int lo, int hi) {
    if (lo == hi) {
      sc.program.push_back(lo);
      return;
    }
    int mid = lo + int(rng() % (hi - lo));
    emit(lo, mid);
    emit(mid + 1, hi);
    sc.program.push_back(-1 - int(rng() % 4));
  };
  // Chain shape guarantees depth >= n - 1 >= 4 at least on one side sometimes; force it:
  sc.program.push_back(0);
  for (int i = 1; i < n; ++i) {
    if (i + 1 < n && rng() % 3 == 0) {
      emit(i, i + 1);
      ++i;
    } else {
      sc.program.push_back(i);
    }
    sc.program.push_back(-1 - int(rng() % 4));
  }
  return sc;
}

bool ApplyOp(int op, bool a, bool b) {
  switch (Op(op)) {
    case Op::kUnion: return a || b;
    case Op::kIntersection: return a && b;
    case Op::kDifference: return a && !b;
    case Op::kXor: return a != b;
  }
  return false;
}
}  // namespace

class Differential : public ::testing::TestWithParam<int> {};

TEST_P(Differential, MembershipMatchesReference) {
  const int kind = GetParam();
  std::mt19937_64 rng(1234 + kind);
  const int kScenarios = 20, kPoints = 5000;  // 100,000 points per kind
  int compared = 0, skipped = 0, mismatches = 0;
  for (int s = 0; s < kScenarios; ++s) {
    Scenario sc = RandomScenario(rng, kind);
    std::vector<const PolyMesh*> ptrs;
    for (auto& m : sc.inputs) ptrs.push_back(&m);
    Box box = BoundsOf(ptrs);
    // A coarse grid for box scenes keeps lattice coordinates exact.
    Kernel k(box);
    std::vector<Solid> solids(sc.inputs.size());
    std::vector<GridMesh> grids;
    for (size_t i = 0; i < sc.inputs.size(); ++i) {
      std::string msg;
      ASSERT_EQ(k.FromMesh(sc.inputs[i], uint32_t(i), &solids[i], &msg), Status::kOk) << msg;
      grids.push_back(Snap(k, sc.inputs[i]));
    }
    std::vector<Solid> stack;
    for (int v : sc.program) {
      if (v >= 0) {
        stack.push_back(solids[v]);
      } else {
        Solid b = stack.back();
        stack.pop_back();
        Solid a = stack.back();
        stack.pop_back();
        stack.push_back(k.Boolean(Op(-1 - v), a, b));
      }
    }
    ASSERT_EQ(stack.size(), 1u);
    Solid result = stack[0];
    {  // every result mesh is a closed 2-manifold whose volume is the BSP's IN-cell volume
      TriMesh tm = k.ToMesh(result);
      EdgeReport er = CheckEdges(tm);
      EXPECT_TRUE(er.ClosedManifold())
          << "scenario " << s << ": open " << er.boundaryEdges << " non-manifold "
          << er.nonManifoldEdges << " misoriented " << er.misorientedEdges;
      double mv = SignedVolume(tm), cv = k.CellVolume(result);
      EXPECT_NEAR(mv, cv, 1e-6 * std::max(1.0, std::fabs(cv))) << "scenario " << s;
    }
    G lo = k.ToGrid(box.min), hi = k.ToGrid(box.max);
    for (int i = 0; i < kPoints; ++i) {
      G p;
      for (int a = 0; a < 3; ++a) {
        std::uniform_int_distribution<int64_t> d(lo[a] - 4, hi[a] + 4);
        p[a] = d(rng);
      }
      std::vector<int> in(sc.inputs.size());
      bool onAny = false;
      for (size_t j = 0; j < grids.size(); ++j) {
        in[j] = Inside(grids[j], p, rng);
        onAny |= in[j] < 0;
      }
      if (onAny) {
        ++skipped;
        continue;
      }
      std::vector<bool> st;
      for (int v : sc.program) {
        if (v >= 0) {
          st.push_back(in[v] == 1);
        } else {
          bool b = st.back();
          st.pop_back();
          bool a = st.back();
          st.pop_back();
          st.push_back(ApplyOp(-1 - v, a, b));
        }
      }
      Membership m = k.ClassifyGrid(result, p);
      Membership want = st[0] ? Membership::kInside : Membership::kOutside;
      ++compared;
      if (m != want) {
        if (++mismatches < 5)
          ADD_FAILURE() << "scenario " << s << " point " << p[0] << "," << p[1] << "," << p[2]
                        << " got " << int(m) << " want " << int(want);
      }
    }
  }
  EXPECT_EQ(mismatches, 0);
  EXPECT_GT(compared, 50000) << "skipped " << skipped;
}

PolyMesh ReadObj(const std::string& path) {
  PolyMesh m;
  FILE* f = std::fopen(path.c_str(), "r");
  if (!f) {
    ADD_FAILURE() << "cannot open " << path;
    return m;
  }
  char line[4096];
  while (std::fgets(line, sizeof line, f)) {
    if (line[0] == 'v' && line[1] == ' ') {
      Vec3 v;
      std::sscanf(line + 2, "%lf %lf %lf", &v[0], &v[1], &v[2]);
      m.vertices.push_back(v);
    } else if (line[0] == 'f' && line[1] == ' ') {
      std::vector<uint32_t> face;
      char* p = line + 2;
      while (*p) {
        while (*p == ' ') ++p;
        if (!*p || *p == '\n') break;
        face.push_back(uint32_t(std::strtoul(p, &p, 10) - 1));
        while (*p && *p != ' ') ++p;
      }
      m.faces.push_back(face);
    }
  }
  std::fclose(f);
  return m;
}

TEST(RealMesh, SpotMembershipMatchesRayCasting) {
  PolyMesh spot = ReadObj(std::string(BSPCSG_TEST_DATA) + "/meshes/spot.obj");
  ASSERT_GT(spot.faces.size(), 5000u);
  Kernel k(BoundsOf({&spot}));
  Solid s;
  std::string msg;
  ASSERT_EQ(k.FromMesh(spot, 0, &s, &msg), Status::kOk) << msg;
  GridMesh g = Snap(k, spot);
  std::mt19937_64 rng(7);
  Box box = BoundsOf({&spot});
  G lo = k.ToGrid(box.min), hi = k.ToGrid(box.max);
  int mismatches = 0, compared = 0;
  for (int i = 0; i < 3000; ++i) {
    G p;
    for (int a = 0; a < 3; ++a) p[a] = std::uniform_int_distribution<int64_t>(lo[a], hi[a])(rng);
    int ref = Inside(g, p, rng);
    if (ref < 0) continue;
    ++compared;
    Membership m = k.ClassifyGrid(s, p);
    if ((m == Membership::kInside) != (ref == 1)) ++mismatches;
  }
  EXPECT_EQ(mismatches, 0) << "of " << compared;
}

INSTANTIATE_TEST_SUITE_P(Kinds, Differential, ::testing::Values(0, 1),
                         [](const auto& info) { return info.param == 0 ? "CoincidentBoxes" : "MixedSolids"; });
