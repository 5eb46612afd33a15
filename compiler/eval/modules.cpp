// eval/modules.cpp — the builtin geometry modules of OpenSCAD 2021.01: argument rules and
// defaults, transforms as 4x4 matrices computed as OpenSCAD does, colours, import resolution.
// Each call becomes one hash-consed CSG node (csg.h).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <initializer_list>
#include <optional>

#include "colors.h"
#include "geom/dxf.h"
#include "geom/surface.h"
#include "geom/svg.h"
#include "geom/text.h"
#include "interp.h"

namespace bspcsg::eval {

using namespace front;

namespace {

// $fa and $fs below this are clamped by the primitives (OpenSCAD 2021.01: avoids runaway
// fragment counts).
constexpr double kMinFragmentSetting = 0.01;
// import("x.svg", dpi = ...) below this warns and uses 72 (OpenSCAD 2021.01).
constexpr double kMinSvgDpi = 0.001;

// A builtin's arguments by parameter name: already resolved against its signature
// (FindBuiltinSignature; the warnings were given then) and evaluated. An argument that is
// undef is no argument (2021.01 reads parameters as variables: cylinder(d = undef, r = 2)
// is r = 2, without the "Ignoring radius" warning).
class Params {
 public:
  explicit Params(const ArgValues& args) : args_(args) {}
  const Value* Get(const char* name) const {
    for (const ArgValue& a : args_)
      if (a.name.Str() == name) return a.value.IsUndef() ? nullptr : &a.value;
    return nullptr;
  }
  Value Or(const char* name) const {
    const Value* v = Get(name);
    return v ? *v : Value();
  }
  bool Has(const char* name) const { return Get(name) != nullptr; }

