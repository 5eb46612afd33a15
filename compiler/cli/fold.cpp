// cli/fold.cpp — DAG → plan of booleans over world-space leaf meshes → one collapsed BSP → mesh.
#include "fold.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <climits>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <cstring>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <queue>
#include <string>
#include <thread>
#include <unordered_map>
#include <vector>

#include "geom/extrude.h"
#include "geom/hull3d.h"
#include "geom/minkowski.h"
#include "geom/ops2d.h"
#include "geom/primitives.h"
#include "geom/resize.h"
#include "io/mesh_check.h"
#include "io/mesh_io.h"

namespace bspcsg::cli {

namespace {
using eval::Mat4;
using eval::Node;
using eval::NodeKind;

double Now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}


double Det3(const Mat4& m) {
  return m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
         m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
         m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
}

PolyMesh Transformed(PolyMesh m, const Mat4& M) {
  for (Vec3& v : m.vertices) {
    Vec3 r;
    for (int i = 0; i < 3; ++i) r[i] = M[i][0] * v[0] + M[i][1] * v[1] + M[i][2] * v[2] + M[i][3];
    v = r;
  }
  if (Det3(M) < 0)
    for (auto& f : m.faces) std::reverse(f.begin(), f.end());
  return m;
}

PolyMesh ToPolyMesh(const TriMesh& t) {
  PolyMesh m;
  m.vertices = t.vertices;
  for (const auto& tri : t.triangles) m.faces.push_back({tri[0], tri[1], tri[2]});
  return m;
}

struct Leaf {
  PolyMesh mesh;
  uint32_t material;
  front::SourceLoc loc;  // the instantiation it came from, for the kernel's errors
};

struct PlanNode {
  enum Kind { kLeaf, kUnion, kIntersection, kDifference } kind;
  int leaf = -1;
  std::vector<int> children;
  // The first (DAG node, material, transform) lowered to this plan node, if any: instances of
  // one DAG node under grid-compatible transforms are built once (see GridMapBetween).
  bool hasOrigin = false;
  uint32_t originNode = 0, originMaterial = 0;
  Mat4 originMatrix{};
};

// ---- folding: exact grid maps between instances ----

// y_i = sign[i] * x[axis[i]] + offset[i] * step: an exact map of the grid (Kernel::Transform).
struct GridMap {
  std::array<int, 3> axis{0, 1, 2}, sign{1, 1, 1};
  std::array<int64_t, 3> offset{0, 0, 0};
};

// Offsets beyond this many steps cannot be inside any grid (coordinates have kGridBits bits);
// the bound keeps the conversion to int64 exact.
constexpr double kMaxGridOffset = 0x1p40;

// A model whose every coordinate is smaller than this in magnitude (cube(1e-318)) would need a
// grid step below the smallest double (the kernel's grid has kGridBits bits): refused with an
// error instead of being handed to the kernel.
constexpr double kMinModelExtent = 0x1p-1000;

// Vertices of all the leaf meshes one fold builds into BSPs (every instance counted; a hull(),
// minkowski() or resize() child is folded on its own, with its own budget). Each vertex costs
// ~1.6 KB and ~12 us (99856 unioned cubes, 8e5 vertices: 9.9 s, 1.3 GB) to ~3.5 KB and ~28 us
// (a 10^6-vertex sphere minus a cube: 28 s, 3.5 GB), so 10^6 bounds a fold to a few GB; 10^6
// unioned cubes (8e6 vertices) would have needed ~13 GB. The same budget as one primitive
// (geom::kMaxPrimitiveVertices).
constexpr double kMaxModelVertices = 1e6;

// a - b, or false when the difference is not exactly representable (TwoSum's error term).
bool ExactDifference(double a, double b, double* out) {
  double s = a - b;
  double bb = s - a;
  double err = (a - (s - bb)) + (-b - bb);
  if (err != 0 || !std::isfinite(s)) return false;
  *out = s;
  return true;
}

// Whether m2 = P m1 + d exactly, with P a signed axis permutation (each row of m2's linear part
// is ± a row of m1's, compared as doubles) and d whole grid steps (computed without rounding).
// Then the instance under m2 is the image of the instance under m1 by y = P x + d.
bool GridMapBetween(const Mat4& m1, const Mat4& m2, double step, GridMap* out) {
  GridMap g;
  bool used[3] = {false, false, false};
  for (int i = 0; i < 3; ++i) {
    int axis = -1, sign = 0;
    for (int j = 0; j < 3 && axis < 0; ++j) {
      if (used[j]) continue;
      for (int sg : {1, -1}) {
        bool same = true;
        for (int k = 0; k < 3; ++k) same = same && m2[i][k] == sg * m1[j][k];
        if (same) {
          axis = j, sign = sg;
          break;
        }
      }
    }
    if (axis < 0) return false;
    used[axis] = true;
    double d;
    if (!ExactDifference(m2[i][3], sign * m1[axis][3], &d)) return false;
    double q = d / step;  // step is a power of two: exact unless it underflows (checked)
    if (q * step != d || std::floor(q) != q || std::fabs(q) > kMaxGridOffset) return false;
    g.axis[i] = axis, g.sign[i] = sign, g.offset[i] = int64_t(q);
  }
  *out = g;
  return true;
}

// ---- folding: tasks ----
// Earlier instances of one DAG node a new instance is compared against (each comparison is a
// few double compares; the cap keeps thousands of distinct rotations from costing n^2).
constexpr size_t kMaxReuseCandidates = 64;

// The plan becomes a DAG of tasks: build a leaf, one binary boolean, or the grid image of another
// task. Each task result lives in its own Kernel (all made from one bounds box: one grid). A task
// takes over the kernel of an operand it alone uses (the larger, by estimate) and imports the
// other; otherwise it starts a fresh kernel. The tasks, their kernels and the order of every
// operation inside each kernel depend only on the plan, never on the number of threads or on
// timing, so the output is byte-identical for every -j.
struct Task {
  // kBooleanN: the fold's output when it is a union or intersection of 3+ parts: Kernel::BooleanN
  // clips each part's boundary against the others' trees, with no merge.
  enum Kind : uint8_t { kBuild, kBoolean, kTransform, kBooleanN } kind = kBuild;
  Op op = Op::kUnion;
  int a = -1, b = -1;  // operand tasks (kTransform: a is the source)
  std::vector<int> parts;  // kBooleanN's operand tasks
  std::vector<int> Operands() const {
    if (kind == kBooleanN) return parts;
    std::vector<int> r;
    for (int o : {a, b})
      if (o >= 0) r.push_back(o);
    return r;
  }
  int leaf = -1;       // kBuild
  int plan = -1;       // kTransform: the plan node to build when the image leaves the grid
  GridMap map;
  int users = 0;    // static count of uses (the fold's output is one)
  bool meshOnly = false;  // the fold's output, used by nothing else: its tree is not merged
  double cost = 0;  // estimated size (source faces), to choose which operand's kernel to keep
};

struct TaskCounts {
  size_t leaves = 0, booleans = 0, reuses = 0, fallbacks = 0;
  void Add(const TaskCounts& o) {
    leaves += o.leaves, booleans += o.booleans, reuses += o.reuses, fallbacks += o.fallbacks;
  }
};

void AddKernelStats(const KernelStats& s, KernelStats* t) {
  t->mergeCalls += s.mergeCalls, t->lpCalls += s.lpCalls, t->lpWitnessHits += s.lpWitnessHits;
  t->lpSolves += s.lpSolves, t->prunedRegions += s.prunedRegions, t->uncertified += s.uncertified;
  t->exactFallbacks += s.exactFallbacks, t->fragments += s.fragments;
  t->separatedBooleans += s.separatedBooleans, t->lazyTrees += s.lazyTrees;
  t->secondsBuild += s.secondsBuild, t->secondsMerge += s.secondsMerge;
  t->secondsBoundary += s.secondsBoundary, t->secondsMesh += s.secondsMesh;
}

// Progress is reported at most this often (and once at the end): enough for a bar.
constexpr auto kProgressInterval = std::chrono::milliseconds(50);

class Executor {
 public:
  // Builds the plan node `plan` inside kernel k without tasks (the fallback of a transform).
  using InlineBuild =
      std::function<bool(Kernel& k, int plan, Solid* out, std::string* error, TaskCounts* counts)>;

