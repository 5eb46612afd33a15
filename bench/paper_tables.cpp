// bench/paper_tables.cpp — reproduces Tables 1 and 2 of Lysenko, D'Souza & Shene, "Improved
// Binary Space Partition Merging": tree sizes with and without collapse (Alg. 1), and the
// merge time of Alg. 2 (kernel::MergeTrees) against the Naylor et al. 1990 baseline
// (naylor.h) on the same input trees. Prints Markdown.
//
// Usage: bspcsg_bench_paper [--reps N] [--small] [--meshes DIR] [--filter TEXT]
//                           [--naylor-budget SECONDS]
//   --reps N           timed runs per algorithm and row; the median is printed (default 5)
//   --small            generated shapes at smoke-test size (no mesh files needed)
//   --meshes DIR       mesh folder (default /work/shared/meshes; generated stand-ins if absent)
//   --filter TEXT      only rows whose name contains TEXT
//   --naylor-budget S  stop repeating the baseline once its runs have used S seconds (default 60;
//                      negative: no baseline at all, e.g. to profile Alg. 2 alone)
// Every rep builds the input trees (untimed) in a fresh core per algorithm, so neither merge
// finds the other's result nodes already in the hash-consed arena.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <fstream>
#include <functional>
#include <string>
#include <thread>
#include <vector>

#include "bench_core.h"
#include "io/mesh_io.h"
#include "naylor.h"

using namespace bspcsg;
using namespace bspcsg::bench;
using kernel::NodeId;

