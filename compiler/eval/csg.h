// eval/csg.h — the CSG DAG the evaluator builds: one Node per distinct (kind, parameters,
// modifiers, children). Nodes are made only through Dag::Make, which hash-conses them through a
// unique table, so structurally identical subtrees are one node and the geometry stage can
// compute each once. Node ids are assigned in creation order (children before parents), which
// is deterministic for a given script.
//
// Notes for the geometry stage: children with `background` set (the `%` modifier) are NOT part
// of the result geometry (skip them); `highlight` (`#`) is display only (keep them). A group,
// union, user-module call, for, if, let, echo, assert, children() and the root are unions of
// their children. A node's `dim` is 2 or 3 (0: empty, no geometry).
#pragma once
#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

#include "front/source.h"
#include "value.h"

namespace bspcsg::eval {

enum class NodeKind : uint8_t {
  kRoot,  // the implicit top-level union (not printed by DumpCsg)
  kGroup,
  kUnion,
  kDifference,
  kIntersection,
  kHull,
  kMinkowski,
  kRender,
  kCube,
  kSphere,
  kCylinder,
  kPolyhedron,
  kSquare,
  kCircle,
  kPolygon,
  kLinearExtrude,
  kRotateExtrude,
  kMultmatrix,
  kColor,
  kResize,
  kOffset,
  kProjection,
  kImport,
};
const char* NodeKindName(NodeKind k);  // OpenSCAD's module name: "group", "cube", ...

using Mat4 = std::array<std::array<double, 4>, 4>;  // row-major; column 3 is translation
Mat4 Identity4();
Mat4 Mul4(const Mat4& a, const Mat4& b);  // a · b

// $fn, $fa, $fs in effect where a tessellating node was instantiated.
struct Fragments {
  double fn = 0, fa = 12, fs = 2;
  bool operator==(const Fragments&) const = default;
};

// Parameters of every kind in one struct; each kind uses the fields its comment names.
struct NodeParams {
  Fragments frag;                               // sphere circle cylinder extrudes offset import
  std::array<double, 3> size{1, 1, 1};          // cube (xyz), square (xy)
  bool center = false;                          // cube square cylinder linear_extrude
  double r = 1;                                 // sphere circle; offset r or delta
  double r1 = 1, r2 = 1, h = 1;                 // cylinder
  std::vector<std::array<double, 3>> points;    // polyhedron (xyz), polygon (xy, z = 0)
  std::vector<std::vector<int64_t>> faces;      // polyhedron faces, polygon paths
  bool hasPaths = false;                        // polygon: paths given (else one outline)
  int64_t convexity = 1;                        // polyhedron polygon extrudes minkowski etc.
  double height = 100, twist = 0, angle = 360;  // linear_extrude (height, twist); rotate_extrude
  bool hasTwist = false, hasSlices = false;
  int64_t slices = 1;                         // linear_extrude (if hasSlices)
  std::array<double, 2> scale2{1, 1};         // linear_extrude top scale
  Mat4 matrix = Identity4();                  // multmatrix
  std::array<double, 4> rgba{-1, -1, -1, 1};  // color (-1: default colour)
  std::array<double, 3> newsize{0, 0, 0};     // resize
  std::array<bool, 3> autosize{false, false, false};
  bool offsetDelta = false, chamfer = false;  // offset: r (round) or delta (miter/chamfer)
  bool cut = false;                           // projection
  std::string file;                           // import: resolved path (as opened)
  std::string fileAsWritten;                  // import: the path written in the script
  std::string layer;                          // import
  std::array<double, 2> origin{0, 0};         // import
  double importScale = 1;                     // import
  // text, surface, 2D import: the node's .csg text when its geometry was computed by the
  // evaluator (kind kPolygon/kPolyhedron, or kGroup when empty); printed instead of the kind's.
  std::string csgText;
};

enum NodeFlags : uint8_t { kFlagNone = 0, kFlagHighlight = 1, kFlagBackground = 2 };

struct Node {
  ValueBytesCharge charge;  // its share of kMaxValueBytes (Dag::Make)
  uint32_t id = 0;
  NodeKind kind = NodeKind::kGroup;
  uint8_t dim = 0;    // 2, 3, or 0 for empty
  uint8_t flags = 0;  // NodeFlags
  NodeParams params;
  std::vector<const Node*> children;
  front::SourceLoc loc;  // where the first structurally identical instance was instantiated
  // Where each child was instantiated in that first instance (a child node is shared by all
  // identical instances, so its own `loc` may be elsewhere); empty when not recorded.
  std::vector<front::SourceLoc> childLocs;
  bool Highlight() const { return flags & kFlagHighlight; }
  bool Background() const { return flags & kFlagBackground; }
};

class Dag {
 public:
  Dag() = default;
  Dag(const Dag&) = delete;
  Dag& operator=(const Dag&) = delete;
  Dag(Dag&&) = default;
  Dag& operator=(Dag&&) = default;

  // The only way to create a node: returns the existing node if an identical one exists.
  // `dim` is computed from the kind and children when passed as 0 for non-primitives.
  const Node* Make(NodeKind kind, NodeParams params, std::vector<const Node*> children,
                   uint8_t flags = kFlagNone, uint8_t dim = 0, front::SourceLoc loc = {},
                   std::vector<front::SourceLoc> childLocs = {});

  const Node* Root() const { return root_; }
  void SetRoot(const Node* root) { root_ = root; }
  size_t Size() const { return nodes_.size(); }
  const Node& At(uint32_t id) const { return *nodes_[id]; }

 private:
  std::vector<std::unique_ptr<Node>> nodes_;
  std::unordered_map<std::string, const Node*> unique_;
  const Node* root_ = nullptr;
};

// OpenSCAD's .csg text of the tree under `root` (shared nodes printed at each use). For the
// root node, its children are printed at the top level followed by an empty line, exactly as
// OpenSCAD 2021.01 writes a .csg file.
std::string DumpCsg(const Node& root);
// Each distinct reachable node once, children first: "n3 = multmatrix([...]) {n1, n2}".
std::string DumpDag(const Node& root);
// The OpenSCAD text of one node without children: `cube(size = [1, 1, 1], center = false)`.
// A node parameter's number as OpenSCAD 2021.01's .csg text prints it: through a C++ stream
// (printf's %g: 1e+09, 1e-05), not in a value's form (FormatNumber: 1e+9, 0.00001).
std::string CsgNumber(double d);
std::string NodeText(const Node& n);

}  // namespace bspcsg::eval