  Executor(const std::vector<Task>& tasks, const std::vector<Leaf>& leaves, const Box& box,
           InlineBuild inlineBuild)
      : tasks_(tasks),
        leaves_(leaves),
        box_(box),
        inline_(std::move(inlineBuild)),
        values_(tasks.size()) {
    for (size_t t = 0; t < tasks.size(); ++t) values_[t].remaining = tasks[t].users;
  }

  // Runs every task; false on the first failing task (in task order, whatever the threads).
  bool Run(int jobs, const std::function<void(size_t, size_t)>& progress) {
    size_t n = tasks_.size();
    auto last = std::chrono::steady_clock::now();
    auto report = [&](size_t done, bool force) {
      if (!progress) return;
      auto now = std::chrono::steady_clock::now();
      if (!force && now - last < kProgressInterval) return;
      last = now;
      progress(done, n);
    };
    if (jobs <= 1 || n <= 1) {
      for (size_t t = 0; t < n; ++t) {
        if (!RunTask(int(t))) {
          failed_ = int(t);
          return false;
        }
        report(t + 1, t + 1 == n);
      }
      return true;
    }
    pending_.assign(n, 0);
    dependents_.assign(n, {});
    for (size_t t = 0; t < n; ++t) {
      for (int o : tasks_[t].Operands()) ++pending_[t], dependents_[o].push_back(int(t));
      if (!pending_[t]) ready_.push(int(t));
    }
    std::vector<std::thread> workers;
    for (size_t i = 0; i < std::min(size_t(jobs), n); ++i) workers.emplace_back([this] { Work(); });
    {
      std::unique_lock lock(mu_);
      while (!finished_) {
        cv_.wait_for(lock, kProgressInterval);
        size_t done = done_;
        lock.unlock();
        report(done, false);
        lock.lock();
      }
    }
    for (auto& w : workers) w.join();
    if (failed_ < int(n)) return false;
    report(n, true);
    return true;
  }

  const std::string& Error() const { return values_[failed_].error; }
  int FailedTask() const { return failed_; }
  Kernel& KernelOf(int t) { return *values_[t].kernel; }
  const Solid& SolidOf(int t) const { return values_[t].solid; }
  bool Vanished(int t) const { return values_[t].vanished; }
  TaskCounts Counts() const {
    TaskCounts c;
    for (const Value& v : values_) c.Add(v.counts);
    return c;
  }
  // Summed run time of the tasks, and of the longest chain of dependent ones (the bound on any
  // number of threads).
  double SecondsTasks() const {
    double s = 0;
    for (const Value& v : values_) s += v.seconds;
    return s;
  }
  double SecondsChain(int t) const { return values_[t].chain; }
  // Kernel statistics summed over every kernel (live ones included).
  KernelStats Stats() {
    KernelStats s = freed_;
    for (Value& v : values_)
      if (v.kernel) AddKernelStats(v.kernel->Stats(), &s);
    return s;
  }

 private:
  struct Value {
    std::unique_ptr<Kernel> kernel;
    Solid solid;
    int remaining = 0;     // uses not yet served
    std::mutex importing;  // imports from one kernel are serialised (kernels are not thread-safe)
    std::string error;
    bool vanished = false;  // a build task whose leaf mesh snapped to nothing on the grid
    TaskCounts counts;
    double seconds = 0;  // this task's run time
    double chain = 0;    // the longest chain of dependent tasks ending with this one
  };

  void Work() {
    std::unique_lock lock(mu_);
    for (;;) {
      cv_.wait(lock, [&] { return !ready_.empty() || finished_; });
      if (finished_) return;
      int t = ready_.top();
      ready_.pop();
      if (t < failed_) {  // after a failure, only earlier tasks still run (to find the first)
        ++running_;
        lock.unlock();
        bool ok = RunTask(t);
        lock.lock();
        --running_;
        ++done_;
        if (!ok) {
          failed_ = std::min(failed_, t);
        } else {
          for (int u : dependents_[t])
            if (--pending_[u] == 0) ready_.push(u);
        }
      }
      if (ready_.empty() && running_ == 0) finished_ = true;
      cv_.notify_all();
    }
  }

  // The operand's kernel, when this task is its only user: the task keeps building in it.
  bool Owns(int operand) const { return tasks_[operand].users == 1; }
  // The operand whose kernel task T keeps: the largest (the first of equals) it alone uses;
  // -1 for none. (An operand used twice by T is not owned.)
  int Kept(const Task& T) const {
    int keep = -1;
    for (int o : T.Operands())
      if (Owns(o) && (keep < 0 || tasks_[o].cost > tasks_[keep].cost)) keep = o;
    return keep;
  }

