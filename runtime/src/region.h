// region.h — the region R of Alg. 2: a stack of half-spaces inside a box, with an incremental
// feasibility test of its OPEN interior.
//
// Exactness: "non-empty" is only answered with a witness point certified strictly inside every
// half-space (float filter with a proven error bound), or when no certificate of emptiness is
// found (safe: an empty region kept only costs tree size). "Empty" is only answered with an
// exact certificate: a plane and its flip, an empty box, h in front of all eight box corners,
// or a Farkas certificate of at most four half-spaces checked in 256-bit integers.
#pragma once
#include <array>
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "geometry.h"

namespace bspcsg::kernel {

struct RegionStats {
  uint64_t calls = 0, witnessHits = 0, solves = 0, pruned = 0, uncertified = 0;
};

class Region {
 public:
  // box: six half-spaces bounding the model, box[2k]: x_k <= hi, box[2k+1]: x_k >= lo, with
  // unit normals and integer offsets; center strictly inside.
  Region(const PlaneTable* planes, const std::array<HalfSpace, 6>& box, const double center[3],
         double scale);
  // Pushes h if R ∩ h may have a non-empty interior and returns true; returns false (and
  // pushes nothing) when R ∩ h is certified empty.
  bool Push(HalfSpace h);
  void Pop();
  // The last Push kept R ∩ h without a certified witness: the float LP found it empty (no
  // exact certificate) or thinner than its tolerance. Safe to keep; of no measurable volume.
  bool Thin() const { return thin_; }
  // R lies on one side of h's plane by the cheap exact tests of Push (the plane is on the
  // stack, or the box's corners are all on one side): R ∩ h or R ∩ Flip(h) is empty.
  bool OneSidedCheaply(HalfSpace h) const;
  // The side of `plane` the stack keeps: -1 behind (the plane's unflipped half-space is on it),
  // +1 in front (the flipped one), 0 when the plane is not on the stack.
  int SideOnStack(uint32_t plane) const {
    if (plane >= planeCount_.size()) return 0;
    return planeCount_[plane][0] > 0 ? -1 : planeCount_[plane][1] > 0 ? 1 : 0;
  }
  RegionStats stats;

 private:
  struct Constraint {
    double n[3], d;  // unit normal form: n·x + d <= 0
    HalfSpace h;
  };
  struct Undo {
    enum Kind : uint8_t { kDuplicate, kBox, kGeneral };
    HalfSpace h;
    Kind kind;
    int slot;
    HalfSpace oldBox;
    int64_t oldValue;
  };
  Constraint MakeConstraint(HalfSpace h) const;
  void PushCons(const Constraint& c);
  void PopCons();
  void Record(HalfSpace h, Undo::Kind kind, int slot, HalfSpace oldBox, int64_t oldValue);
  void UndoRecord();                             // reverts the last Record (not the witness stacks)
  bool StrictlyInside(const double x[3]) const;  // box and constraints, filter-certified
  void Corners(HalfSpace h, GridPoint* low, GridPoint* high) const;  // box corners: min/max of h
  bool CertifyEmpty(const HalfSpace* hs, int count) const;
  // Float LP over lp_ (box first, then the general constraints): minimise obj·x. Returns false
  // if the float solve finds them infeasible (cert: up to 4 lp_ indices, -1 for none).
  bool SolveMin(const double obj[3], double x[3], int cert[4]);
  bool SolveSubset(const double obj[3], double x[3], int cert[4]);  // over box + work_
  bool Lp2(int planeIdx, const std::vector<int>& order, size_t upto, const double obj[3],
           double x[3], int def[3], int cert[4]);
  bool Lp1(int pi, int pj, int boxUpto, const std::vector<int>& order, size_t upto,
           const double obj[3], const double o[3], const double dir[3], double x[3], int* defK,
           int cert[4]);

  const PlaneTable* planes_;
  std::array<HalfSpace, 6> box_;
  int64_t lo_[3], hi_[3];
  std::vector<Constraint> cons_;  // general (non-box) constraints on the stack
  std::vector<Undo> undo_;
  std::vector<std::array<int, 2>> planeCount_;  // on the stack, by plane id and orientation
  std::array<int, 2>& Count(uint32_t plane) {
    if (plane >= planeCount_.size()) planeCount_.resize(size_t(plane) + 1 + plane / 2);
    return planeCount_[plane];
  }
  std::vector<std::array<double, 3>> witness_;  // witness for each prefix
  std::vector<uint8_t> witnessOk_;
  std::vector<Constraint> lp_;
  double scale_;
  bool thin_ = false;
  uint64_t rng_ = 0x9E3779B97F4A7C15ull;
  std::vector<int> order_;
  std::vector<int> work_;          // SolveMin's working set (indices into cons_) ...
  size_t lpDone_ = 0;              // ... of which this many are in lp_ already
  int def_[3] = {0, 0, 0};         // constraints defining SolveSubset's current optimum
  static constexpr int kHot = 12;  // constraints recent solves found violated: the next seed
                                   // (12: 2-7 % fewer merge instructions than 16 on deep trees)
  std::array<int, kHot> hot_{};
  int hotNext_ = 0;
  std::array<std::vector<double>, 4> soa_;  // cons_'s n and d, one array each (the scan)
};

}  // namespace bspcsg::kernel
