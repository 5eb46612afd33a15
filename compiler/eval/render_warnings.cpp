// eval/render_warnings.cpp — OpenSCAD 2021.01's render-time dimension warnings (GeometryEvaluator:
// applyToChildren's mixing check, collectChildren2D/3D's ignored children), on the DAG.
#include "render_warnings.h"

#include <unordered_map>
#include <unordered_set>
#include <vector>

namespace bspcsg::eval {
namespace {

constexpr const char* kMixing = "Mixing 2D and 3D objects is not supported";
constexpr const char* kIgnore3d = "Ignoring 3D child object for 2D operation";
constexpr const char* kIgnore2d = "Ignoring 2D child object for 3D operation";

// How a kind treats its children, as GeometryEvaluator visits it.
enum class ChildRule {
  kNone,       // leaves, and projection(cut = false), which ignores 2D children silently
  kUnionLike,  // applyToChildren: the first child's dimension wins, the others are ignored
  kTwoD,       // applyToChildren2D: extrusions and offset take 2D children only
  kThreeD,     // applyToChildren3D: projection(cut = true) takes 3D children only
};

ChildRule RuleOf(const Node& n) {
  switch (n.kind) {
    case NodeKind::kRoot:
    case NodeKind::kGroup:
    case NodeKind::kUnion:
    case NodeKind::kDifference:
    case NodeKind::kIntersection:
    case NodeKind::kHull:
    case NodeKind::kMinkowski:
    case NodeKind::kRender:
    case NodeKind::kMultmatrix:
    case NodeKind::kColor:
    case NodeKind::kResize:
      return ChildRule::kUnionLike;
    case NodeKind::kLinearExtrude:
    case NodeKind::kRotateExtrude:
    case NodeKind::kOffset:
      return ChildRule::kTwoD;
    case NodeKind::kProjection:
      return n.params.cut ? ChildRule::kThreeD : ChildRule::kNone;
    default:
      return ChildRule::kNone;
  }
}

class Reporter {
 public:
  explicit Reporter(front::Diagnostics& diags) : diags_(diags) {}

  // Whether OpenSCAD's geometry for `n` is empty (Geometry::isEmpty), as far as it follows from
  // the parameters: degenerate primitives, and operations without a non-empty child. A boolean
  // whose operands do not overlap is not detected (its emptiness needs the geometry).
  bool IsEmpty(const Node& n) {
    auto it = empty_.find(&n);
    if (it != empty_.end()) return it->second;
    const NodeParams& p = n.params;
    // Only children of the dimension the node takes count (the others are ignored).
    int childDim = n.kind == NodeKind::kLinearExtrude || n.kind == NodeKind::kRotateExtrude ? 2
                   : n.kind == NodeKind::kProjection                                        ? 3
                                                                                            : n.dim;
    auto anyChild = [&](bool firstOnly) {
      for (const Node* c : n.children) {
        if (c->Background() || c->dim == 0 || c->dim != childDim) continue;
        if (!IsEmpty(*c)) return true;
        if (firstOnly) return false;
      }
      return false;
    };
    bool empty;
    switch (n.kind) {
      case NodeKind::kCube:
        empty = !(p.size[0] > 0 && p.size[1] > 0 && p.size[2] > 0);
        break;
      case NodeKind::kSquare:
        empty = !(p.size[0] > 0 && p.size[1] > 0);
        break;
      case NodeKind::kSphere:
      case NodeKind::kCircle:
        empty = !(p.r > 0);
        break;
      case NodeKind::kCylinder:
        empty = !(p.h > 0 && (p.r1 > 0 || p.r2 > 0));
        break;
      case NodeKind::kPolygon:
        empty = p.points.size() < 3;
        break;
      case NodeKind::kPolyhedron:
        empty = p.points.empty() || p.faces.empty();
        break;
      case NodeKind::kImport:
        empty = false;
        break;
      case NodeKind::kLinearExtrude:
        empty = !(p.height > 0) || !anyChild(false);
        break;
      case NodeKind::kDifference:
      case NodeKind::kIntersection: {
        // An empty operand empties an intersection, an empty first operand a difference (a
        // group without geometry or, for an intersection, an ignored child counts).
        bool emptyOperand = false;
        for (const Node* c : n.children) {
          if (c->Background()) continue;
          bool first = n.kind == NodeKind::kDifference;
          if (c->dim == 0 || (!first && (c->dim != n.dim || IsEmpty(*c)))) emptyOperand = true;
          if (first || emptyOperand) break;
        }
        empty = emptyOperand || !anyChild(n.kind == NodeKind::kDifference);
        break;
      }
      default:
        empty = !anyChild(false);
        break;
    }
    empty_.emplace(&n, empty);
    return empty;
  }

  void Visit(const Node& n) {
    if (!seen_.insert(&n).second) return;
    for (const Node* c : n.children) Visit(*c);
    ChildRule rule = RuleOf(n);
    if (rule == ChildRule::kNone) return;
    int dim = rule == ChildRule::kTwoD ? 2 : rule == ChildRule::kThreeD ? 3 : 0;
    // Where child i was written in the first instance of `n` (as OpenSCAD reports it).
    auto at = [&](size_t i) {
      return i < n.childLocs.size() ? n.childLocs[i] : n.children[i]->loc;
    };
    if (rule == ChildRule::kUnionLike) {
      for (size_t i = 0; i < n.children.size(); ++i) {
        const Node* c = n.children[i];
        if (c->Background() || c->dim == 0) continue;
        if (dim == 0) {
          dim = c->dim;
        } else if (c->dim != dim && !IsEmpty(*c)) {
          diags_.Warning(at(i), kMixing);
          break;
        }
      }
    }
    for (size_t i = 0; i < n.children.size(); ++i) {
      const Node* c = n.children[i];
      if (c->Background() || c->dim == 0 || c->dim == dim) continue;
      diags_.Warning(at(i), dim == 2 ? kIgnore3d : kIgnore2d);
    }
  }

 private:
  front::Diagnostics& diags_;
  std::unordered_set<const Node*> seen_;
  std::unordered_map<const Node*, bool> empty_;
};

}  // namespace

void ReportRenderWarnings(const Dag& dag, front::Diagnostics& diags) {
  if (dag.Root()) Reporter(diags).Visit(*dag.Root());
}

}  // namespace bspcsg::eval