  // Operand o's solid inside kernel k (k is o's own kernel when `owned`).
  bool Bring(Kernel& k, int o, bool owned, Solid* out) {
    Value& v = values_[o];
    if (owned) {
      *out = v.solid;
      return true;
    }
    std::lock_guard lock(v.importing);
    // An unbuilt mesh solid with one user moves as its faces (its tree, if ever needed, is
    // built in k); with several users its tree is built once here and copied to each.
    return k.Import(*v.kernel, v.solid, out, tasks_[o].users > 1);
  }

  // One use of operand o is over; the last one frees its kernel.
  void Release(int o) {
    std::lock_guard lock(mu_);
    Value& v = values_[o];
    if (--v.remaining > 0) return;
    if (v.kernel) {
      AddKernelStats(v.kernel->Stats(), &freed_);
      v.kernel.reset();
    }
    v.solid = Solid();
  }

  std::unique_ptr<Kernel> KernelFor(int owned) {
    if (owned >= 0) return std::move(values_[owned].kernel);
    return std::make_unique<Kernel>(box_);
  }

  bool RunTask(int t) {
    double t0 = Now();
    bool ok = RunTaskTimed(t);
    Value& v = values_[t];
    v.seconds = Now() - t0;
    v.chain = v.seconds;
    for (int o : tasks_[t].Operands()) v.chain = std::max(v.chain, v.seconds + values_[o].chain);
    return ok;
  }

  bool RunTaskTimed(int t) {
    const Task& T = tasks_[t];
    Value& out = values_[t];
    if (T.kind == Task::kBuild) {
      out.kernel = std::make_unique<Kernel>(box_);
      const Leaf& l = leaves_[T.leaf];
      std::string msg;
      Status st = out.kernel->FromMesh(l.mesh, l.material, &out.solid, &msg);
      if (st != Status::kOk) {
        out.error = "geometry error: " + msg;
        return false;
      }
      ++out.counts.leaves;
      out.vanished = out.solid.IsEmpty() && !l.mesh.faces.empty();
      return true;
    }
    if (T.kind == Task::kTransform) {
      bool owned = Owns(T.a);
      out.kernel = KernelFor(owned ? T.a : -1);
      Solid src;
      bool ok = Bring(*out.kernel, T.a, owned, &src);
      Release(T.a);
      if (!ok) {
        out.error = "internal error: a solid could not be imported";
        return false;
      }
      if (out.kernel->Transform(src, T.map.axis, T.map.sign, T.map.offset, &out.solid)) {
        ++out.counts.reuses;
        return true;
      }
      ++out.counts.fallbacks;  // the image leaves the grid: build this instance itself
      return inline_(*out.kernel, T.plan, &out.solid, &out.error, &out.counts);
    }
    if (T.kind == Task::kBooleanN) {
      // Every part in one kernel: that of the largest part this task alone uses.
      const int keep = Kept(T);
      out.kernel = KernelFor(keep);
      std::vector<Solid> solids(T.parts.size());
      bool ok = true;
      for (size_t i = 0; i < T.parts.size(); ++i)
        ok = Bring(*out.kernel, T.parts[i], T.parts[i] == keep, &solids[i]) && ok;
      for (int o : T.parts) Release(o);
      if (!ok) {
        out.error = "internal error: a solid could not be imported";
        return false;
      }
      out.solid = out.kernel->BooleanN(T.op, solids);
      out.counts.booleans += T.parts.size() - 1;
      return true;
    }
    // A boolean: keep the kernel of the larger operand this task alone uses.
    const int keep = Kept(T);
    out.kernel = KernelFor(keep);
    Solid sa, sb;
    bool ok = Bring(*out.kernel, T.a, keep == T.a, &sa);
    ok = Bring(*out.kernel, T.b, keep == T.b, &sb) && ok;
    Release(T.a);
    Release(T.b);
    if (!ok) {
      out.error = "internal error: a solid could not be imported";
      return false;
    }
    out.solid = out.kernel->Boolean(T.op, sa, sb,
                                    T.meshOnly ? ResultTree::kOnDemand : ResultTree::kMerged);
    ++out.counts.booleans;
    return true;
  }

  const std::vector<Task>& tasks_;
  const std::vector<Leaf>& leaves_;
  Box box_;
  InlineBuild inline_;
  std::vector<Value> values_;
  KernelStats freed_;  // statistics of kernels already freed

  std::mutex mu_;  // guards everything below, and Value::remaining
  std::condition_variable cv_;
  std::vector<int> pending_;  // operands not yet done
  std::vector<std::vector<int>> dependents_;
  std::priority_queue<int, std::vector<int>, std::greater<int>> ready_;  // lowest task first
  size_t done_ = 0;
  int running_ = 0;
  int failed_ = INT_MAX;
  bool finished_ = false;
};

constexpr int kEmpty = -1;  // plan index of the empty set

class Folder {
 public:
  std::vector<Leaf> leaves;
  std::vector<PlanNode> plan;
  std::vector<Color> palette{Color{}};
  std::string error;
  front::SourceLoc errorLoc;
  std::vector<std::pair<front::SourceLoc, std::string>> warnings;
  const Node* current = nullptr;  // the node being lowered, for error locations

  uint32_t MaterialOf(const std::array<double, 4>& rgba) {
    Color c;
    c.r = float(rgba[0]), c.g = float(rgba[1]), c.b = float(rgba[2]), c.a = float(rgba[3]);
    for (size_t i = 0; i < palette.size(); ++i)
      if (palette[i] == c) return uint32_t(i);
    palette.push_back(c);
    return uint32_t(palette.size() - 1);
  }