 private:
  const ArgValues& args_;
};

bool Num(const Value* v, double* out) {
  if (!v || !v->IsNumber()) return false;
  *out = v->AsNumber();
  return true;
}

// A vector of exactly n numbers (or, with allowShort, 2 numbers for 3 with z = fill).
bool VecN(const Value& v, size_t n, double* out) {
  if (!v.IsVector() || v.AsVector().size() != n) return false;
  for (size_t i = 0; i < n; ++i) {
    if (!v.AsVector()[i].IsNumber()) return false;
    out[i] = v.AsVector()[i].AsNumber();
  }
  return true;
}

// OpenSCAD 2021.01's Value::getVec3, which its transforms and cube() read vectors with: a
// 3-vector's elements are stored in order up to the first one that is not a number (which
// fails the conversion, the earlier ones stay stored). With `zForTwo` (the transforms'), a
// 2-vector converts too, z = *zForTwo, its numbers stored only when both are numbers:
// translate([1, undef]) is silently no translation, rotate(a, v = [1, undef]) no rotation.
bool GetVec3(const Value& v, double* out, const double* zForTwo) {
  if (!v.IsVector()) return false;
  const ValueList& e = v.AsVector();
  if (e.size() == 2 && zForTwo) {
    if (e[0].IsNumber() && e[1].IsNumber()) out[0] = e[0].AsNumber(), out[1] = e[1].AsNumber();
    out[2] = *zForTwo;
    return true;
  }
  return e.size() == 3 && VecN(v, 3, out);
}

// x86-64's cvttsd2si: a double truncated to int64; NaN and values out of range give -2^63.
int64_t TruncToInt64(double d) {
  constexpr double k63 = 9223372036854775808.0;
  if (!(d > -k63 && d < k63)) return INT64_MIN;
  return static_cast<int64_t>(d);
}

// A double converted to size_t as GCC compiles it for x86-64: below 2^63 through
// TruncToInt64 (-1 wraps to 2^64-1, NaN is 2^63), from 2^63 up offset by 2^63.
uint64_t DoubleToSize(double d) {
  constexpr double k63 = 9223372036854775808.0;
  if (d >= k63) return static_cast<uint64_t>(TruncToInt64(d - k63)) ^ (uint64_t(1) << 63);
  return static_cast<uint64_t>(TruncToInt64(d));
}

bool Finite(const double* v, size_t n) {
  for (size_t i = 0; i < n; ++i)
    if (!std::isfinite(v[i])) return false;
  return true;
}

int64_t Convexity(const Params& p, int64_t dflt) {
  double c;
  if (Num(p.Get("convexity"), &c) && std::isfinite(c)) return static_cast<int64_t>(c);
  return dflt;
}


// A computed 2D shape (text, 2D import) as polygon() parameters: every outline one path.
// Whether OpenSCAD 2021.01's geometry for the 3D node `n` is a PolySet rather than a Nef
// polyhedron: primitives, polyhedra, extrusions, imports and hulls are; a group, boolean,
// transform, colour, render or resize of a single (non-background) 3D child is what that child
// is (2021.01 passes a lone child through); several children are unioned into a Nef; a
// minkowski sum is a PolySet when all its operands are (measured). A singular transform flattens a PolySet silently and removes a Nef with
// "Scaling a 3D object with 0 - removing object".
bool IsPolySet(const Node* n) {
  switch (n->kind) {
    case NodeKind::kCube:
    case NodeKind::kSphere:
    case NodeKind::kCylinder:
    case NodeKind::kPolyhedron:
    case NodeKind::kLinearExtrude:
    case NodeKind::kRotateExtrude:
    case NodeKind::kImport:
    case NodeKind::kHull:
      return true;
    case NodeKind::kRoot:
    case NodeKind::kGroup:
    case NodeKind::kUnion:
    case NodeKind::kDifference:
    case NodeKind::kIntersection:
    case NodeKind::kMultmatrix:
    case NodeKind::kColor:
    case NodeKind::kRender:
    case NodeKind::kResize: {
      const Node* only = nullptr;
      for (const Node* c : n->children) {
        if (c->Background() || c->dim != 3) continue;
        if (only) return false;
        only = c;
      }
      return only && IsPolySet(only);
    }
    case NodeKind::kMinkowski: {
      bool any = false;
      for (const Node* c : n->children) {
        if (c->Background() || c->dim != 3) continue;
        if (!IsPolySet(c)) return false;
        any = true;
      }
      return any;
    }
    default:
      return false;
  }
}

void ShapeToPolygon(const geom::Polygon2d& shape, NodeParams* np) {
  np->hasPaths = true;
  for (const geom::Outline2d& o : shape.outlines) {
    std::vector<int64_t> path;
    for (const geom::Vec2& v : o.vertices) {
      path.push_back(static_cast<int64_t>(np->points.size()));
      np->points.push_back({v[0], v[1], 0});
    }
    np->faces.push_back(std::move(path));
  }
}

}  // namespace

Fragments Interpreter::FragmentsAt(const Scope& scope) {
  Fragments f;
  Value fn = LookupDynamic(scope, sFn_);
  Value fa = LookupDynamic(scope, sFa_);
  Value fs = LookupDynamic(scope, sFs_);
  f.fn = fn.IsNumber() ? fn.AsNumber() : 0;
  f.fa = fa.IsNumber() ? fa.AsNumber() : 12;
  f.fs = fs.IsNumber() ? fs.AsNumber() : 2;
  return f;
}

bool IsBuiltinModule(std::string_view name) {
  static constexpr std::string_view kNames[] = {
      "group", "union", "difference", "intersection", "hull", "render", "minkowski", "cube",
      "circle", "sphere", "cylinder", "square", "polygon", "polyhedron", "translate", "scale",
      "mirror", "rotate", "multmatrix", "color", "resize", "linear_extrude", "rotate_extrude",
      "offset", "projection", "import", "text", "surface",
      // Removed in bspcsg, rejected by name with an error (not "unknown module").
      "import_stl", "import_off", "import_dxf", "dxf_linear_extrude", "dxf_rotate_extrude"};
  return std::find(std::begin(kNames), std::end(kNames), name) != std::end(kNames);
}

const BuiltinSignature* FindBuiltinSignature(std::string_view name) {
  struct Entry {
    std::string_view name;
    std::vector<const char*> positional, namedOnly;
  };
  static const std::vector<Entry> kEntries = {
      {"hull", {}, {}},
      {"render", {"convexity"}, {}},
      {"minkowski", {"convexity"}, {}},
      {"cube", {"size", "center"}, {}},
      {"sphere", {"r"}, {"d"}},
      {"circle", {"r"}, {"d"}},
      {"cylinder", {"h", "r1", "r2", "center"}, {"r", "d", "d1", "d2"}},
      {"square", {"size", "center"}, {}},
      {"polygon", {"points", "paths", "convexity"}, {}},
      {"polyhedron", {"points", "faces", "convexity"}, {"triangles"}},
      {"translate", {"v"}, {}},
      {"scale", {"v"}, {}},
      {"mirror", {"v"}, {}},
      {"rotate", {"a", "v"}, {}},
      {"multmatrix", {"m"}, {}},
      {"color", {"c", "alpha"}, {}},
      {"resize", {"newsize", "auto", "convexity"}, {}},
      {"linear_extrude",
       {"file", "layer", "height", "origin", "scale", "center", "twist", "slices"},
       {"convexity"}},
      {"rotate_extrude", {"file", "layer", "origin", "scale"}, {"convexity", "angle"}},
      {"offset", {"r"}, {"delta", "chamfer"}},
      {"projection", {"cut"}, {"convexity"}},
      {"import",
       {"file", "layer", "convexity", "origin", "scale"},
       {"width", "height", "filename", "layername", "center", "dpi", "id"}},
      {"text",
       {"text", "size", "font"},
       {"direction", "language", "script", "halign", "valign", "spacing"}},
      {"surface", {"file", "center", "convexity"}, {"invert"}},
  };
  static const std::vector<std::pair<std::string_view, BuiltinSignature>> kSignatures = [] {
    std::vector<std::pair<std::string_view, BuiltinSignature>> out;
    for (const Entry& e : kEntries) {
      BuiltinSignature sig;
      for (const char* n : e.positional) sig.names.push_back(Symbol::Intern(n));
      sig.positional = sig.names.size();
      for (const char* n : e.namedOnly) sig.names.push_back(Symbol::Intern(n));
      out.emplace_back(e.name, std::move(sig));
    }
    return out;
  }();
  for (const auto& [n, sig] : kSignatures)
    if (n == name) return &sig;
  return nullptr;
}

const Node* Interpreter::BuiltinModule(
    const ModuleCallStmt& call, const ArgValues& args, Scope& scope,
    const std::function<std::vector<const Node*>(std::vector<SourceLoc>*)>& evalChildren,
    bool* known) {
  const std::string& name = call.name.Str();
  *known = IsBuiltinModule(name);
  if (!*known) return nullptr;
  SourceLoc loc = call.loc;
  Dag& dag = result_.dag;
  NodeParams np;
  // The children (and where each was written), evaluated on first use: after the branch below
  // has read its parameters.
  std::vector<const Node*> children;
  std::vector<SourceLoc> childLocs;
  bool childrenDone = false;
  auto kids = [&]() -> std::vector<const Node*>& {
    if (!childrenDone) children = evalChildren(&childLocs);
    childrenDone = true;
    return children;
  };
  // Removes the children `drop` selects, with their locations (when recorded).
  auto dropChildren = [&](auto drop) {
    bool withLocs = childLocs.size() == children.size();
    size_t kept = 0;
    for (size_t i = 0; i < children.size(); ++i) {
      if (drop(children[i])) continue;
      children[kept] = children[i];
      if (withLocs) childLocs[kept] = childLocs[i];
      ++kept;
    }
    children.resize(kept);
    if (withLocs) childLocs.resize(kept);
  };
  auto make = [&](NodeKind k) {
    kids();
    return dag.Make(k, std::move(np), std::move(children), kFlagNone, 0, loc, std::move(childLocs));
  };
  // A transform node, with OpenSCAD 2021.01's two removals (GeometryEvaluator and
  // CGAL_Nef_polyhedron::transform): a matrix with NaN/inf removes its children, and a singular
  // linear part removes 3D children (they would be flat, zero-volume meshes: no solid to build).
  // 2021.01 warns about the latter only when the children make a Nef polyhedron (IsPolySet); a
  // PolySet it flattens silently into a zero-volume mesh, which adds nothing to any boolean.
  auto transform = [&]() {
    kids();
    bool finite = true;
    for (const auto& row : np.matrix)
      for (double e : row) finite = finite && std::isfinite(e);
    const Mat4& m = np.matrix;
    double det = m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
                 m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
                 m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
    if (!finite) {
      Warning(loc,
              "Transformation matrix contains Not-a-Number and/or Infinity - removing object.");
      dropChildren([](const Node*) { return true; });
    } else if (det == 0 && std::any_of(children.begin(), children.end(), [](const Node* c) {
                 return c->dim == 3 && !c->Background();
               })) {
      const Node* only = nullptr;
      size_t solids = 0;
      for (const Node* c : children)
        if (c->dim == 3 && !c->Background()) ++solids, only = c;
      if (solids != 1 || !IsPolySet(only))
        Warning(loc, "Scaling a 3D object with 0 - removing object");
      dropChildren([](const Node* c) { return c->dim == 3; });
    }
    return make(NodeKind::kMultmatrix);
  };
  // Primitives: OpenSCAD 2021.01 clamps $fa/$fs below 0.01 here, with a warning.
  auto leaf = [&](NodeKind k) {
    if (k != NodeKind::kImport) {
      Fragments f = FragmentsAt(scope);
      if (f.fs < kMinFragmentSetting) Warning(loc, "$fs too small - clamping to 0.010000");
      if (f.fa < kMinFragmentSetting) Warning(loc, "$fa too small - clamping to 0.010000");
    }
    if (np.frag.fa < kMinFragmentSetting) np.frag.fa = kMinFragmentSetting;
    if (np.frag.fs < kMinFragmentSetting) np.frag.fs = kMinFragmentSetting;
    return dag.Make(k, std::move(np), {}, kFlagNone, 0, loc);
  };
  // Where a data file named in the script is looked for: next to the file that names it (a
  // library's own data next to the library), then the include/use search path. When it is
  // nowhere, the path next to the script (what error messages name).
  auto locate = [&](const std::string& written) {
    if (std::optional<std::string> found = sources_.FindFile(written, loc.file))
      return std::filesystem::path(*found);
    std::filesystem::path path(written);
    if (path.is_relative() && loc.file != kNoFile) {
      const std::string& dir = sources_.Dir(loc.file);
      if (!dir.empty()) path = std::filesystem::path(dir) / path;
    }
    if (!opts_.makeCommand.empty()) {
      // -m CMD (OpenSCAD's make_cmd): CMD 'absolute path', quotes in the path escaped as the
      // shell needs; then the file is looked for again.
      std::error_code ec;
      std::filesystem::path full = std::filesystem::absolute(path, ec);
      std::string quoted = "'";
      for (char ch : (ec ? path : full).string())
        quoted += ch == '\'' ? std::string("'\\''") : std::string(1, ch);
      quoted += "'";
      std::fflush(nullptr);
      if (std::system((opts_.makeCommand + " " + quoted).c_str()) != 0)
        Warning(loc, "-m: '" + opts_.makeCommand + " " + quoted + "' failed");
      if (std::optional<std::string> made = sources_.FindFile(written, loc.file))
        return std::filesystem::path(*made);
    }
    return path;
  };
  // A data file named by a builtin (DXF, surface): located as above, must exist; recorded for
  // the depfile.
  auto dataFile = [&](const std::string& what, const std::string& written) {
    std::filesystem::path path = locate(written);
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec))
      Fail(loc, what + "(\"" + written + "\"): cannot open file '" + path.string() + "'");
    NoteFileRead(path.string());
    return path;
  };
  // DXF input (import, linear_extrude(file=), rotate_extrude(file=)): the file resolved next to
  // the script, read into a polygon node (kGroup when empty) carrying `csgText`.
  auto dxfNode = [&](const std::string& what, const std::string& written,
                     const geom::DxfOptions& opt, std::string csgText) -> const Node* {
    std::filesystem::path path = dataFile(what, written);
    std::vector<std::string> warnings;
    geom::Result<geom::Polygon2d> shape = geom::ReadDxf(path.string(), opt, &warnings);
    if (!shape.Ok()) Fail(loc, shape.error);
    for (const std::string& w : warnings) Warning(loc, w);
    NodeParams poly;
    poly.csgText = std::move(csgText);
    if (shape.value.Empty())
      return dag.Make(NodeKind::kGroup, std::move(poly), {}, kFlagNone, 0, loc);
    ShapeToPolygon(shape.value, &poly);
    return dag.Make(NodeKind::kPolygon, std::move(poly), {}, kFlagNone, 0, loc);
  };

  // linear_extrude(file = ...) / rotate_extrude(file = ...): the DXF replaces the children;
  // returns the node's .csg text with OpenSCAD's file prefix (after the warning it gives).
  auto dxfExtrude = [&](const Params& p, NodeKind kind, const std::string& what,
                        bool withScale) {
    Warning(SourceLoc{}, "DEPRECATED: Support for reading files in " + what +
                             " will be removed in future releases. Use a child import() instead.");
    std::string written = p.Or("file").AsString();
    geom::DxfOptions opt;
    Value layer = p.Or("layer");
    if (layer.IsString()) opt.layer = layer.AsString();
    double o[2] = {0, 0};
    if (VecN(p.Or("origin"), 2, o)) opt.originX = o[0], opt.originY = o[1];
    double sc;
    if (withScale && Num(p.Get("scale"), &sc) && sc > 0) opt.scale = sc;
    opt.fp = {np.frag.fn, std::max(np.frag.fs, kMinFragmentSetting),
              std::max(np.frag.fa, kMinFragmentSetting)};
    Node shown;
    shown.kind = kind;
    shown.params = np;
    std::string text = NodeText(shown);
    std::string prefix = what + "(file = \"" + written + "\", layer = \"" + opt.layer +
                         "\", origin = [" + CsgNumber(o[0]) + ", " + CsgNumber(o[1]) + "], ";
    if (withScale) prefix += "scale = " + CsgNumber(opt.scale) + ", ";
    text = prefix + "timestamp = 0, " + text.substr(what.size() + 1);
    kids();  // evaluated (their echoes and warnings), then replaced
    children = {dxfNode(what, written, opt, "")};
    if (opts_.renderWarnings) childLocs = {loc};
    return text;
  };

  if (name == "group") return make(NodeKind::kGroup);
  if (name == "union") return make(NodeKind::kUnion);
  if (name == "difference") return make(NodeKind::kDifference);
  if (name == "intersection") return make(NodeKind::kIntersection);
  if (name == "hull") return make(NodeKind::kHull);
  if (name == "render" || name == "minkowski") {
    Params p(args);
    np.convexity = Convexity(p, name == "render" ? 1 : 0);
    return make(name == "render" ? NodeKind::kRender : NodeKind::kMinkowski);
  }

  if (name == "cube") {
    Params p(args);
    const Value* size = p.Get("size");
    double s[3] = {1, 1, 1};
    // An undefined size is the default, silently; [2, undef, 3] keeps the 2 (GetVec3).
    if (size && !size->IsUndef()) {
      if (size->IsNumber()) {
        s[0] = s[1] = s[2] = size->AsNumber();
      } else if (!GetVec3(*size, s, nullptr)) {
        Warning(loc, "Unable to convert cube(size=" + size->ToEcho() +
                         ", ...) parameter to a number or a vec3 of numbers");
      }
    }
    np.size = {s[0], s[1], s[2]};
    if (opts_.checkParameterRanges && !(s[0] > 0 && s[1] > 0 && s[2] > 0))
      Warning(loc, "cube(size=" + (size ? size->ToEcho() : std::string("1")) + ", ...)");
    const Value* c = p.Get("center");
    np.center = c && c->IsBool() && c->AsBool();
    return leaf(NodeKind::kCube);
  }
  if (name == "sphere" || name == "circle") {
    Params p(args);
    np.frag = FragmentsAt(scope);
    double r = 1, d;
    Num(p.Get("r"), &r);
    if (Num(p.Get("d"), &d)) {
      if (p.Has("r")) Warning(loc, "Ignoring radius variable 'r' as diameter 'd' is defined too.");
      r = d / 2;
    }
    np.r = r;
    if (opts_.checkParameterRanges && !(r > 0))
      Warning(loc, name + "(r=" + Value::Number(r).ToEcho() + ")");
    return leaf(name == "sphere" ? NodeKind::kSphere : NodeKind::kCircle);
  }
  if (name == "cylinder") {
    Params p(args);
    np.frag = FragmentsAt(scope);
    double h = 1, r1 = 1, r2 = 1, v;
    Num(p.Get("h"), &h);
    for (auto [d, r] : {std::pair{"d", "r"}, std::pair{"d1", "r1"}, std::pair{"d2", "r2"}})
      if (p.Has(d) && p.Has(r))
        Warning(loc, std::string("Ignoring radius variable '") + r + "' as diameter '" + d +
                         "' is defined too.");
    if ((p.Has("r") || p.Has("d")) && (p.Has("r1") || p.Has("r2") || p.Has("d1") || p.Has("d2")))
      Warning(loc, "Cylinder parameters ambiguous");
    if (Num(p.Get("r"), &v)) r1 = r2 = v;
    if (Num(p.Get("d"), &v)) r1 = r2 = v / 2;
    if (Num(p.Get("r1"), &v)) r1 = v;
    if (Num(p.Get("d1"), &v)) r1 = v / 2;
    if (Num(p.Get("r2"), &v)) r2 = v;
    if (Num(p.Get("d2"), &v)) r2 = v / 2;
    np.h = h;
    np.r1 = r1;
    np.r2 = r2;
    if (opts_.checkParameterRanges) {
      if (!(h > 0)) Warning(loc, "cylinder(h=" + Value::Number(h).ToEcho() + ", ...)");
      if (r1 < 0 || r2 < 0 || (r1 == 0 && r2 == 0))
        Warning(loc, "cylinder(r1=" + Value::Number(r1).ToEcho() +
                         ", r2=" + Value::Number(r2).ToEcho() + ", ...)");
    }
    const Value* c = p.Get("center");
    np.center = c && c->IsBool() && c->AsBool();
    return leaf(NodeKind::kCylinder);
  }
  if (name == "square") {
    Params p(args);
    const Value* size = p.Get("size");
    double s[2] = {1, 1};
    if (size && !size->IsUndef()) {
      if (size->IsNumber()) {
        s[0] = s[1] = size->AsNumber();
      } else if (!VecN(*size, 2, s)) {
        s[0] = s[1] = 1;
        Warning(loc, "Unable to convert square(size=" + size->ToEcho() +
                         ", ...) parameter to a number or a vec2 of numbers");
      }
    }
    np.size = {s[0], s[1], 0};
    if (opts_.checkParameterRanges && !(s[0] > 0 && s[1] > 0))
      Warning(loc, "square(size=" + (size ? size->ToEcho() : std::string("1")) + ", ...)");
    const Value* c = p.Get("center");
    np.center = c && c->IsBool() && c->AsBool();
    return leaf(NodeKind::kSquare);
  }
  if (name == "polygon" || name == "polyhedron") {
    bool is3 = name == "polyhedron";
    Params p(args);
    const Value pts = p.Or("points");
    if (pts.IsUndef() && !is3 && p.Or("paths").IsUndef()) {
      // OpenSCAD 2021.01 makes an empty polygon of it, silently (its .csg keeps the undef).
      NodeParams np;
      np.convexity = Convexity(p, 1);
      np.csgText = "polygon(points = undef, paths = undef, convexity = " +
                   std::to_string(np.convexity) + ")";
      return dag.Make(NodeKind::kGroup, std::move(np), {}, kFlagNone, 0, loc);
    }
    // Points that are no list are none, silently (2021.01); so are faces or paths.
    for (const Value& pt : pts.AsVector()) {
      double c[3] = {0, 0, 0};
      bool ok = pt.IsVector() && (pt.AsVector().size() == 2 || (is3 && pt.AsVector().size() == 3));
      if (ok)
        for (size_t i = 0; i < pt.AsVector().size(); ++i) {
          if (!pt.AsVector()[i].IsNumber())
            ok = false;
          else
            c[i] = pt.AsVector()[i].AsNumber();
        }
      if (!ok || !Finite(c, 3))
        Fail(loc, "Unable to convert points[" + std::to_string(np.points.size()) + "] = " +
                      pt.ToEcho() + (is3 ? " to a vec3 of numbers" : " to a vec2 of numbers"));
      np.points.push_back({c[0], c[1], c[2]});
    }
    Value faces = is3 ? (p.Has("faces") ? p.Or("faces") : p.Or("triangles")) : p.Or("paths");
    if (is3 && !p.Has("faces") && p.Has("triangles"))
      Warning(SourceLoc{},
              "DEPRECATED: polyhedron(triangles=[]) will be removed in future releases. "
              "Use polyhedron(faces=[]) instead.");
    // A polygon's paths = [] is no paths (2021.01): one outline through all points.
    np.hasPaths = faces.IsVector() && (is3 || !faces.AsVector().empty());
    for (const Value& f : faces.AsVector()) {
      std::vector<int64_t> idx;
      size_t col = 0;
      for (const Value& i : f.AsVector()) {
        size_t c = col++;
        // 2021.01 reads an index as a number (0 if it is none) converted to size_t for
        // polyhedron, to unsigned int for polygon, as its x86-64 build does: -1 is index
        // 2^64-1 or 2^32-1, NaN 2^63 or 0, a polygon's 2^32+2 is index 2.
        double d = i.IsNumber() ? i.AsNumber() : 0;
        uint64_t index = is3 ? DoubleToSize(d) : static_cast<uint32_t>(TruncToInt64(d));
        if (index >= np.points.size()) {
          Warning(loc, "Point index " + std::to_string(index) + " is out of bounds (from " +
                           (is3 ? "faces[" : "paths[") + std::to_string(np.faces.size()) + "][" +
                           std::to_string(c) + "])");
          continue;
        }
        idx.push_back(static_cast<int64_t>(index));
      }
      np.faces.push_back(std::move(idx));
    }
    np.convexity = std::max<int64_t>(1, Convexity(p, 1));
    return leaf(is3 ? NodeKind::kPolyhedron : NodeKind::kPolygon);
  }
  if (name == "translate") {
    Params p(args);
    double v[3] = {0, 0, 0};
    const double zero = 0;
    Value val = p.Or("v");
    if (!GetVec3(val, v, &zero) || !Finite(v, 3)) {
      v[0] = v[1] = v[2] = 0;
      Warning(loc, "Unable to convert translate(" + val.ToEcho() +
                       ") parameter to a vec3 or vec2 of numbers");
    }
    for (int i = 0; i < 3; ++i) np.matrix[i][3] = v[i];
    return transform();
  }
  if (name == "scale") {
    Params p(args);
    double v[3] = {1, 1, 1};
    const double one = 1;
    Value val = p.Or("v");
    if (val.IsNumber()) {
      v[0] = v[1] = v[2] = val.AsNumber();
    } else if (!GetVec3(val, v, &one)) {
      // What was stored stays: scale([2, 3, undef]) scales by [2, 3, 1].
      Warning(loc, "Unable to convert scale(" + val.ToEcho() +
                       ") parameter to a number, a vec3 or vec2 of numbers or a number");
    }
    for (int i = 0; i < 3; ++i) np.matrix[i][i] = v[i];
    return transform();
  }
  if (name == "mirror") {
    Params p(args);
    double v[3] = {1, 0, 0};
    const double zero = 0;
    Value val = p.Or("v");
    // What was stored stays: mirror([0, 1, undef]) mirrors y.
    if (!GetVec3(val, v, &zero))
      Warning(loc, "Unable to convert mirror(" + val.ToEcho() +
                       ") parameter to a vec3 or vec2 of numbers");
    double a = v[0] * v[0] + v[1] * v[1] + v[2] * v[2];
    if (a != 0 && std::isfinite(a)) {
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) np.matrix[i][j] = (i == j ? 1 : 0) - 2 * v[i] * v[j] / a;
    }
    return transform();
  }
  if (name == "rotate") {
    Params p(args);
    Value a = p.Or("a");
    Mat4& m = np.matrix;
    if (a.IsVector()) {
      // 2021.01 reads the angles z, y, x (the ones given) through one variable: an element
      // that is not a number fails the conversion and takes the angle read before it
      // ([undef, 1, 2] rotates by [1, 1, 2]); a longer vector fails and uses its first three.
      double ang[3] = {0, 0, 0};
      const ValueList& av = a.AsVector();
      bool ok = av.size() <= 3;
      double last = 0;
      for (size_t i = std::min<size_t>(av.size(), 3); i-- > 0;) {
        if (av[i].IsNumber())
          last = av[i].AsNumber();
        else
          ok = false;
        ok = ok && std::isfinite(last);
        ang[i] = last;
      }
      if (!ok) {
        Warning(loc, "Problem converting rotate(a=" + a.ToEcho() + ") parameter");
      } else if (!p.Or("v").IsUndef()) {
        Warning(loc, "When parameter a is supplied as vector, v is ignored rotate(a=" + a.ToEcho() +
                         ", v=" + p.Or("v").ToEcho() + ")");
      }
      double sx = SinDeg(ang[0]), cx = CosDeg(ang[0]);
      double sy = SinDeg(ang[1]), cy = CosDeg(ang[1]);
      double sz = SinDeg(ang[2]), cz = CosDeg(ang[2]);
      m[0] = {cy * cz, cz * sx * sy - cx * sz, cx * cz * sy + sx * sz, 0};
      m[1] = {cy * sz, cx * cz + sx * sy * sz, -cz * sx + cx * sy * sz, 0};
      m[2] = {-sy, cy * sx, cx * cy, 0};
    } else {
      double deg = 0;
      bool aOk = a.IsNumber() && std::isfinite(a.AsNumber());
      if (aOk) deg = a.AsNumber();
      // The axis as read by GetVec3 (partly stored when it fails: v = [1, 1, undef] is the
      // axis [1, 1, 1]; a 2-vector of anything converts, [1, "x"] to [0, 0, 0]).
      double v[3] = {0, 0, 1};
      const double zero = 0;
      Value vv = p.Or("v");
      bool vOk = GetVec3(vv, v, &zero);
      if (!vv.IsUndef() && !vOk) {
        Warning(loc, aOk ? "Problem converting rotate(..., v=" + vv.ToEcho() + ") parameter"
                         : "Problem converting rotate(a=" + a.ToEcho() + ", v=" + vv.ToEcho() +
                               ") parameter");
      } else if (!aOk) {
        Warning(loc, "Problem converting rotate(a=" + a.ToEcho() + ") parameter");
      }
      double s = SinDeg(deg), c = CosDeg(deg);
      double mm = v[0] * v[0] + v[1] * v[1] + v[2] * v[2];
      if (mm != 0 && std::isfinite(mm)) {
        double len = std::sqrt(mm);
        double C[3], u[3];
        for (int i = 0; i < 3; ++i) {
          C[i] = v[i] * (1 - c) / mm;
          u[i] = v[i] / len * s;
        }
        double W[3][3] = {{0, -u[2], u[1]}, {u[2], 0, -u[0]}, {-u[1], u[0], 0}};
        for (int i = 0; i < 3; ++i)
          for (int j = 0; j < 3; ++j) m[i][j] = C[j] * v[i] + (i == j ? c : 0) + W[i][j];
      }
    }
    return transform();
  }
  if (name == "multmatrix") {
    Params p(args);
    Value mv = p.Or("m");
    const ValueList& rows = mv.AsVector();
    for (size_t i = 0; i < rows.size() && i < 4; ++i) {
      const ValueList& row = rows[i].AsVector();
      for (size_t j = 0; j < row.size() && j < 4; ++j)
        if (row[j].IsNumber()) np.matrix[i][j] = row[j].AsNumber();
    }
    if (np.matrix[3][3] != 1 && np.matrix[3][3] != 0) {
      double w = np.matrix[3][3];
      for (auto& r : np.matrix)
        for (double& e : r) e /= w;
    }
    return transform();
  }
  if (name == "color") {
    Params p(args);
    Value c = p.Or("c");
    np.rgba = {-1, -1, -1, 1};
    if (c.IsVector()) {
      const ValueList& cv = c.AsVector();
      np.rgba = {1, 1, 1, 1};
      for (size_t i = 0; i < cv.size() && i < 4; ++i) {
        if (!cv[i].IsNumber()) continue;
        double x = cv[i].AsNumber();
        np.rgba[i] = x;
        if (x < 0 || x > 1) {
          char buf[64];
          std::snprintf(buf, sizeof buf, "%.1f", x);
          Warning(loc, std::string("color() expects numbers between 0.0 and 1.0. Value of ") + buf +
                           " is out of range");
        }
      }
    } else if (c.IsString()) {
      if (!ParseColor(c.AsString(), &np.rgba)) {
        Warning(loc, "Unable to parse color \"" + c.AsString() + "\"");
        np.rgba = {-1, -1, -1, 1};
      }
    }
    double alpha;
    if (Num(p.Get("alpha"), &alpha)) np.rgba[3] = alpha;
    // 2021.01 keeps a colour in floats: "coral" is 80/255 = 0.313726 in its .csg, not 0.313725.
    for (double& x : np.rgba) x = static_cast<float>(x);
    return make(NodeKind::kColor);
  }
  if (name == "resize") {
    Params p(args);
    Value ns = p.Or("newsize");  // only a vector (a number leaves [0, 0, 0], as OpenSCAD)
    const ValueList& nv = ns.AsVector();
    for (size_t i = 0; i < nv.size() && i < 3; ++i)
      if (nv[i].IsNumber()) np.newsize[i] = nv[i].AsNumber();
    Value au = p.Or("auto");
    if (au.IsBool()) {
      np.autosize = {au.AsBool(), au.AsBool(), au.AsBool()};
    } else {
      const ValueList& v = au.AsVector();
      for (size_t i = 0; i < v.size() && i < 3; ++i)
        np.autosize[i] = v[i].Truthy();  // 2021.01: auto = [1, 0, 1] is [true, false, true]
    }
    np.convexity = Convexity(p, 0);
    return make(NodeKind::kResize);
  }
  if (name == "linear_extrude") {
    Params p(args);
    np.frag = FragmentsAt(scope);
    // 2021.01: without a height, a numeric first argument, when positional (the `file` slot),
    // is the height; it reads that argument again, so it is evaluated twice.
    double h = 100;
    Value hv = p.Or("height");
    if (hv.IsUndef() && !call.args.empty() && call.args[0].name.Empty() && scope.parent)
      hv = Eval(*call.args[0].value, scope.parent);
    if (hv.IsNumber()) h = hv.AsNumber();
    np.height = h > 0 ? h : 0;  // printed (and built) as 0: empty
    const Value* c = p.Get("center");
    np.center = c && c->IsBool() && c->AsBool();
    np.convexity = Convexity(p, 1);
    double t;
    if (Num(p.Get("twist"), &t)) {
      np.twist = t;
      np.hasTwist = t != 0;
    }
    double sl;
    if (Num(p.Get("slices"), &sl) && std::isfinite(sl) && static_cast<int64_t>(sl) > 0) {
      np.slices = static_cast<int64_t>(sl);
      np.hasSlices = true;
    }
    Value sc = p.Or("scale");
    double s2[2] = {1, 1};
    if (sc.IsNumber()) {
      s2[0] = s2[1] = sc.AsNumber();
    } else if (!VecN(sc, 2, s2) || !Finite(s2, 2)) {
      s2[0] = s2[1] = 1;
    }
    np.scale2 = {std::max(0.0, s2[0]), std::max(0.0, s2[1])};
    if (p.Or("file").IsString()) {
      // DEPRECATED 2021.01 form: the DXF replaces the children; printed with its file prefix.
      np.csgText = dxfExtrude(p, NodeKind::kLinearExtrude, "linear_extrude", false);
    }
    return make(NodeKind::kLinearExtrude);
  }
  if (name == "rotate_extrude") {
    Params p(args);
    np.frag = FragmentsAt(scope);
    double a = 360;
    if (Num(p.Get("angle"), &a) && std::isfinite(a)) {
      if (a <= -360 || a > 360) a = 360;
    } else {
      a = 360;
    }
    np.angle = a;
    int64_t cv = Convexity(p, 0);
    np.convexity = cv <= 0 ? 2 : cv;
    if (p.Or("file").IsString())
      np.csgText = dxfExtrude(p, NodeKind::kRotateExtrude, "rotate_extrude", true);
    return make(NodeKind::kRotateExtrude);
  }
  if (name == "offset") {
    Params p(args);
    np.frag = FragmentsAt(scope);
    double r, d;
    if (Num(p.Get("r"), &r)) {
      np.r = r;
    } else if (Num(p.Get("delta"), &d)) {
      np.r = d;
      np.offsetDelta = true;
      const Value* ch = p.Get("chamfer");
      np.chamfer = ch && ch->IsBool() && ch->AsBool();
    } else {
      np.r = 1;
    }
    return make(NodeKind::kOffset);
  }
  if (name == "projection") {
    Params p(args);
    const Value* c = p.Get("cut");
    np.cut = c && c->IsBool() && c->AsBool();
    np.convexity = Convexity(p, 0);
    return make(NodeKind::kProjection);
  }
  if (name == "import") {
    Params p(args);
    np.frag = FragmentsAt(scope);
    Value f = p.Has("file") ? p.Or("file") : p.Or("filename");
    if (!f.IsString() || f.AsString().empty()) Fail(loc, "import() needs a file name");
    std::string written = f.AsString();
    std::filesystem::path path = locate(written);
    std::string ext = path.extension().string();
    for (char& ch : ext) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
    // Parameters of every format (DXF uses them all; meshes print them in the .csg).
    Value layer = p.Has("layer") ? p.Or("layer") : p.Or("layername");
    if (layer.IsString()) np.layer = layer.AsString();
    np.convexity = std::max<int64_t>(1, Convexity(p, 1));
    double o[2];
    if (VecN(p.Or("origin"), 2, o)) np.origin = {o[0], o[1]};
    double sc;
    if (Num(p.Get("scale"), &sc) && sc > 0) np.importScale = sc;
    if (ext == ".dxf") {
      // 2D: read now, a polygon node printed as OpenSCAD's import(...) line.
      np.fileAsWritten = written;
      if (np.frag.fa < kMinFragmentSetting) np.frag.fa = kMinFragmentSetting;
      if (np.frag.fs < kMinFragmentSetting) np.frag.fs = kMinFragmentSetting;
      Node shown;
      shown.kind = NodeKind::kImport;
      shown.params = np;
      geom::DxfOptions opt;
      opt.layer = np.layer;
      opt.originX = np.origin[0], opt.originY = np.origin[1];
      opt.scale = np.importScale;
      opt.fp = {np.frag.fn, np.frag.fs, np.frag.fa};
      return dxfNode("import", written, opt, NodeText(shown));
    }
    if (ext == ".svg") {
      // 2D: read now (OpenSCAD 2021.01: dpi below 0.001 warns and is 72), a polygon node
      // printed as OpenSCAD's import(...) line with center and dpi.
      geom::SvgOptions opt;
      double dpi;
      if (Num(p.Get("dpi"), &dpi)) {
        if (dpi >= kMinSvgDpi)
          opt.dpi = dpi;
        else
          Warning(loc, "Invalid dpi value giving, using default of 72 dpi. Value must be "
                       "positive and >= 0.001");
      }
      const Value* c = p.Get("center");
      opt.center = c && c->IsBool() && c->AsBool();
      np.fileAsWritten = written;
      Node shown;
      shown.kind = NodeKind::kImport;
      shown.params = np;
      std::string text = NodeText(shown);
      const size_t at = text.find(", scale = ");
      if (at != std::string::npos)
        text.insert(at, std::string(", center = ") + (opt.center ? "true" : "false") +
                            ", dpi = " + CsgNumber(opt.dpi));
      std::filesystem::path path = dataFile("import", written);
      std::vector<std::string> warnings;
      geom::Result<geom::Polygon2d> shape = geom::ReadSvg(path.string(), opt, &warnings);
      if (!shape.Ok()) Fail(loc, "import(\"" + written + "\"): " + shape.error);
      for (const std::string& w : warnings) Warning(loc, "import(\"" + written + "\"): " + w);
      NodeParams poly;
      poly.csgText = std::move(text);
      if (shape.value.Empty()) return dag.Make(NodeKind::kGroup, std::move(poly), {}, kFlagNone, 0, loc);
      ShapeToPolygon(shape.value, &poly);
      return dag.Make(NodeKind::kPolygon, std::move(poly), {}, kFlagNone, 0, loc);
    }
    if (ext != ".stl" && ext != ".off" && ext != ".obj" && ext != ".ply" && ext != ".3mf" &&
        ext != ".amf")
      Fail(loc, "import(\"" + written + "\"): unsupported file format '" + ext +
                    "' (bspcsg imports STL, OFF, OBJ, PLY, 3MF, AMF, DXF and SVG)");
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec))
      Fail(loc, "import(\"" + written + "\"): cannot open file '" + path.string() + "'");
    std::filesystem::path canon = std::filesystem::weakly_canonical(path, ec);
    np.file = ec ? path.string() : canon.string();
    np.fileAsWritten = written;
    NoteFileRead(np.file);
    return leaf(NodeKind::kImport);
  }
  if (name == "text") {
    // OpenSCAD 2021.01 TextModule: string parameters that are not strings take their default;
    // the shape is computed here and becomes a polygon node printed as text(...).
    Params p(args);
    auto str = [&](const char* key, const char* dflt) {
      const Value* v = p.Get(key);
      return v && v->IsString() ? v->AsString() : std::string(dflt);
    };
    geom::TextParams tp;
    Fragments f = FragmentsAt(scope);
    tp.fn = f.fn, tp.fa = f.fa, tp.fs = f.fs;
    if (!Num(p.Get("size"), &tp.size)) tp.size = 10;
    if (!Num(p.Get("spacing"), &tp.spacing)) tp.spacing = 1;
    tp.text = str("text", "");
    tp.font = str("font", "");
    tp.direction = str("direction", "");
    tp.language = str("language", "en");
    tp.script = str("script", "");
    tp.halign = str("halign", "left");
    tp.valign = str("valign", "baseline");
    geom::DetectTextProperties(&tp);
    std::string warning;
    geom::Result<geom::Polygon2d> shape = geom::RenderText(tp, &warning);
    if (!shape.Ok()) Fail(loc, shape.error);
    if (!warning.empty()) Warning(loc, warning);
    np.csgText = geom::TextCsg(tp);
    if (shape.value.Empty())
      return dag.Make(NodeKind::kGroup, std::move(np), {}, kFlagNone, 0, loc);
    ShapeToPolygon(shape.value, &np);
    return dag.Make(NodeKind::kPolygon, std::move(np), {}, kFlagNone, 0, loc);
  }
  if (name == "surface") {
    // OpenSCAD 2021.01 SurfaceModule: center/invert only when boolean, convexity when a
    // number; the solid is built here and becomes a polyhedron node printed as surface(...).
    Params p(args);
    Value f = p.Or("file");
    if (!f.IsString() || f.AsString().empty()) Fail(loc, "surface() needs a file name");
    std::string written = f.AsString();
    std::filesystem::path path = dataFile("surface", written);
    const Value* c = p.Get("center");
    const Value* inv = p.Get("invert");
    bool center = c && c->IsBool() && c->AsBool();
    bool invert = inv && inv->IsBool() && inv->AsBool();
    std::string warning;
    geom::Result<geom::HeightMap> map = geom::ReadHeightMap(path.string(), invert, &warning);
    if (!map.Ok()) Fail(loc, map.error);
    if (!warning.empty()) Warning(loc, warning);
    geom::SurfaceMesh mesh = geom::SurfaceSolid(map.value, center);
    np.csgText = "surface(file = \"" + written + "\", center = " + (center ? "true" : "false") +
                 ", invert = " + (invert ? "true" : "false") + ", timestamp = 0)";
    np.convexity = Convexity(p, 1);
    if (mesh.faces.empty()) return dag.Make(NodeKind::kGroup, std::move(np), {}, kFlagNone, 0, loc);
    np.points = std::move(mesh.points);
    np.faces = std::move(mesh.faces);
    return dag.Make(NodeKind::kPolyhedron, std::move(np), {}, kFlagNone, 0, loc);
  }
  for (const char* removed :
       {"import_stl", "import_off", "import_dxf", "dxf_linear_extrude", "dxf_rotate_extrude"}) {
    if (name == removed)
      Fail(loc, name + "() (deprecated in OpenSCAD 2021.01) is not supported by bspcsg");
  }
  // IsBuiltinModule lists a name no branch above implements.
  Fail(loc, "internal error: builtin module '" + name + "' has no implementation");
}

}  // namespace bspcsg::eval
