// cli/fold.cpp — DAG → plan of booleans over world-space leaf meshes → one collapsed BSP → mesh.
#include "fold.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <map>
#include <memory>
#include <string>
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
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

Mat4 Mul(const Mat4& a, const Mat4& b) {
  Mat4 r{};
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) {
      double s = 0;
      for (int k = 0; k < 4; ++k) s += a[i][k] * b[k][j];
      r[i][j] = s;
    }
  return r;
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
};

struct PlanNode {
  enum Kind { kLeaf, kUnion, kIntersection, kDifference } kind;
  int leaf = -1;
  std::vector<int> children;
};

constexpr int kEmpty = -1;  // plan index of the empty set

class Folder {
 public:
  std::vector<Leaf> leaves;
  std::vector<PlanNode> plan;
  std::vector<Color> palette{Color{}};
  std::string error;
  front::SourceLoc errorLoc;
  const Node* current = nullptr;  // the node being lowered, for error locations

  uint32_t MaterialOf(const std::array<double, 4>& rgba) {
    Color c;
    c.r = float(rgba[0]), c.g = float(rgba[1]), c.b = float(rgba[2]), c.a = float(rgba[3]);
    for (size_t i = 0; i < palette.size(); ++i)
      if (palette[i] == c) return uint32_t(i);
    palette.push_back(c);
    return uint32_t(palette.size() - 1);
  }

  int AddLeaf(PolyMesh mesh, uint32_t material) {
    if (mesh.faces.empty()) return kEmpty;
    leaves.push_back({std::move(mesh), material});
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
      case NodeKind::kSquare: return take(geom::Square({P.size[0], P.size[1]}, P.center));
      case NodeKind::kCircle: return take(geom::Circle(P.r, fp));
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
        std::vector<geom::Polygon2d> shapes;
        if (!Kids2(n, &shapes)) return false;
        if (shapes.empty()) return true;
        return take(geom::Boolean2d(n.kind == NodeKind::kDifference ? geom::Op2d::kDifference
                                                                     : geom::Op2d::kIntersection,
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
            for (int k = 0; k < 2; ++k) lo[k] = std::min(lo[k], v[k]), hi[k] = std::max(hi[k], v[k]);
        if (u.outlines.empty()) return true;
        auto s = geom::ResizeScale({hi[0] - lo[0], hi[1] - lo[1], 0}, P.newsize, P.autosize, 2);
        if (!s.Ok()) return Fail("resize: " + s.error);
        return take(geom::Transform(u, geom::Affine2{s.value[0], 0, 0, 0, s.value[1], 0}));
      }
      case NodeKind::kMinkowski: return Fail("minkowski() of 2D shapes is not supported");
      case NodeKind::kImport: return Fail("import(): 2D formats are not supported ('" + P.file + "')");
      default: return UnionKids2(n, out);  // group, union, render, color, root
    }
  }

  // The 2D children (not background) of n, lowered.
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
    bool ok = Lower3Uncached(n, M, material, out);
    current = saved;
    if (ok) memo.emplace(key, *out);
    return ok;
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

  bool LeafOf(geom::Result<PolyMesh> r, const Node& n, const Mat4& M, uint32_t material,
              int* out) {
    if (!r.Ok()) return Fail(std::string(eval::NodeKindName(n.kind)) + ": " + r.error);
    *out = AddLeaf(Transformed(std::move(r.value), M), material);
    return true;
  }