  double leafVertices = 0;  // of every leaf so far, against kMaxModelVertices
  int AddLeaf(PolyMesh mesh, uint32_t material) {
    if (mesh.faces.empty()) return kEmpty;
    leafVertices += double(mesh.vertices.size());
    if (leafVertices > kMaxModelVertices) {  // Lower3 stops at the error
      char msg[200];
      snprintf(msg, sizeof msg,
               "the model has too many vertices to fold: more than %g in its meshes so far "
               "(limit kMaxModelVertices = %g)",
               leafVertices, kMaxModelVertices);
      Fail(msg);
      return kEmpty;
    }
    leaves.push_back({std::move(mesh), material, current ? current->loc : front::SourceLoc()});
    plan.push_back({PlanNode::kLeaf, int(leaves.size() - 1), {}});
    return int(plan.size() - 1);
  }
  int AddOp(PlanNode::Kind kind, std::vector<int> children) {
    if (kind == PlanNode::kUnion) {
      std::vector<int> kept;
      for (int c : children)
        if (c != kEmpty) kept.push_back(c);
      children.swap(kept);
      if (children.empty()) return kEmpty;
      if (children.size() == 1) return children[0];
    } else if (kind == PlanNode::kIntersection) {
      for (int c : children)
        if (c == kEmpty) return kEmpty;
      if (children.size() == 1) return children[0];
    } else if (kind == PlanNode::kDifference) {
      if (children.empty() || children[0] == kEmpty) return kEmpty;
      std::vector<int> kept = {children[0]};
      for (size_t i = 1; i < children.size(); ++i)
        if (children[i] != kEmpty) kept.push_back(children[i]);
      children.swap(kept);
      if (children.size() == 1) return children[0];
    }
    plan.push_back({kind, -1, std::move(children)});
    return int(plan.size() - 1);
  }

  bool Fail(const std::string& message) {
    if (error.empty()) {
      error = message;
      if (current) errorLoc = current->loc;
    }
    return false;
  }
  bool Adopt(const Folder& sub) {  // an error of a sub-fold, with its location
    if (error.empty()) error = sub.error, errorLoc = sub.errorLoc;
    return false;
  }

  // ---- 2D ----
  bool Lower2(const Node& n, geom::Polygon2d* out) {
    const Node* saved = current;
    current = &n;
    bool ok = Lower2At(n, out);
    current = saved;
    return ok;
  }
  bool Lower2At(const Node& n, geom::Polygon2d* out) {
    auto take = [&](auto result) {
      if (!result.Ok()) return Fail(std::string(eval::NodeKindName(n.kind)) + ": " + result.error);
      *out = std::move(result.value);
      return true;
    };
    const auto& P = n.params;
    geom::FragmentParams fp{P.frag.fn, P.frag.fs, P.frag.fa};
    switch (n.kind) {
      case NodeKind::kSquare:
        return take(geom::Square({P.size[0], P.size[1]}, P.center));
      case NodeKind::kCircle:
        return take(geom::Circle(P.r, fp));
      case NodeKind::kPolygon: {
        std::vector<geom::Vec2> pts;
        for (const auto& p : P.points) pts.push_back({p[0], p[1]});
        std::optional<std::vector<std::vector<int64_t>>> paths;
        if (P.hasPaths) paths = P.faces;
        return take(geom::Polygon(pts, paths));
      }
      case NodeKind::kMultmatrix: {
        geom::Polygon2d u;
        if (!UnionKids2(n, &u)) return false;
        const Mat4& M = P.matrix;
        geom::Affine2 a{M[0][0], M[0][1], M[0][3], M[1][0], M[1][1], M[1][3]};
        return take(geom::Transform(u, a));
      }
      case NodeKind::kDifference:
      case NodeKind::kIntersection: {
        if (EmptyOperand(n)) return true;
        std::vector<geom::Polygon2d> shapes;
        if (!Kids2(n, &shapes)) return false;
        if (shapes.empty()) return true;
        return take(geom::Boolean2d(
            n.kind == NodeKind::kDifference ? geom::Op2d::kDifference : geom::Op2d::kIntersection,
            shapes));
      }
      case NodeKind::kHull: {
        std::vector<geom::Polygon2d> shapes;
        if (!Kids2(n, &shapes)) return false;
        return take(geom::Hull2d(shapes));
      }
      case NodeKind::kOffset: {
        geom::Polygon2d u;
        if (!UnionKids2(n, &u)) return false;
        geom::OffsetParams op;
        op.amount = P.r;
        op.round = !P.offsetDelta;
        op.chamfer = P.chamfer;
        op.fp = fp;
        return take(geom::Offset(u, op));
      }
      case NodeKind::kProjection: {
        TriMesh t;
        if (!SubFold(n, &t)) return false;
        return take(geom::Projection(ToPolyMesh(t), P.cut));
      }
      case NodeKind::kResize: {
        geom::Polygon2d u;
        if (!UnionKids2(n, &u)) return false;
        double lo[2] = {1e300, 1e300}, hi[2] = {-1e300, -1e300};
        for (const auto& o : u.outlines)
          for (const auto& v : o.vertices)
            for (int k = 0; k < 2; ++k)
              lo[k] = std::min(lo[k], v[k]), hi[k] = std::max(hi[k], v[k]);
        if (u.outlines.empty()) return true;
        auto s = geom::ResizeScale({hi[0] - lo[0], hi[1] - lo[1], 0}, P.newsize, P.autosize, 2);
        if (!s.Ok()) return Fail("resize: " + s.error);
        return take(geom::Transform(u, geom::Affine2{s.value[0], 0, 0, 0, s.value[1], 0}));
      }
      case NodeKind::kMinkowski: {  // OpenSCAD's ClipperUtils::applyMinkowski (geom/ops2d)
        std::vector<geom::Polygon2d> shapes;
        if (!Kids2(n, &shapes)) return false;
        return take(geom::Minkowski2d(shapes));
      }
      case NodeKind::kImport:
        return Fail("import(): 2D formats are not supported ('" + P.file + "')");
      default:
        return UnionKids2(n, out);  // group, union, render, color, root
    }
  }

  // The 2D children (not background) of n, lowered.
  // OpenSCAD 2021.01 gives an intersection with an empty operand, and a difference whose
  // first operand is empty, an empty result. Beside empty shapes, an empty group (a for() over
  // nothing, union() {}, a module that made nothing) is such an operand, and so is a child of
  // the other dimension (ignored, with a render warning, as an empty operand).
  static bool EmptyOperand(const Node& n) {
    for (const Node* c : n.children) {
      if (c->Background()) continue;
      if (n.kind == NodeKind::kDifference) return c->dim == 0;
      if (c->dim != n.dim) return true;
    }
    return false;
  }

  bool Kids2(const Node& n, std::vector<geom::Polygon2d>* shapes) {
    for (const Node* c : n.children) {
      if (c->Background() || c->dim != 2) continue;
      geom::Polygon2d p;
      if (!Lower2(*c, &p)) return false;
      shapes->push_back(std::move(p));
    }
    return true;
  }