namespace {

// CPU time of this thread: the merges are single-threaded, and on a shared machine wall time
// measures the other jobs (a load of 10 on 2 cores made wall times 5-13x the CPU time).
double Now() {
  timespec t;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

double Median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

struct Options {
  int reps = 5;
  bool small = false;
  std::string meshDir = "/work/shared/meshes";
  std::string filter;
  double naylorBudget = 60;
};

// The meshes of the paper's workloads, each normalised to the unit box at the origin (the
// second operand of a pair is placed relative to the first in the row definitions).
struct Meshes {
  PolyMesh sphere, mushroom, pig, beethoven, bunny, knot, goblet;
  std::string note;  // which files (or generated stand-ins) were used
};

bool Load(const std::string& path, PolyMesh* m) {
  std::string err;
  if (!io::ReadMesh(path, m, &err)) return false;
  Normalize(m, {0, 0, 0}, 1);
  return true;
}

Meshes LoadMeshes(const Options& o) {
  Meshes m;
  m.mushroom = MushroomMesh({0, 0, 0}, 1);
  Normalize(&m.mushroom, {0, 0, 0}, 1);
  const std::string d = o.meshDir + "/";
  bool files = !o.small && Load(d + "sphere.obj", &m.sphere) &&
               Load(d + "spot.obj", &m.beethoven) && Load(d + "pig.off", &m.pig) &&
               Load(d + "bunny_closed_26k.obj", &m.bunny) && Load(d + "knot.off", &m.knot) &&
               Load(d + "goblet.off", &m.goblet);
  if (files) {
    m.note = "meshes from " + o.meshDir +
             ": Sphere = sphere.obj, Pig = pig.off, Bunny = bunny_closed_26k.obj, Knot = knot.off, "
             "Goblet = goblet.off; Beethoven = spot.obj (beethoven_NOT_WATERTIGHT.ply is open); "
             "Mushroom = generated (sphere cap on a cylinder, 36 segments); every mesh "
             "normalised to the unit box";
    return m;
  }
  // Generated stand-ins: same roles, smoke-test sizes.
  const int seg = o.small ? 12 : 32;
  m.sphere = SphereMesh({0, 0, 0}, 0.5, seg, seg / 2);
  m.pig = SphereMesh({0, 0, 0}, 0.5, seg + 4, seg / 2 + 1);
  for (auto& v : m.pig.vertices) v[0] *= 1.0, v[1] *= 0.7, v[2] *= 0.6;
  m.beethoven = TorusMesh({0, 0, 0}, 0.3, 0.18, seg, seg / 2);
  m.bunny = SphereMesh({0, 0, 0}, 0.5, seg + 8, seg / 2 + 3);
  m.knot = TorusMesh({0, 0, 0}, 0.32, 0.15, seg + 6, seg / 2 + 2);
  m.goblet = MushroomMesh({0, 0, -0.5}, 1, seg);
  if (o.small) m.mushroom = MushroomMesh({0, 0, -0.5}, 1, 10);
  m.note = std::string(o.small ? "--small: " : "mesh files not found: ") +
           "generated stand-ins (Sphere, Pig = ellipsoid, Bunny = sphere, Beethoven and Knot = "
           "tori, Goblet and Mushroom = mushrooms)";
  return m;
}

PolyMesh Moved(PolyMesh m, Vec3 t, double s = 1) {
  for (auto& v : m.vertices)
    for (int k = 0; k < 3; ++k) v[k] = v[k] * s + t[k];
  return m;
}

// A Table 2 row: two input trees built in a core (untimed), then one merge.
struct Row {
  std::string name;
  Op op;
  std::vector<const PolyMesh*> meshes;  // for the bounding box
  std::function<std::pair<NodeId, NodeId>(BenchCore&)> build;
  // A repeated operation: the result's size with Alg. 1 off in every operation (each
  // uncollapsed result feeding the next); empty for one operation, where the baseline's count
  // of its own merge is that size.
  std::function<double(BenchCore&)> plainSize = nullptr;
};

Box BoundsOf(const std::vector<const PolyMesh*>& ms) {
  Box b;
  for (auto* m : ms)
    for (auto& v : m->vertices) b.Extend(v);
  return b;
}

// The union of `slabs` boxes, folded left to right with Alg. 2 (deep, like the paper's bars).
NodeId UnionOf(BenchCore& c, const std::vector<PolyMesh>& slabs) {
  NodeId r = kernel::kOut;
  for (const PolyMesh& s : slabs) {
    NodeId t = c.Build(s, Heuristic::kFewestSplits);
    r = kernel::MergeTrees(c.Core(), r, t, kernel::TableOf(Op::kUnion), nullptr);
  }
  return r;
}

struct Result {
  SolidSizes alg2, naylor;
  double uncollapsed = 0;  // result size without collapse (Alg. 1 off)
  double alg2Seconds = 0, naylorSeconds = 0;
  int naylorRuns = 0;
  KernelStats lp;
  NaylorStats clip;
};

Result RunRow(const Row& row, const Options& o) {
  Result r;
  const Box box = BoundsOf(row.meshes);
  std::vector<double> ta, tn;
  double naylorSpent = 0;
  for (int rep = 0; rep < o.reps; ++rep) {
    {
      BenchCore c(box);
      auto [a, b] = row.build(c);
      KernelStats st;
      double t0 = Now();
      NodeId res = kernel::MergeTrees(c.Core(), a, b, kernel::TableOf(row.op), &st);
      ta.push_back(Now() - t0);
      if (rep == 0) r.alg2 = TreeSizes(c.Core(), res), r.lp = st;
    }
    if (o.naylorBudget >= 0 && (rep == 0 || naylorSpent < o.naylorBudget)) {
      BenchCore c(box);
      auto [a, b] = row.build(c);
      NaylorStats st;
      double t0 = Now();
      NodeId res = NaylorMerge(c.Core(), a, b, kernel::TableOf(row.op), &st);
      tn.push_back(Now() - t0);
      naylorSpent += tn.back();
      if (rep == 0)
        r.naylor = TreeSizes(c.Core(), res), r.clip = st, r.uncollapsed = st.uncollapsedSize;
    }
  }
  if (row.plainSize) {
    BenchCore c(box);
    r.uncollapsed = row.plainSize(c);
  }
  r.alg2Seconds = Median(ta);
  r.naylorSeconds = Median(tn);
  r.naylorRuns = int(tn.size());
  return r;
}

std::string CpuModel() {
  std::ifstream f("/proc/cpuinfo");
  std::string line;
  while (std::getline(f, line))
    if (line.rfind("model name", 0) == 0) return line.substr(line.find(':') + 2);
  return "unknown";
}

std::string LoadAverage() {
  std::ifstream f("/proc/loadavg");
  std::string a, b, c;
  f >> a >> b >> c;
  return a + " " + b + " " + c;
}

bool Wanted(const Options& o, const std::string& name) {
  return o.filter.empty() || name.find(o.filter) != std::string::npos;
}

// Table 1 counts partition nodes (a tree of n nodes with leaves has (n - 1) / 2 of them), so a
// convex solid's chain reduces by 0 % as in the paper; collapsed: distinct non-leaf nodes.
double Internal(double withLeaves) { return (withLeaves - 1) / 2; }
double InternalDistinct(const SolidSizes& z) {
  return z.height == 0 ? 0 : double(z.collapsedSize) - 2;  // both leaves are reachable
}

double Percent(double before, double after) {
  return before > 0 ? 100 * (before - after) / before : 0;
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    auto next = [&]() -> std::string {
      if (i + 1 >= argc) {
        std::fprintf(stderr, "bspcsg_bench_paper: error: %s needs a value\n", a.c_str());
        std::exit(2);
      }
      return argv[++i];
    };
    if (a == "--reps")
      o.reps = std::max(1, std::atoi(next().c_str()));
    else if (a == "--small")
      o.small = true;
    else if (a == "--meshes")
      o.meshDir = next();
    else if (a == "--filter")
      o.filter = next();
    else if (a == "--naylor-budget")
      o.naylorBudget = std::atof(next().c_str());
    else {
      std::fprintf(stderr,
                   "usage: bspcsg_bench_paper [--reps N] [--small] [--meshes DIR] [--filter TEXT] "
                   "[--naylor-budget SECONDS]\n");
      return 2;
    }
  }
  Meshes m = LoadMeshes(o);
  // Checkerboard: n thin slabs along z (full in x, y) against n along x (full in y, z). The
  // slabs of the two sets span different y ranges, so no face of one is coplanar with the other.
  const int n = o.small ? 6 : 40;  // the paper: 40 bars each way (6561 nodes in 2-D)
  std::vector<PolyMesh> hSlabs, vSlabs;
  for (int i = 0; i < n; ++i) {
    double z = -1 + 2.0 * (i + 0.25) / n, x = -1 + 2.0 * (i + 0.5) / n;
    hSlabs.push_back(BoxMesh({-1, -1, z}, {1, 1, z + 1.0 / n}));
    vSlabs.push_back(BoxMesh({x, -0.9, -1.1}, {x + 1.0 / n, 0.9, 1.1}));
  }
  const PolyMesh& sphere = m.sphere;
  PolyMesh sphereB = Moved(m.sphere, {0.15, 0.1, 0.2}, 0.9);  // the Beethoven ∩ Sphere sphere
  PolyMesh mushroomP = Moved(m.mushroom, {0.1, 0.05, 0.35}, 0.6);  // mushroom on the pig's back
  PolyMesh knotB = Moved(m.knot, {0.05, 0.05, 0.0}, 0.9);
  PolyMesh gobletB = Moved(m.goblet, {0.1, 0, 0.1}, 0.9);
  PolyMesh beethovenP = Moved(m.beethoven, {0.05, 0.0, 0.15}, 1.0);

  auto pair = [](const PolyMesh& a, const PolyMesh& b, Heuristic h) {
    return [&a, &b, h](BenchCore& c) { return std::make_pair(c.Build(a, h), c.Build(b, h)); };
  };
  std::vector<const PolyMesh*> slabMeshes;
  for (auto& s : hSlabs) slabMeshes.push_back(&s);
  for (auto& s : vSlabs) slabMeshes.push_back(&s);
  const Heuristic kBal = Heuristic::kBalanced, kFew = Heuristic::kFewestSplits;
  std::vector<Row> rows = {
      {"Horizontal Planes ∩ Vertical Planes", Op::kIntersection, slabMeshes,
       [&](BenchCore& c) { return std::make_pair(UnionOf(c, hSlabs), UnionOf(c, vSlabs)); }},
      {"Beethoven ∩ Sphere (Unbalanced)",
       Op::kIntersection,
       {&m.beethoven, &sphereB},
       pair(m.beethoven, sphereB, kFew)},
      {"Beethoven ∩ Sphere (Balanced)",
       Op::kIntersection,
       {&m.beethoven, &sphereB},
       pair(m.beethoven, sphereB, kBal)},
      {"Pig ∪ Mushroom", Op::kUnion, {&m.pig, &mushroomP}, pair(m.pig, mushroomP, kBal)},
      {"Bunny ∩ Knot", Op::kIntersection, {&m.bunny, &knotB}, pair(m.bunny, knotB, kBal)},
      {"Bunny ∩ Knot (kernel default: axis-balanced)",
       Op::kIntersection,
       {&m.bunny, &knotB},
       pair(m.bunny, knotB, Heuristic::kAxisBalanced)},
      {"Beethoven ∩ Goblet",
       Op::kIntersection,
       {&m.beethoven, &gobletB},
       pair(m.beethoven, gobletB, kBal)},
      {"(Pig ∪ Mushroom) ∩ Beethoven",
       Op::kIntersection,
       {&m.pig, &mushroomP, &beethovenP},
       [&](BenchCore& c) {
         NodeId pig = c.Build(m.pig, kBal), mush = c.Build(mushroomP, kBal);
         NodeId u = kernel::MergeTrees(c.Core(), pig, mush, kernel::TableOf(Op::kUnion), nullptr);
         return std::make_pair(u, c.Build(beethovenP, kBal));
       },
       [&](BenchCore& c) {
         PlainTrees t;
         const kernel::NodeArena& arena = c.Core().nodes;
         NodeId pig = t.Expand(arena, c.Build(m.pig, kBal));
         NodeId mush = t.Expand(arena, c.Build(mushroomP, kBal));
         NodeId u = NaylorMergePlain(c.Core(), t, pig, mush, kernel::TableOf(Op::kUnion));
         NodeId bee = t.Expand(arena, c.Build(beethovenP, kBal));
         return t.Size(NaylorMergePlain(c.Core(), t, u, bee, kernel::TableOf(Op::kIntersection)));
       }},
  };

  std::printf("# Tables 1 and 2 of \"Improved BSP Merging\" on bspcsg\n\n");
  std::printf("Machine: %u hardware threads (nproc), CPU %s, load average %s. ",
              std::thread::hardware_concurrency(), CpuModel().c_str(), LoadAverage().c_str());
  std::printf(
      "Times are thread CPU seconds, median of %d reps per algorithm (baseline: fewer "
      "when its runs exceed %.0f s).\n\n",
      o.reps, o.naylorBudget);
  std::printf("Inputs: %s.\n\n", m.note.c_str());

  // Table 1, single meshes: the built tree expanded (no sharing) vs its distinct nodes.
  std::printf("## Table 1: size reduction by collapse (Alg. 1)\n\n");
  std::printf("| Example | No Collapse | Collapsed | %% Reduced |\n|---|---:|---:|---:|\n");
  struct Single {
    const char* name;
    const PolyMesh* mesh;
    Heuristic h;
  };
  const Single singles[] = {
      {"Sphere (Unbalanced)", &sphere, kFew}, {"Sphere (Balanced)", &sphere, kBal},
      {"Mushroom", &m.mushroom, kBal},        {"Pig", &m.pig, kBal},
      {"Beethoven", &m.beethoven, kBal},      {"Bunny", &m.bunny, kBal}};
  for (const Single& s : singles) {
    if (!Wanted(o, s.name)) continue;
    BenchCore c(BoundsOf({s.mesh}));
    SolidSizes z = TreeSizes(c.Core(), c.Build(*s.mesh, s.h));
    double before = Internal(double(z.treeSize)), after = InternalDistinct(z);
    std::printf("| %s | %.0f | %.0f | %.1f %% |\n", s.name, before, after, Percent(before, after));
  }
  std::vector<std::pair<const Row*, Result>> results;
  for (const Row& row : rows)
    if (Wanted(o, row.name)) {
      std::fprintf(stderr, "running %s ...\n", row.name.c_str());
      results.push_back({&row, RunRow(row, o)});
    }
  for (auto& [row, r] : results) {
    if (row->name == rows[0].name || row->name.find("Sphere") != std::string::npos ||
        row->name.find("Goblet") != std::string::npos ||
        row->name.find("default") != std::string::npos)
      continue;  // the paper's Table 1 lists only these three repeated operations
    double before = Internal(r.uncollapsed), after = InternalDistinct(r.alg2);
    std::printf("| %s | %.0f | %.0f | %.1f %% |\n", row->name.c_str(), before, after,
                Percent(before, after));
  }
  std::printf(
      "\nPartition (non-leaf) nodes. No Collapse: for a single mesh, the built tree with "
      "every shared subtree expanded; for an operation, the merge result built without "
      "Alg. 1 (no make(h, X, X) = X, no sharing), counted during the baseline merge; for the "
      "repeated operation, Alg. 1 is off in both operations (the union's uncollapsed result is "
      "the intersection's operand). Collapsed: distinct partition nodes of Alg. 2's "
      "result.\n\n");

  std::printf("## Table 2: Alg. 2 vs the Naylor et al. 1990 merge (merge time only)\n\n");
  std::printf(
      "| Benchmark | Result Size | Collapsed | Result Height | Naylor Time (s) | Alg. 2 Time (s) | "
      "Speedup | Alg. 2 − baseline nodes | LP calls (witness hits, uncertified) | Baseline clips "
      "|\n");
  std::printf("|---|---:|---:|---:|---:|---:|---:|---|---:|---:|\n");
  for (auto& [row, r] : results) {
    long long extra = (long long)r.alg2.collapsedSize - (long long)r.naylor.collapsedSize;
    std::printf(
        "| %s | %.0f | %llu | %u | %.4f | %.4f | %.1f× | %+lld | %llu (%llu, %llu) | %llu |\n",
        row->name.c_str(), r.uncollapsed, (unsigned long long)r.alg2.collapsedSize, r.alg2.height,
        r.naylorSeconds, r.alg2Seconds, r.alg2Seconds > 0 ? r.naylorSeconds / r.alg2Seconds : 0.0,
        extra, (unsigned long long)r.lp.lpCalls, (unsigned long long)r.lp.lpWitnessHits,
        (unsigned long long)r.lp.uncertified, (unsigned long long)r.clip.clips);
  }
  std::printf(
      "\nResult Size: nodes of the uncollapsed result (as the paper's Table 2); Collapsed: "
      "distinct nodes of Alg. 2's result (leaves included). Alg. 2 − baseline nodes: distinct "
      "nodes Alg. 2 keeps beyond the exact baseline (regions the LP could not certify empty; "
      "they cost size only). Baseline runs per row: ");
  for (auto& [row, r] : results) std::printf("%d ", r.naylorRuns);
  std::printf("\n");
  return 0;
}