  bool Lower3Uncached(const Node& n, const Mat4& M, uint32_t material, int* out) {
    *out = kEmpty;
    const auto& P = n.params;
    geom::FragmentParams fp{P.frag.fn, P.frag.fs, P.frag.fa};
    switch (n.kind) {
      case NodeKind::kCube: return LeafOf(geom::Cube(P.size, P.center), n, M, material, out);
      case NodeKind::kSphere: return LeafOf(geom::Sphere(P.r, fp), n, M, material, out);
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
        if (!Kids3(n, Mul(M, P.matrix), material, &kids)) return false;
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
        std::vector<int> kids;
        if (!Kids3(n, M, material, &kids)) return false;
        if (kids.empty()) return true;
        *out = AddOp(n.kind == NodeKind::kDifference ? PlanNode::kDifference
                                                     : PlanNode::kIntersection,
                     kids);
        return true;
      }
      case NodeKind::kHull: {
        // Hull of the children's vertices, in world space (hull commutes with affine maps).
        std::vector<int> kids;
        if (!Kids3(n, M, material, &kids)) return false;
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
        if (!Kids3(n, Mul(M, S), material, &kids2)) return false;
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
      pts->insert(pts->end(), leaves[p.leaf].mesh.vertices.begin(), leaves[p.leaf].mesh.vertices.end());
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
    sub.palette = palette;
    int root;
    if (!sub.Lower3(n, eval::Identity4(), 0, &root)) return Adopt(sub);
    if (!sub.Run(root, out)) return Adopt(sub);
    return true;
  }
  bool SubFold(const Node& n, TriMesh* out) {
    Folder sub;
    std::vector<int> kids;
    if (!sub.Kids3(n, eval::Identity4(), 0, &kids)) return Adopt(sub);
    int root = sub.AddOp(PlanNode::kUnion, kids);
    if (!sub.Run(root, out)) return Adopt(sub);
    return true;
  }

  // ---- folding ----
  std::unique_ptr<Kernel> kernel;
  std::vector<Solid> solids;
  std::vector<uint8_t> done;
  FoldStats stats;

  bool Solve(int idx, Solid* out) {
    if (done[idx]) {
      *out = solids[idx];
      return true;
    }
    const PlanNode& p = plan[idx];
    Solid r;
    if (p.kind == PlanNode::kLeaf) {
      std::string msg;
      Status st = kernel->FromMesh(leaves[p.leaf].mesh, leaves[p.leaf].material, &r, &msg);
      if (st != Status::kOk) return Fail("geometry error: " + msg);
      ++stats.leaves;
    } else {
      std::vector<Solid> kids;
      for (int c : p.children) {
        Solid s;
        if (!Solve(c, &s)) return false;
        kids.push_back(s);
      }
      auto balanced = [&](Op op, std::vector<Solid> v) {
        while (v.size() > 1) {  // pairwise rounds: a balanced tree of merges
          std::vector<Solid> next;
          for (size_t i = 0; i + 1 < v.size(); i += 2) {
            next.push_back(kernel->Boolean(op, v[i], v[i + 1]));
            ++stats.booleans;
          }
          if (v.size() % 2) next.push_back(v.back());
          v.swap(next);
        }
        return v[0];
      };
      if (p.kind == PlanNode::kUnion) {
        r = balanced(Op::kUnion, kids);
      } else if (p.kind == PlanNode::kIntersection) {
        r = balanced(Op::kIntersection, kids);
      } else {
        std::vector<Solid> rest(kids.begin() + 1, kids.end());
        r = kernel->Boolean(Op::kDifference, kids[0], balanced(Op::kUnion, rest));
        ++stats.booleans;
      }
    }
    solids[idx] = r;
    done[idx] = 1;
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
        double t[3] = {u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]};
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
        if (remap[v] == UINT32_MAX) remap[v] = uint32_t(used.size()), used.push_back(out->vertices[v]);
        v = remap[v];
      }
    out->vertices.swap(used);
    EdgeReport r = CheckEdges(*out);
    if (!r.ClosedManifold()) return false;  // let the kernel rebuild it
    stats.leaves = 1;
    return true;
  }

  bool Run(int root, TriMesh* out) {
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
    kernel = std::make_unique<Kernel>(box);
    solids.assign(plan.size(), Solid());
    done.assign(plan.size(), 0);
    Solid s;
    if (!Solve(root, &s)) return false;
    *out = kernel->ToMesh(s);
    out->materials = palette;
    stats.sizes = kernel->Sizes(s);
    stats.kernel = kernel->Stats();
    stats.gridStep = kernel->GridStep();
    return true;
  }
};
}  // namespace

FoldResult FoldDag(const eval::Node& root, const FoldOptions& options) {
  (void)options;  // jobs and progress: see fold.h
  FoldResult res;
  Folder f;
  double t0 = Now();
  if (root.dim == 2) {
    res.dim = 2;
    res.error = "the top-level object is 2D; export a 3D object (extrude it) to write a mesh";
    return res;
  }
  int top;
  if (!f.Lower3(root, eval::Identity4(), 0, &top)) {
    res.error = f.error;
    res.errorLoc = f.errorLoc;
    return res;
  }
  double t1 = Now();
  if (!f.Run(top, &res.mesh)) {
    res.error = f.error;
    return res;
  }
  res.dim = res.mesh.triangles.empty() ? 0 : 3;
  res.stats = f.stats;
  res.stats.secondsLower = t1 - t0;
  res.stats.secondsFold = Now() - t1;
  return res;
}

}  // namespace bspcsg::cli