  bool UnionKids2(const Node& n, geom::Polygon2d* out) {
    std::vector<geom::Polygon2d> shapes;
    if (!Kids2(n, &shapes)) return false;
    if (shapes.empty()) return true;
    if (shapes.size() == 1) {
      *out = std::move(shapes[0]);
      return true;
    }
    auto r = geom::Boolean2d(geom::Op2d::kUnion, shapes);
    if (!r.Ok()) return Fail("union: " + r.error);
    *out = std::move(r.value);
    return true;
  }

  // ---- 3D ----
  struct MemoKey {
    uint32_t node;
    uint32_t material;
    Mat4 m;
    bool operator<(const MemoKey& o) const {
      if (node != o.node) return node < o.node;
      if (material != o.material) return material < o.material;
      return std::memcmp(&m, &o.m, sizeof m) < 0;
    }
  };
  std::map<MemoKey, int> memo;

  // Returns the plan index (kEmpty for nothing); false on error.
  bool Lower3(const Node& n, const Mat4& M, uint32_t material, int* out) {
    MemoKey key{n.id, material, M};
    auto it = memo.find(key);
    if (it != memo.end()) {
      *out = it->second;
      return true;
    }
    const Node* saved = current;
    current = &n;
    bool ok = Lower3Uncached(n, M, material, out) && error.empty();
    current = saved;
    if (!ok) return false;
    memo.emplace(key, *out);
    if (*out != kEmpty && !plan[*out].hasOrigin) {
      PlanNode& p = plan[*out];
      p.hasOrigin = true, p.originNode = n.id, p.originMaterial = material, p.originMatrix = M;
    }
    return true;
  }

  bool Kids3(const Node& n, const Mat4& M, uint32_t material, std::vector<int>* out) {
    for (const Node* c : n.children) {
      if (c->Background() || c->dim != 3) continue;
      int r;
      if (!Lower3(*c, M, material, &r)) return false;
      out->push_back(r);
    }
    return true;
  }

  bool LeafOf(geom::Result<PolyMesh> r, const Node& n, const Mat4& M, uint32_t material, int* out) {
    if (!r.Ok()) return Fail(std::string(eval::NodeKindName(n.kind)) + ": " + r.error);
    *out = AddLeaf(Transformed(std::move(r.value), M), material);
    return true;
  }

  bool Lower3Uncached(const Node& n, const Mat4& M, uint32_t material, int* out) {
    *out = kEmpty;
    const auto& P = n.params;
    geom::FragmentParams fp{P.frag.fn, P.frag.fs, P.frag.fa};
    switch (n.kind) {
      case NodeKind::kCube:
        return LeafOf(geom::Cube(P.size, P.center), n, M, material, out);
      case NodeKind::kSphere:
        return LeafOf(geom::Sphere(P.r, fp), n, M, material, out);
      case NodeKind::kCylinder:
        return LeafOf(geom::Cylinder(P.h, P.r1, P.r2, P.center, fp), n, M, material, out);
      case NodeKind::kPolyhedron: {
        std::vector<Vec3> pts(P.points.begin(), P.points.end());
        return LeafOf(geom::Polyhedron(pts, P.faces), n, M, material, out);
      }
      case NodeKind::kImport: {
        PolyMesh m;
        std::string err, warning;
        if (!io::ReadClosedMesh(P.file, &m, &err, &warning)) return Fail(err);
        if (P.importScale != 1)
          for (auto& v : m.vertices)
            for (double& x : v) x *= P.importScale;
        *out = AddLeaf(Transformed(std::move(m), M), material);
        return true;
      }
      case NodeKind::kLinearExtrude:
      case NodeKind::kRotateExtrude: {
        geom::Polygon2d shape;
        if (!UnionKids2(n, &shape)) return false;
        if (shape.Empty()) return true;
        if (n.kind == NodeKind::kLinearExtrude) {
          geom::LinearExtrudeParams lp;
          lp.height = P.height, lp.center = P.center, lp.twist = P.twist;
          lp.slices = P.hasSlices ? int(P.slices) : 0;
          lp.scaleX = P.scale2[0], lp.scaleY = P.scale2[1];
          lp.fp = fp;
          return LeafOf(geom::LinearExtrude(shape, lp), n, M, material, out);
        }
        geom::RotateExtrudeParams rp;
        rp.angle = P.angle;
        rp.fp = fp;
        return LeafOf(geom::RotateExtrude(shape, rp), n, M, material, out);
      }
      case NodeKind::kMultmatrix: {
        std::vector<int> kids;
        if (!Kids3(n, eval::Mul4(M, P.matrix), material, &kids)) return false;
        *out = AddOp(PlanNode::kUnion, kids);
        return true;
      }
      case NodeKind::kColor: {
        uint32_t mat = P.rgba[0] < 0 ? material : MaterialOf(P.rgba);
        std::vector<int> kids;
        if (!Kids3(n, M, mat, &kids)) return false;
        *out = AddOp(PlanNode::kUnion, kids);
        return true;
      }
      case NodeKind::kDifference:
      case NodeKind::kIntersection: {
        if (EmptyOperand(n)) return true;
        std::vector<int> kids;
        if (!Kids3(n, M, material, &kids)) return false;
        if (kids.empty()) return true;
        *out =
            AddOp(n.kind == NodeKind::kDifference ? PlanNode::kDifference : PlanNode::kIntersection,
                  kids);
        return true;
      }
      case NodeKind::kHull: {
        // Hull of the children's vertices, in world space (hull commutes with affine maps).
        // The children's leaves only give points (they are never built into BSPs): not
        // charged against kMaxModelVertices, the hull is (Hull3D of 5e5 points on a sphere:
        // 11 s). Each child leaf is still within the budget when it is made.
        double before = leafVertices;
        std::vector<int> kids;
        if (!Kids3(n, M, material, &kids)) return false;
        leafVertices = before;
        std::vector<Vec3> pts;
        for (int k : kids) CollectPoints(k, &pts);
        if (pts.empty()) return true;
        auto h = geom::Hull3D(pts);
        if (!h.Ok()) return Fail("hull: " + h.error);
        *out = AddLeaf(std::move(h.value), material);
        return true;
      }
      case NodeKind::kMinkowski: {
        std::vector<PolyMesh> operands;
        for (const Node* c : n.children) {
          if (c->Background() || c->dim != 3) continue;
          TriMesh t;
          if (!SubFoldNode(*c, &t)) return false;
          if (t.triangles.empty()) continue;
          operands.push_back(ToPolyMesh(t));
        }
        if (operands.empty()) return true;
        std::vector<int> pieces;
        PolyMesh acc = operands[0];
        for (size_t i = 1; i < operands.size(); ++i) {
          auto r = geom::Minkowski(acc, operands[i]);
          if (!r.Ok()) return Fail("minkowski: " + r.error);
          if (i + 1 == operands.size()) {
            for (auto& piece : r.value) pieces.push_back(AddLeaf(Transformed(piece, M), material));
          } else {
            Folder sub;
            sub.jobs = jobs;
            std::vector<int> subPieces;
            for (auto& piece : r.value) subPieces.push_back(sub.AddLeaf(piece, material));
            int root = sub.AddOp(PlanNode::kUnion, subPieces);
            TriMesh t;
            if (!sub.Run(root, &t)) return Fail(sub.error);
            acc = ToPolyMesh(t);
          }
        }
        if (operands.size() == 1) pieces.push_back(AddLeaf(Transformed(acc, M), material));
        *out = AddOp(PlanNode::kUnion, pieces);
        return true;
      }
      case NodeKind::kResize: {
        Folder probe;
        std::vector<int> kids;
        if (!probe.Kids3(n, eval::Identity4(), material, &kids)) return Adopt(probe);
        std::vector<Vec3> pts;
        for (int k : kids) probe.CollectPoints(k, &pts);
        if (pts.empty()) return true;
        Box b;
        for (auto& p : pts) b.Extend(p);
        auto s = geom::ResizeScale({b.max[0] - b.min[0], b.max[1] - b.min[1], b.max[2] - b.min[2]},
                                   P.newsize, P.autosize, 3);
        if (!s.Ok()) return Fail("resize: " + s.error);
        Mat4 S = eval::Identity4();
        for (int k = 0; k < 3; ++k) S[k][k] = s.value[k];
        std::vector<int> kids2;
        if (!Kids3(n, eval::Mul4(M, S), material, &kids2)) return false;
        *out = AddOp(PlanNode::kUnion, kids2);
        return true;
      }
      default: {  // group, union, render, root, user modules
        std::vector<int> kids;
        if (!Kids3(n, M, material, &kids)) return false;
        *out = AddOp(PlanNode::kUnion, kids);
        return true;
      }
    }
  }

