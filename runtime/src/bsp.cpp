// bsp.cpp — the unique table behind MakeNode, and exact polygon splitting.
#include "bsp.h"

#include <algorithm>

namespace bspcsg::kernel {

namespace {
inline size_t HashTriple(uint32_t p, uint32_t a, uint32_t b) {
  uint64_t h = uint64_t(p) * 0x9E3779B97F4A7C15ull ^ uint64_t(a) * 0xC2B2AE3D27D4EB4Full ^
               (uint64_t(b) << 32 | b) * 0x165667B19E3779F9ull;
  h ^= h >> 29;
  h *= 0xBF58476D1CE4E5B9ull;
  return size_t(h ^ (h >> 32));
}
}  // namespace

NodeArena::NodeArena() {
  nodes_.push_back({0, kOut, kOut, 0});  // OUT
  nodes_.push_back({0, kIn, kIn, 0});    // IN
  slots_.assign(1 << 12, 0);
  mask_ = slots_.size() - 1;
}

void NodeArena::Grow() {
  std::vector<uint32_t> old(slots_.size() * 2, 0);
  old.swap(slots_);
  mask_ = slots_.size() - 1;
  for (uint32_t s : old) {
    if (!s) continue;
    const Node& N = nodes_[s - 1];
    size_t i = HashTriple(N.plane, N.below, N.above) & mask_;
    while (slots_[i]) i = (i + 1) & mask_;
    slots_[i] = s;
  }
}

NodeId NodeArena::MakeNode(HalfSpace h, NodeId in, NodeId out) {
  if (in == out) return in;  // make(h, A, A) = A
  uint32_t p = PlaneOf(h);
  NodeId below = IsFlipped(h) ? out : in;
  NodeId above = IsFlipped(h) ? in : out;
  size_t i = HashTriple(p, below, above) & mask_;
  while (uint32_t s = slots_[i]) {
    const Node& N = nodes_[s - 1];
    if (N.plane == p && N.below == below && N.above == above) return s - 1;
    i = (i + 1) & mask_;
  }
  NodeId id = NodeId(nodes_.size());
  nodes_.push_back({p, below, above, 1 + std::max(nodes_[below].height, nodes_[above].height)});
  slots_[i] = id + 1;
  if (nodes_.size() * 2 > slots_.size()) Grow();
  return id;
}

PolySide ClassifyPoly(const Poly& p, HalfSpace h, const VertexTable& verts, int* spanCount) {
  if (PlaneOf(p.support) == PlaneOf(h)) return PolySide::kCoplanar;
  bool back = false, front = false;
  for (VertexId v : p.v) {
    int s = verts.Side(h, v);
    if (s < 0) back = true;
    if (s > 0) front = true;
    if (back && front) return PolySide::kSpanning;
  }
  if (back) return PolySide::kBack;
  if (front) return PolySide::kFront;
  return PolySide::kCoplanar;  // unreachable for interned planes; kept for safety
}

PolySide SplitPoly(const Poly& p, HalfSpace h, VertexTable& verts, Poly* back, Poly* front) {
  if (PlaneOf(p.support) == PlaneOf(h)) return PolySide::kCoplanar;
  const size_t n = p.v.size();
  int8_t sideBuf[64];
  std::vector<int8_t> sideVec;
  int8_t* s = sideBuf;
  if (n > 64) {
    sideVec.resize(n);
    s = sideVec.data();
  }
  for (size_t i = 0; i < n; ++i) s[i] = int8_t(verts.Side(h, p.v[i]));
  return SplitPolySided(p, h, verts, s, back, front);
}

PolySide SplitPolySided(const Poly& p, HalfSpace h, VertexTable& verts, const int8_t* s,
                        Poly* back, Poly* front) {
  if (PlaneOf(p.support) == PlaneOf(h)) return PolySide::kCoplanar;
  const size_t n = p.v.size();
  bool anyBack = false, anyFront = false;
  for (size_t i = 0; i < n; ++i) {
    anyBack |= s[i] < 0;
    anyFront |= s[i] > 0;
  }
  if (!anyFront) return anyBack ? PolySide::kBack : PolySide::kCoplanar;
  if (!anyBack) return PolySide::kFront;
  back->support = front->support = p.support;
  back->tag = front->tag = p.tag;
  back->v.clear(), back->e.clear(), front->v.clear(), front->e.clear();
  const uint32_t sp = PlaneOf(p.support), hp = PlaneOf(h);
  const HalfSpace hf = Flip(h);
  for (size_t i = 0; i < n; ++i) {
    size_t j = i + 1 == n ? 0 : i + 1;
    int si = s[i], sj = s[j];
    // Back piece: vertices with s <= 0; it leaves along h where the boundary goes to the front.
    if (si <= 0) {
      back->v.push_back(p.v[i]);
      back->e.push_back(sj > 0 && si == 0 ? h : p.e[i]);
    }
    if (si >= 0) {
      front->v.push_back(p.v[i]);
      front->e.push_back(sj < 0 && si == 0 ? hf : p.e[i]);
    }
    if ((si < 0 && sj > 0) || (si > 0 && sj < 0)) {
      VertexId x = verts.AddIntersection(sp, PlaneOf(p.e[i]), hp);
      if (si < 0) {  // leaving the back side: back continues along h, front enters on e[i]
        back->v.push_back(x);
        back->e.push_back(h);
        front->v.push_back(x);
        front->e.push_back(p.e[i]);
      } else {  // leaving the front side
        front->v.push_back(x);
        front->e.push_back(hf);
        back->v.push_back(x);
        back->e.push_back(p.e[i]);
      }
    }
  }
  return PolySide::kSpanning;
}

void FlipPoly(Poly* p) {
  // Reverse the cycle: new v'[k] = v[n-1-k]; edge v'[k] → v'[k+1] is old edge (n-2-k).
  p->support = Flip(p->support);
  const size_t n = p->v.size();
  std::reverse(p->v.begin(), p->v.end());
  SmallVec<HalfSpace, 8> e(n);
  for (size_t k = 0; k < n; ++k) e[k] = p->e[(2 * n - 2 - k) % n];
  p->e.swap(e);
}

}  // namespace bspcsg::kernel
