// region.h — the region R of Alg. 2: a stack of half-spaces (bounded by the model box) with an
// incremental feasibility test of its OPEN interior.
//
// Exactness: "non-empty" is only answered with a witness point certified strictly inside every
// half-space (float filter with a proven error bound), or when no certificate of emptiness is
// found (safe: an empty region kept only costs tree size). "Empty" is only answered with an
// exact Farkas certificate of at most four half-spaces checked in 256-bit integers.
#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include "geometry.h"

namespace bspcsg::kernel {

struct RegionStats {
  uint64_t calls = 0, witnessHits = 0, solves = 0, pruned = 0, uncertified = 0;
};

class Region {
 public:
  // box: six half-spaces bounding the model (never popped), center strictly inside them.
  Region(const PlaneTable* planes, const std::array<HalfSpace, 6>& box, const double center[3],
         double scale);
  // Pushes h if R ∩ h may have a non-empty interior and returns true; returns false (and
  // pushes nothing) when R ∩ h is certified empty.
  bool Push(HalfSpace h);
  void Pop();
  size_t Depth() const { return hs_.size(); }
  RegionStats stats;

 private:
  struct Constraint {
    double n[3], d;  // unit normal form: n·x + d <= 0
    HalfSpace h;
  };
  bool StrictlyInside(const double x[3]) const;  // all constraints, filter-certified
  bool CertifyEmpty(const HalfSpace* hs, int count) const;
  // Float LP: minimise obj·x over the constraints. Returns false if the float solve finds the
  // constraints infeasible (cert receives up to 4 constraint indices, -1 for none).
  bool SolveMin(const double obj[3], double x[3], int cert[4]);
  bool Lp2(int planeIdx, const std::vector<int>& order, size_t upto, const double obj[3],
           double x[3], int def[3], int cert[4]);
  bool Lp1(int pi, int pj, int boxUpto, const std::vector<int>& order, size_t upto,
           const double obj[3], const double o[3], const double dir[3], double x[3], int* defK,
           int cert[4]);

  const PlaneTable* planes_;
  std::vector<HalfSpace> hs_;
  std::vector<Constraint> cons_;
  std::vector<std::array<double, 3>> witness_;  // witness for each prefix
  std::vector<uint8_t> witnessOk_;
  double scale_;
  uint64_t rng_ = 0x9E3779B97F4A7C15ull;
  std::vector<int> order_;
};

}  // namespace bspcsg::kernel