  void CollectPoints(int idx, std::vector<Vec3>* pts) const {
    if (idx == kEmpty) return;
    const PlanNode& p = plan[idx];
    if (p.kind == PlanNode::kLeaf) {
      pts->insert(pts->end(), leaves[p.leaf].mesh.vertices.begin(),
                  leaves[p.leaf].mesh.vertices.end());
      return;
    }
    // Intersections and differences lie inside their first child.
    if (p.kind != PlanNode::kUnion) {
      CollectPoints(p.children[0], pts);
      return;
    }
    for (int c : p.children) CollectPoints(c, pts);
  }

  // A 3D child folded on its own (its own grid), in its local coordinates.
  bool SubFoldNode(const Node& n, TriMesh* out) {
    Folder sub;
    sub.jobs = jobs;
    sub.palette = palette;
    int root;
    if (!sub.Lower3(n, eval::Identity4(), 0, &root)) return Adopt(sub);
    if (!sub.Run(root, out)) return Adopt(sub);
    return true;
  }
  bool SubFold(const Node& n, TriMesh* out) {
    Folder sub;
    sub.jobs = jobs;
    std::vector<int> kids;
    if (!sub.Kids3(n, eval::Identity4(), 0, &kids)) return Adopt(sub);
    int root = sub.AddOp(PlanNode::kUnion, kids);
    if (!sub.Run(root, out)) return Adopt(sub);
    return true;
  }

  // ---- folding ----
  int jobs = 1;
  bool treeSizes = false;  // FoldOptions::treeSizes
  FoldStats stats;
  std::vector<Task> tasks;
  std::vector<int> taskOf;       // plan node → the task computing it (-1: not needed yet)
  std::vector<int> reuseSource;  // plan node → an earlier instance it is the grid image of
  std::vector<GridMap> reuseMap;
  std::vector<double> planCost;  // estimated sizes of the plan nodes (their leaves' faces)

  // Instances of one DAG node (same material) whose transforms differ by a signed axis
  // permutation and whole grid steps are built once; the others are its exact images.
  void PlanReuse(double step) {
    reuseSource.assign(plan.size(), -1);
    reuseMap.assign(plan.size(), GridMap());
    std::map<std::pair<uint32_t, uint32_t>, std::vector<int>> built;  // (node, material) → plans
    for (size_t p = 0; p < plan.size(); ++p) {
      if (!plan[p].hasOrigin) continue;
      auto& list = built[{plan[p].originNode, plan[p].originMaterial}];
      for (int r : list)
        if (GridMapBetween(plan[r].originMatrix, plan[p].originMatrix, step, &reuseMap[p])) {
          reuseSource[p] = r;
          break;
        }
      if (reuseSource[p] < 0 && list.size() < kMaxReuseCandidates) list.push_back(int(p));
    }
  }

  // Plan nodes are made children first, so one pass in index order sees children before parents.
  void PlanCosts() {
    planCost.assign(plan.size(), 0);
    for (size_t p = 0; p < plan.size(); ++p) {
      const PlanNode& n = plan[p];
      if (n.kind == PlanNode::kLeaf) planCost[p] = double(leaves[n.leaf].mesh.faces.size());
      for (int c : n.children) planCost[p] += planCost[c];
    }
  }

  int NewTask(Task t) {
    for (int o : t.Operands()) ++tasks[o].users;
    if (t.kind == Task::kBoolean) t.cost = tasks[t.a].cost + tasks[t.b].cost;
    if (t.kind == Task::kBooleanN)
      for (int o : t.parts) t.cost += tasks[o].cost;
    tasks.push_back(t);
    return int(tasks.size() - 1);
  }

