// eval/csg.cpp — hash-consed CSG DAG construction and its text forms (OpenSCAD .csg, DAG list).
#include "csg.h"

#include <cstdio>
#include <unordered_set>

#include "value.h"

namespace bspcsg::eval {

const char* NodeKindName(NodeKind k) {
  switch (k) {
    case NodeKind::kRoot:
      return "root";
    case NodeKind::kGroup:
      return "group";
    case NodeKind::kUnion:
      return "union";
    case NodeKind::kDifference:
      return "difference";
    case NodeKind::kIntersection:
      return "intersection";
    case NodeKind::kHull:
      return "hull";
    case NodeKind::kMinkowski:
      return "minkowski";
    case NodeKind::kRender:
      return "render";
    case NodeKind::kCube:
      return "cube";
    case NodeKind::kSphere:
      return "sphere";
    case NodeKind::kCylinder:
      return "cylinder";
    case NodeKind::kPolyhedron:
      return "polyhedron";
    case NodeKind::kSquare:
      return "square";
    case NodeKind::kCircle:
      return "circle";
    case NodeKind::kPolygon:
      return "polygon";
    case NodeKind::kLinearExtrude:
      return "linear_extrude";
    case NodeKind::kRotateExtrude:
      return "rotate_extrude";
    case NodeKind::kMultmatrix:
      return "multmatrix";
    case NodeKind::kColor:
      return "color";
    case NodeKind::kResize:
      return "resize";
    case NodeKind::kOffset:
      return "offset";
    case NodeKind::kProjection:
      return "projection";
    case NodeKind::kImport:
      return "import";
  }
  return "?";
}

Mat4 Identity4() {
  Mat4 m{};
  for (int i = 0; i < 4; ++i) m[i][i] = 1;
  return m;
}

Mat4 Mul4(const Mat4& a, const Mat4& b) {
  Mat4 r{};
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) {
      double s = 0;
      for (int k = 0; k < 4; ++k) s += a[i][k] * b[k][j];
      r[i][j] = s;
    }
  return r;
}

namespace {

// The unique-table key is binary: every double as its 8 bytes (-0 and 0 are one key), every
// integer as its 8 bytes, every variable-length part preceded by its length, so two different
// nodes never share a key. (It was hex-float text; printing it was a tenth of a small model's run.)
void KeyBytes(std::string& k, const void* p, size_t n) { k.append(static_cast<const char*>(p), n); }
void KeyNum(std::string& k, double d) {
  if (d == 0) d = 0.0;
  KeyBytes(k, &d, sizeof d);
}
void KeyInt(std::string& k, int64_t i) { KeyBytes(k, &i, sizeof i); }
void KeyStr(std::string& k, const std::string& s) {
  KeyInt(k, static_cast<int64_t>(s.size()));
  k += s;
}

std::string MakeKey(NodeKind kind, const NodeParams& p, const std::vector<const Node*>& children,
                    uint8_t flags, uint8_t dim) {
  std::string k;
  k.reserve(320 + 24 * p.points.size());
  k += static_cast<char>(static_cast<int>(kind));
  k += static_cast<char>(flags);
  k += static_cast<char>(dim);
  KeyNum(k, p.frag.fn);
  KeyNum(k, p.frag.fa);
  KeyNum(k, p.frag.fs);
  for (double d : p.size) KeyNum(k, d);
  for (double d : {p.r, p.r1, p.r2, p.h, p.height, p.twist, p.angle, p.importScale}) KeyNum(k, d);
  KeyInt(k, static_cast<int64_t>(p.points.size()));
  for (const auto& pt : p.points)
    for (double d : pt) KeyNum(k, d);
  KeyInt(k, static_cast<int64_t>(p.faces.size()));
  for (const auto& f : p.faces) {
    KeyInt(k, static_cast<int64_t>(f.size()));
    for (int64_t i : f) KeyInt(k, i);
  }
  k += static_cast<char>(p.center | p.hasPaths << 1 | p.hasTwist << 2 | p.hasSlices << 3 |
                         p.offsetDelta << 4 | p.chamfer << 5 | p.cut << 6);
  KeyInt(k, p.convexity);
  KeyInt(k, p.slices);
  for (double d : p.scale2) KeyNum(k, d);
  for (const auto& row : p.matrix)
    for (double d : row) KeyNum(k, d);
  for (double d : p.rgba) KeyNum(k, d);
  for (double d : p.newsize) KeyNum(k, d);
  for (bool b : p.autosize) k += b ? '1' : '0';
  KeyStr(k, p.file);
  KeyStr(k, p.fileAsWritten);
  KeyStr(k, p.layer);
  KeyStr(k, p.csgText);
  for (double d : p.origin) KeyNum(k, d);
  KeyInt(k, static_cast<int64_t>(children.size()));
  for (const Node* c : children) KeyInt(k, c->id);
  return k;
}

uint8_t KindDim(NodeKind kind) {
  switch (kind) {
    case NodeKind::kCube:
    case NodeKind::kSphere:
    case NodeKind::kCylinder:
    case NodeKind::kPolyhedron:
    case NodeKind::kLinearExtrude:
    case NodeKind::kRotateExtrude:
    case NodeKind::kImport:
      return 3;
    case NodeKind::kSquare:
    case NodeKind::kCircle:
    case NodeKind::kPolygon:
    case NodeKind::kOffset:
    case NodeKind::kProjection:
      return 2;
    default:
      return 0;
  }
}

}  // namespace