  // The task computing plan node p, made (with its operands, children first) on first use.
  int TaskOf(int p) {
    if (taskOf[p] >= 0) return taskOf[p];
    const PlanNode& n = plan[p];
    Task t;
    int id;
    if (reuseSource[p] >= 0) {
      t.kind = Task::kTransform;
      t.a = TaskOf(reuseSource[p]);
      t.map = reuseMap[p];
      t.plan = p;
      t.cost = tasks[t.a].cost;
      id = NewTask(t);
    } else if (n.kind == PlanNode::kLeaf) {
      t.kind = Task::kBuild;
      t.leaf = n.leaf;
      t.cost = planCost[p];
      id = NewTask(t);
    } else if (n.kind == PlanNode::kDifference) {
      int a = TaskOf(n.children[0]);
      std::vector<int> rest(n.children.begin() + 1, n.children.end());
      int b = Combine(Op::kUnion, Distinct(rest));
      t.kind = Task::kBoolean, t.op = Op::kDifference, t.a = a, t.b = b;
      id = NewTask(t);
    } else {
      id = Combine(n.kind == PlanNode::kUnion ? Op::kUnion : Op::kIntersection,
                   Distinct(n.children));
    }
    taskOf[p] = id;
    return id;
  }

  static std::vector<int> Distinct(const std::vector<int>& v) {  // first occurrences, in order
    std::vector<int> r;
    for (int x : v)
      if (std::find(r.begin(), r.end(), x) == r.end()) r.push_back(x);
    return r;
  }

  // An n-ary union or intersection as a balanced tree of binary tasks, operands in written
  // order. Measured (user seconds, -j 1) against sorting them spatially (k-d splits at the median
  // box centre along the longest axis: neighbours merged first) and striding (even/odd halves:
  // far-apart operands merged first): 64 overlapping off-grid spheres in rows 40.8 / 38.8 /
  // 54.4, the same listed in a scrambled order 28.3 / 47.6 / (sorted, then strided) 37.9, an
  // 8x8 grid of spheres (images) 24.8 / 22.5 / 23.1, 101 drilled blocks 13.7 / 14.2 / 13.3,
  // samples/ 0.73 / 0.70. Written order (usually loop order, so spatially coherent) is never far
  // off and is the robust choice; ToMesh time follows the fragmentation of the boundary, which
  // the order changes more than it changes the merge time.
  int Combine(Op op, const std::vector<int>& parts) {
    if (parts.size() == 1) return TaskOf(parts[0]);
    size_t half = parts.size() / 2;
    Task t;
    t.kind = Task::kBoolean, t.op = op;
    t.a = Combine(op, std::vector<int>(parts.begin(), parts.begin() + half));
    t.b = Combine(op, std::vector<int>(parts.begin() + half, parts.end()));
    return NewTask(t);
  }

  // Plan node p built directly in kernel k, ignoring reuse: the fallback when a grid image
  // leaves the grid (rare: the images of snapped leaves can pass the box by a step).
  bool BuildInline(Kernel& k, int p, std::map<int, Solid>* memo, Solid* out, std::string* error,
                   TaskCounts* counts) const {
    auto it = memo->find(p);
    if (it != memo->end()) {
      *out = it->second;
      return true;
    }
    const PlanNode& n = plan[p];
    Solid r;
    if (n.kind == PlanNode::kLeaf) {
      std::string msg;
      Status st = k.FromMesh(leaves[n.leaf].mesh, leaves[n.leaf].material, &r, &msg);
      if (st != Status::kOk) {
        *error = "geometry error: " + msg;
        return false;
      }
      ++counts->leaves;
    } else {
      std::vector<Solid> kids;
      for (int c : n.children) {
        Solid s;
        if (!BuildInline(k, c, memo, &s, error, counts)) return false;
        kids.push_back(s);
      }
      Op op = n.kind == PlanNode::kIntersection ? Op::kIntersection : Op::kUnion;
      size_t first = n.kind == PlanNode::kDifference ? 1 : 0;
      Solid acc;
      for (size_t i = first; i < kids.size(); ++i) {
        acc = i == first ? kids[i] : k.Boolean(op, acc, kids[i]);
        if (i != first) ++counts->booleans;
      }
      if (n.kind == PlanNode::kDifference) {
        acc = k.Boolean(Op::kDifference, kids[0], acc);
        ++counts->booleans;
      }
      r = acc;
    }
    memo->emplace(p, r);
    *out = r;
    return true;
  }

  // A lone leaf needs no boolean: its (closed) mesh is the result, triangulated. Only when every
  // face is a triangle or strictly convex, so a fan is a valid triangulation.
  bool LoneLeaf(int root, TriMesh* out) {
    const PlanNode& p = plan[root];
    if (p.kind != PlanNode::kLeaf) return false;
    const Leaf& l = leaves[p.leaf];
    for (const auto& f : l.mesh.faces) {
      if (f.size() < 3) return false;
      if (f.size() == 3) continue;
      double n[3] = {0, 0, 0};
      for (size_t i = 0; i < f.size(); ++i) {
        const Vec3& a = l.mesh.vertices[f[i]];
        const Vec3& b = l.mesh.vertices[f[(i + 1) % f.size()]];
        n[0] += (a[1] - b[1]) * (a[2] + b[2]);
        n[1] += (a[2] - b[2]) * (a[0] + b[0]);
        n[2] += (a[0] - b[0]) * (a[1] + b[1]);
      }
      for (size_t i = 0; i < f.size(); ++i) {
        const Vec3& a = l.mesh.vertices[f[i]];
        const Vec3& b = l.mesh.vertices[f[(i + 1) % f.size()]];
        const Vec3& c = l.mesh.vertices[f[(i + 2) % f.size()]];
        double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
        double w[3] = {c[0] - b[0], c[1] - b[1], c[2] - b[2]};
        double t[3] = {u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2],
                       u[0] * w[1] - u[1] * w[0]};
        if (!(t[0] * n[0] + t[1] * n[1] + t[2] * n[2] > 0)) return false;
      }
    }
    *out = Triangulate(l.mesh);
    out->triangleMaterial.assign(out->triangles.size(), l.material);
    out->materials = palette;
    // Drop vertices no face uses (primitives have none; imports may).
    std::vector<uint32_t> remap(out->vertices.size(), UINT32_MAX);
    std::vector<Vec3> used;
    for (auto& t : out->triangles)
      for (uint32_t& v : t) {
        if (remap[v] == UINT32_MAX)
          remap[v] = uint32_t(used.size()), used.push_back(out->vertices[v]);
        v = remap[v];
      }
    out->vertices.swap(used);
    EdgeReport r = CheckEdges(*out);
    if (!r.ClosedManifold()) return false;  // let the kernel rebuild it
    stats.leaves = 1;
    return true;
  }

  bool Run(int root, TriMesh* out, const std::function<void(size_t, size_t)>& progress = {}) {
    *out = TriMesh();
    if (root == kEmpty) return true;
    if (LoneLeaf(root, out)) return true;
    Box box;
    for (const Leaf& l : leaves)
      for (const Vec3& v : l.mesh.vertices) {
        for (double x : v)
          if (!std::isfinite(x)) return Fail("geometry error: non-finite vertex coordinate");
        box.Extend(v);
      }
    double extent = 0;
    for (int k = 0; k < 3; ++k)
      extent = std::max({extent, std::fabs(box.min[k]), std::fabs(box.max[k])});
    if (extent > 0 && extent < kMinModelExtent) {
      char text[160];
      std::snprintf(text, sizeof text,
                    "geometry error: the model is too small: every coordinate is below %g in "
                    "magnitude (limit kMinModelExtent = 2^-1000)",
                    kMinModelExtent);
      return Fail(text);
    }
    double step = Kernel(box).GridStep();  // every task's kernel has this grid
    PlanReuse(step);
    PlanCosts();
    tasks.clear();
    taskOf.assign(plan.size(), -1);
    int top = -1;
    {
      // The output as one n-ary union or intersection of its parts (no merge), when it is one.
      const PlanNode& n = plan[root];
      const std::vector<int> parts = Distinct(n.children);
      if ((n.kind == PlanNode::kUnion || n.kind == PlanNode::kIntersection) && parts.size() > 2 &&
          parts.size() <= Kernel::kMaxNaryOperands && reuseSource[root] < 0) {
        Task t;
        t.kind = Task::kBooleanN;
        t.op = n.kind == PlanNode::kUnion ? Op::kUnion : Op::kIntersection;
        for (int c : parts) t.parts.push_back(TaskOf(c));
        top = taskOf[root] = NewTask(t);
      } else {
        top = TaskOf(root);
      }
    }
    ++tasks[top].users;  // the output
    tasks[top].meshOnly = tasks[top].users == 1;
    Executor exec(tasks, leaves, box,
                  [this](Kernel& k, int p, Solid* s, std::string* error, TaskCounts* counts) {
                    std::map<int, Solid> memo;
                    return BuildInline(k, p, &memo, s, error, counts);
                  });
    if (!exec.Run(jobs, progress)) {
      const Task& t = tasks[size_t(exec.FailedTask())];  // a leaf's mesh: point at its source
      if (error.empty() && t.kind == Task::kBuild) errorLoc = leaves[size_t(t.leaf)].loc;
      return Fail(exec.Error());
    }
    // A leaf with faces whose solid is empty was thinner than the grid step everywhere: say so
    // (once per leaf, in task order, so the messages do not depend on -j).
    std::vector<bool> warned(leaves.size(), false);
    for (size_t t = 0; t < tasks.size(); ++t) {
      if (tasks[t].kind != Task::kBuild || !exec.Vanished(int(t)) || warned[size_t(tasks[t].leaf)])
        continue;
      warned[size_t(tasks[t].leaf)] = true;
      double span = 0;
      for (int k = 0; k < 3; ++k) span = std::max(span, box.max[k] - box.min[k]);
      char buf[200];
      std::snprintf(buf, sizeof buf,
                    "object vanishes: it is thinner than the grid step %g everywhere (one grid "
                    "of 2^%d steps covers the whole model, which is %g wide)",
                    step, Kernel::kGridBits, span);
      const front::SourceLoc& loc = leaves[size_t(tasks[t].leaf)].loc;
      bool repeat = false;  // instances of one DAG node share its location
      for (const auto& w : warnings) repeat |= w.first == loc;
      if (!repeat) warnings.push_back({loc, buf});
    }
    Kernel& kernel = exec.KernelOf(top);
    const Solid& s = exec.SolidOf(top);
    *out = kernel.ToMesh(s);
    out->materials = palette;
    TaskCounts counts = exec.Counts();
    stats.leaves = counts.leaves;
    stats.booleans = counts.booleans;
    if (tasks[size_t(top)].kind == Task::kBooleanN)
      stats.naryParts = tasks[size_t(top)].parts.size();
    stats.transformReuses = counts.reuses;
    stats.transformFallbacks = counts.fallbacks;
    stats.tasks = tasks.size();
    stats.secondsTasks = exec.SecondsTasks();
    stats.secondsCriticalPath = exec.SecondsChain(top);
    if (treeSizes) stats.sizes = kernel.Sizes(s);
    stats.kernel = exec.Stats();
    stats.gridStep = step;
    return true;
  }
};
}  // namespace

FoldResult FoldDag(const eval::Node& root, const FoldOptions& options) {
  FoldResult res;
  Folder f;
  f.jobs = options.jobs > 0 ? options.jobs : int(std::max(1u, std::thread::hardware_concurrency()));
  f.treeSizes = options.treeSizes;
  double t0 = Now();
  if (root.dim == 2) {  // the 2D library only, sanitised as OpenSCAD exports a 2D object
    geom::Polygon2d shape;
    bool ok = f.Lower2(root, &shape);
    if (ok && !shape.sanitized && !shape.Empty()) {
      geom::Result<geom::Polygon2d> clean = geom::Boolean2d(geom::Op2d::kUnion, {shape});
      ok = clean.Ok() || f.Fail(clean.error);
      if (ok) shape = std::move(clean.value);
    }
    if (!ok) {
      res.error = f.error;
      res.errorLoc = f.errorLoc;
      return res;
    }
    res.dim = shape.Empty() ? 0 : 2;
    res.shape = std::move(shape);
    res.stats.secondsLower = Now() - t0;
    return res;
  }
  int top;
  if (!f.Lower3(root, eval::Identity4(), 0, &top)) {
    res.error = f.error;
    res.errorLoc = f.errorLoc;
    return res;
  }
  double t1 = Now();
  if (!f.Run(top, &res.mesh, options.progress)) {
    res.error = f.error;
    res.errorLoc = f.errorLoc;
    return res;
  }
  res.dim = res.mesh.triangles.empty() ? 0 : 3;
  res.warnings = std::move(f.warnings);
  res.stats = f.stats;
  res.stats.secondsLower = t1 - t0;
  res.stats.secondsFold = Now() - t1;
  return res;
}

}  // namespace bspcsg::cli