const Node* Dag::Make(NodeKind kind, NodeParams params, std::vector<const Node*> children,
                      uint8_t flags, uint8_t dim, front::SourceLoc loc,
                      std::vector<front::SourceLoc> childLocs) {
  if (dim == 0) dim = KindDim(kind);
  if (dim == 0) {
    // Operations take the dimension of their first non-empty, non-background child.
    for (const Node* c : children)
      if (c->dim != 0 && !c->Background()) {
        dim = c->dim;
        break;
      }
  }
  std::string key = MakeKey(kind, params, children, flags, dim);
  auto it = unique_.find(key);
  if (it != unique_.end()) return it->second;
  auto node = std::make_unique<Node>();
  // Nodes count against kMaxValueBytes with the values: a for() of a for() makes 10^8 distinct
  // nodes from one line (7 GB after 30 s).
  size_t faceBytes = 0;
  for (const auto& f : params.faces) faceBytes += f.capacity() * sizeof(int64_t) + 32;
  node->charge.Add(sizeof(Node) + 2 * key.capacity() + 64 +
                   params.points.capacity() * sizeof(params.points[0]) + faceBytes +
                   children.capacity() * sizeof(const Node*) +
                   childLocs.capacity() * sizeof(front::SourceLoc));
  node->id = static_cast<uint32_t>(nodes_.size());
  node->kind = kind;
  node->dim = dim;
  node->flags = flags;
  node->params = std::move(params);
  node->children = std::move(children);
  node->loc = loc;
  if (childLocs.size() == node->children.size()) node->childLocs = std::move(childLocs);
  const Node* raw = node.get();
  nodes_.push_back(std::move(node));
  unique_.emplace(std::move(key), raw);
  return raw;
}

// --- text forms ----------------------------------------------------------------------------

namespace {

// Numbers in the .csg text as OpenSCAD 2021.01 prints them: node parameters through a C++
// stream (printf's %g: 1e+09, 1e-05, exact ties to even), except the multmatrix entries and
// polygon/polyhedron points, which it prints as values (echo's form: 1e+9, 0.00001).
std::string N(double d) { return FormatNumber(d); }
std::string G(double d) { return CsgNumber(d); }
const char* B(bool b) { return b ? "true" : "false"; }
std::string Frag(const Fragments& f) {
  return "$fn = " + G(f.fn) + ", $fa = " + G(f.fa) + ", $fs = " + G(f.fs);
}
std::string Quote(const std::string& s) { return "\"" + s + "\""; }

}  // namespace

std::string CsgNumber(double d) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", d);
  return buf;
}

std::string NodeText(const Node& n) {
  const NodeParams& p = n.params;
  if (!p.csgText.empty()) return p.csgText;  // text(), surface(): the builtin's own form
  std::string s = NodeKindName(n.kind);
  s += "(";
  switch (n.kind) {
    case NodeKind::kRoot:
    case NodeKind::kGroup:
    case NodeKind::kUnion:
    case NodeKind::kDifference:
    case NodeKind::kIntersection:
    case NodeKind::kHull:
      break;
    case NodeKind::kMinkowski:
      s += "convexity = " + std::to_string(p.convexity);
      break;
    case NodeKind::kRender:
      s += "convexity = " + std::to_string(p.convexity);
      break;
    case NodeKind::kCube:
      s += "size = [" + G(p.size[0]) + ", " + G(p.size[1]) + ", " + G(p.size[2]) +
           "], center = " + B(p.center);
      break;
    case NodeKind::kSphere:
    case NodeKind::kCircle:
      s += Frag(p.frag) + ", r = " + G(p.r);
      break;
    case NodeKind::kCylinder:
      s += Frag(p.frag) + ", h = " + G(p.h) + ", r1 = " + G(p.r1) + ", r2 = " + G(p.r2) +
           ", center = " + B(p.center);
      break;
    case NodeKind::kSquare:
      s += "size = [" + G(p.size[0]) + ", " + G(p.size[1]) + "], center = " + B(p.center);
      break;
    case NodeKind::kPolyhedron:
    case NodeKind::kPolygon: {
      bool is3 = n.kind == NodeKind::kPolyhedron;
      s += "points = [";
      for (size_t i = 0; i < p.points.size(); ++i) {
        if (i) s += ", ";
        s += "[" + N(p.points[i][0]) + ", " + N(p.points[i][1]);
        if (is3) s += ", " + N(p.points[i][2]);
        s += "]";
      }
      s += is3 ? "], faces = " : "], paths = ";
      if (!is3 && !p.hasPaths) {
        s += "undef";
      } else {
        s += "[";
        for (size_t i = 0; i < p.faces.size(); ++i) {
          if (i) s += ", ";
          s += "[";
          for (size_t j = 0; j < p.faces[i].size(); ++j) {
            if (j) s += ", ";
            s += std::to_string(p.faces[i][j]);
          }
          s += "]";
        }
        s += "]";
      }
      s += ", convexity = " + std::to_string(p.convexity);
      break;
    }
    case NodeKind::kLinearExtrude:
      s += "height = " + G(p.height) + ", center = " + B(p.center) +
           ", convexity = " + std::to_string(p.convexity);
      if (p.hasTwist) s += ", twist = " + G(p.twist);
      if (p.hasSlices) s += ", slices = " + std::to_string(p.slices);
      s += ", scale = [" + G(p.scale2[0]) + ", " + G(p.scale2[1]) + "]";
      // OpenSCAD prints the fragment variables only when they decide the slice count.
      if (!p.hasSlices) s += ", " + Frag(p.frag);
      break;
    case NodeKind::kRotateExtrude:
      s += "angle = " + G(p.angle) + ", convexity = " + std::to_string(p.convexity) + ", " +
           Frag(p.frag);
      break;
    case NodeKind::kMultmatrix:
      s += "[";
      for (int i = 0; i < 4; ++i) {
        if (i) s += ", ";
        s += "[";
        for (int j = 0; j < 4; ++j) {
          if (j) s += ", ";
          s += N(p.matrix[i][j]);
        }
        s += "]";
      }
      s += "]";
      break;
    case NodeKind::kColor:
      s += "[" + G(p.rgba[0]) + ", " + G(p.rgba[1]) + ", " + G(p.rgba[2]) + ", " + G(p.rgba[3]) +
           "]";
      break;
    case NodeKind::kResize:
      // OpenSCAD prints these two vectors without spaces.
      s += "newsize = [" + G(p.newsize[0]) + "," + G(p.newsize[1]) + "," + G(p.newsize[2]) +
           "], auto = [" + std::to_string(p.autosize[0]) + "," + std::to_string(p.autosize[1]) +
           "," + std::to_string(p.autosize[2]) + "], convexity = " + std::to_string(p.convexity);
      break;
    case NodeKind::kOffset:
      if (p.offsetDelta)
        s += "delta = " + G(p.r) + ", chamfer = " + B(p.chamfer) + ", ";
      else
        s += "r = " + G(p.r) + ", ";
      s += Frag(p.frag);
      break;
    case NodeKind::kProjection:
      s += std::string("cut = ") + B(p.cut) + ", convexity = " + std::to_string(p.convexity);
      break;
    case NodeKind::kImport:
      s += "file = " + Quote(p.fileAsWritten) + ", layer = " + Quote(p.layer) + ", origin = [" +
           G(p.origin[0]) + ", " + G(p.origin[1]) + "], scale = " + G(p.importScale) +
           ", convexity = " + std::to_string(p.convexity) + ", " + Frag(p.frag) + ", timestamp = 0";
      break;
  }
  s += ")";
  return s;
}

namespace {

void DumpTree(std::string& out, const Node& n, int depth) {
  if (n.Background()) out += '%';
  if (n.Highlight()) out += '#';
  out.append(depth, '\t');
  out += NodeText(n);
  // A node with its own .csg text (text, surface, DXF import and extrude(file=)) is a leaf there.
  if (n.children.empty() || !n.params.csgText.empty()) {
    out += ";\n";
    return;
  }
  out += " {\n";
  for (const Node* c : n.children) DumpTree(out, *c, depth + 1);
  out.append(depth, '\t');
  out += "}\n";
}

void DumpDagNode(std::string& out, const Node& n, std::unordered_set<uint32_t>& seen) {
  if (!seen.insert(n.id).second) return;
  for (const Node* c : n.children) DumpDagNode(out, *c, seen);
  out += "n" + std::to_string(n.id) + " = ";
  if (n.Background()) out += '%';
  if (n.Highlight()) out += '#';
  out += NodeText(n);
  out += " dim=" + std::to_string(n.dim);
  if (!n.children.empty()) {
    out += " {";
    for (size_t i = 0; i < n.children.size(); ++i) {
      if (i) out += ", ";
      out += "n" + std::to_string(n.children[i]->id);
    }
    out += "}";
  }
  out += "\n";
}

}  // namespace

std::string DumpCsg(const Node& root) {
  std::string out;
  if (root.kind == NodeKind::kRoot) {
    for (const Node* c : root.children) DumpTree(out, *c, 0);
    out += '\n';  // OpenSCAD's .csg files end with an empty line
  } else {
    DumpTree(out, root, 0);
  }
  return out;
}

std::string DumpDag(const Node& root) {
  std::string out;
  std::unordered_set<uint32_t> seen;
  DumpDagNode(out, root, seen);
  return out;
}

}  // namespace bspcsg::eval
