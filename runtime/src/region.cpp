// region.cpp — feasibility of the open region R ∩ h. In order of cost: the plane is already on
// the stack (same side: nothing to do; other side: empty); an axis-aligned half-space tightens
// the region's box; the eight corners of the box decide h alone (all in front: empty; all
// behind: h is redundant); the parent's witness is strictly behind h; otherwise a float Seidel
// LP (by constraint generation over a small working set when R is deep) finds a new witness
// (certified by the filter) or an emptiness candidate whose Farkas certificate is checked
// exactly. An empty answer is never given without a certificate.
#include "region.h"

#include <algorithm>
#include <cmath>

namespace bspcsg::kernel {

using exact::Int256;

namespace {
constexpr double kBigFactor = 8.0;  // artificial LP bounds: this many times the model scale
constexpr int kWorkSeed = 2;  // newest constraints in the first working set (with the hot ones)
constexpr int kWorkGrow = 1;  // violated constraints added per round (measured: 1, the
                              // first found newest-first, beats 2, 4 and 8 on deep regions)
constexpr int kWorkAll = 16;  // up to this many constraints one Seidel pass over all is cheaper

inline double Dot(const double a[3], const double b[3]) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
inline void Cross(const double a[3], const double b[3], double r[3]) {
  r[0] = a[1] * b[2] - a[2] * b[1];
  r[1] = a[2] * b[0] - a[0] * b[2];
  r[2] = a[0] * b[1] - a[1] * b[0];
}
inline bool Normalize(double v[3]) {
  double l = std::sqrt(Dot(v, v));
  if (l < 1e-300) return false;
  for (int i = 0; i < 3; ++i) v[i] /= l;
  return true;
}
}  // namespace

Region::Region(const PlaneTable* planes, const std::array<HalfSpace, 6>& box,
               const double center[3], double scale)
    : planes_(planes), box_(box), scale_(scale) {
  for (int k = 0; k < 3; ++k) {
    hi_[k] = int64_t(-planes_->Get(PlaneOf(box[2 * k])).d);
    lo_[k] = int64_t(-planes_->Get(PlaneOf(box[2 * k + 1])).d);
    ++Count(PlaneOf(box[2 * k]))[box[2 * k] & 1];
    ++Count(PlaneOf(box[2 * k + 1]))[box[2 * k + 1] & 1];
  }
  witness_.push_back({center[0], center[1], center[2]});
  witnessOk_.push_back(1);
}

Region::Constraint Region::MakeConstraint(HalfSpace h) const {
  const Plane& P = planes_->Get(PlaneOf(h));
  const double s = IsFlipped(h) ? -1 : 1;
  return {{s * P.un[0], s * P.un[1], s * P.un[2]}, s * P.ud, h};
}

void Region::UndoRecord() {
  const Undo& u = undo_.back();
  --planeCount_[PlaneOf(u.h)][u.h & 1];  // Record made the slot
  if (u.kind == Undo::kGeneral) {
    PopCons();
  } else if (u.kind == Undo::kBox) {
    box_[u.slot] = u.oldBox;
    (u.slot & 1 ? lo_ : hi_)[u.slot >> 1] = u.oldValue;
  }
  undo_.pop_back();
}

void Region::Pop() {
  UndoRecord();
  witness_.pop_back();
  witnessOk_.pop_back();
}

bool Region::StrictlyInside(const double x[3]) const {
  for (int k = 0; k < 3; ++k)
    if (!(x[k] > double(lo_[k]) && x[k] < double(hi_[k]))) return false;
  for (const Constraint& c : cons_) {
    double err, v = planes_->EvalFloat(c.h, x, &err);
    if (!(v < -err)) return false;
  }
  return true;
}

bool Region::CertifyEmpty(const HalfSpace* hsIn, int count) const {
  // Pad with box half-spaces (a zero multiplier is allowed) to exactly four constraints.
  std::array<std::array<HalfSpace, 4>, 12> tries;  // at most 10 (two given, two of the box)
  int ntries = 0;
  if (count == 4) {
    tries[ntries++] = {hsIn[0], hsIn[1], hsIn[2], hsIn[3]};
  } else if (count == 3) {
    for (int b = 0; b < 6; ++b) tries[ntries++] = {hsIn[0], hsIn[1], hsIn[2], box_[b]};
  } else if (count == 2) {
    for (int b = 0; b < 6; ++b)
      for (int c = b + 2; c < 6; ++c) tries[ntries++] = {hsIn[0], hsIn[1], box_[b], box_[c]};
  } else {
    return false;
  }
  for (int ti = 0; ti < ntries; ++ti) {
    const auto& t = tries[size_t(ti)];
    int64_t m[4][3];
    exact::Int128 e[4];
    for (int j = 0; j < 4; ++j) {
      const Plane& P = planes_->Get(PlaneOf(t[j]));
      int64_t s = IsFlipped(t[j]) ? -1 : 1;
      for (int k = 0; k < 3; ++k) m[j][k] = s * P.n[k];
      e[j] = s * P.d;
    }
    // Float filter: each λ_j = ±det of three normals (entries |x| <= 2^53, exact in double)
    // within 8 eps of its permanent, Σ λ_j e_j likewise; the exact path below only when a sign
    // is uncertain.
    {
      double lf[4], lerr[4];
      bool sure = true;
      int fpos = 0, fneg = 0;
      for (int j = 0; j < 4 && sure; ++j) {
        const int64_t* r[3];
        int q = 0;
        for (int k = 0; k < 4; ++k)
          if (k != j) r[q++] = m[k];
        double a[3], b[3], c[3];
        for (int k = 0; k < 3; ++k)
          a[k] = double(r[0][k]), b[k] = double(r[1][k]), c[k] = double(r[2][k]);
        double d = a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) +
                   a[2] * (b[0] * c[1] - b[1] * c[0]);
        double perm = std::fabs(a[0]) * (std::fabs(b[1] * c[2]) + std::fabs(b[2] * c[1])) +
                      std::fabs(a[1]) * (std::fabs(b[0] * c[2]) + std::fabs(b[2] * c[0])) +
                      std::fabs(a[2]) * (std::fabs(b[0] * c[1]) + std::fabs(b[1] * c[0]));
        lerr[j] = 8 * exact::kUnitRoundoff * perm;
        lf[j] = (j & 1) ? -d : d;
        if (std::fabs(lf[j]) <= lerr[j]) {
          sure = lf[j] == 0 && lerr[j] == 0;  // exactly zero only if every term is
          if (!sure) break;
          continue;
        }
        fpos += lf[j] > 0;
        fneg += lf[j] < 0;
      }
      if (sure) {
        if ((fpos && fneg) || (!fpos && !fneg)) continue;  // not a certificate
        double sum = 0, serr = 0;
        for (int j = 0; j < 4; ++j) {
          double ej = double(e[j]);
          double t = lf[j] * ej;
          sum += t;
          serr += lerr[j] * std::fabs(ej) + 4 * exact::kUnitRoundoff * std::fabs(t);
        }
        serr = (serr + 8 * exact::kUnitRoundoff * std::fabs(sum)) * (1 + 8 * exact::kUnitRoundoff);
        if (fneg) sum = -sum;
        if (sum > serr) return true;
        if (sum < -serr) continue;
      }
    }
    Int256 lambda[4];
    int pos = 0, neg = 0;
    for (int j = 0; j < 4; ++j) {
      const int64_t* r[3];
      int q = 0;
      for (int k = 0; k < 4; ++k)
        if (k != j) r[q++] = m[k];
      lambda[j] = exact::Det3(r[0], r[1], r[2]);
      if (j & 1) lambda[j] = -lambda[j];
      pos += lambda[j].sign() > 0;
      neg += lambda[j].sign() < 0;
    }
    if ((pos && neg) || (!pos && !neg)) continue;
    Int256 sum = 0;
    for (int j = 0; j < 4; ++j) sum += lambda[j] * exact::Wide(e[j]);
    if (neg) sum = -sum;
    if (sum.sign() >= 0) return true;  // Σλn = 0, Σλd >= 0, λ >= 0: open region empty
  }
  return false;
}

bool Region::Lp1(int pi, int pj, int boxUpto, const std::vector<int>& order, size_t upto,
                 const double obj[3], const double o[3], const double dir[3], double x[3],
                 int* defK, int cert[4]) {
  // Constraints: box[0..boxUpto), order[0..upto); the line lies on constraints pi and pj.
  // (Seidel: only constraints processed before pj, or a partial optimum may look infeasible.)
  const double big = kBigFactor * scale_, tol = 1e-11 * scale_;
  double lo = -big, hi = big;
  int loC = -1, hiC = -1;
  auto visit = [&](int c) -> bool {
    if (c == pi || c == pj) return true;
    const Constraint& C = lp_[c];
    double a = Dot(C.n, dir), b = Dot(C.n, o) + C.d;
    if (std::fabs(a) < 1e-13) {
      if (b > tol) {
        cert[0] = pi, cert[1] = pj, cert[2] = c, cert[3] = -1;
        return false;
      }
      return true;
    }
    double w = -b / a;
    if (a > 0) {
      if (w < hi) hi = w, hiC = c;
    } else {
      if (w > lo) lo = w, loC = c;
    }
    return true;
  };
  for (int c = 0; c < boxUpto; ++c)
    if (!visit(c)) return false;
  for (size_t t = 0; t < upto; ++t)
    if (!visit(order[t])) return false;
  if (lo > hi + tol) {
    cert[0] = pi, cert[1] = pj, cert[2] = loC, cert[3] = hiC;
    return false;
  }
  double cd = Dot(obj, dir);
  double w = cd > 0 ? lo : (cd < 0 ? hi : lo);
  *defK = cd > 0 ? loC : (cd < 0 ? hiC : loC);
  for (int i = 0; i < 3; ++i) x[i] = o[i] + w * dir[i];
  return true;
}

bool Region::Lp2(int pi, const std::vector<int>& order, size_t upto, const double obj[3],
                 double x[3], int def[3], int cert[4]) {
  const Constraint& P = lp_[pi];
  const double big = kBigFactor * scale_, tol = 1e-11 * scale_;
  double s[3], t[3];
  double on = Dot(obj, P.n);
  for (int i = 0; i < 3; ++i) s[i] = obj[i] - on * P.n[i];
  if (!Normalize(s)) {
    double a[3] = {1, 0, 0};
    if (std::fabs(P.n[0]) > 0.9) a[0] = 0, a[1] = 1;
    Cross(P.n, a, s);
    Normalize(s);
  }
  Cross(P.n, s, t);
  double o[3] = {-P.d * P.n[0], -P.d * P.n[1], -P.d * P.n[2]};
  // Start at the corner of an artificial square on the plane that minimises obj (along -s).
  for (int i = 0; i < 3; ++i) x[i] = o[i] - big * s[i] - big * t[i];
  int defJ = -1, defK = -1;
  auto handle = [&](int c, size_t prefixUpto, bool inBox) -> bool {
    if (c == pi) return true;
    const Constraint& C = lp_[c];
    if (Dot(C.n, x) + C.d <= tol) return true;
    double dir[3];
    Cross(P.n, C.n, dir);
    double len2 = Dot(dir, dir);
    if (len2 < 1e-24) {  // parallel to the plane and violated at x: violated on all of it?
      if (Dot(C.n, o) + C.d > tol && Dot(C.n, P.n) > 0) {
        cert[0] = pi, cert[1] = c, cert[2] = cert[3] = -1;
        return false;
      }
      if (Dot(C.n, P.n) < 0 && -P.d * Dot(C.n, P.n) + C.d > tol) {
        cert[0] = pi, cert[1] = c, cert[2] = cert[3] = -1;
        return false;
      }
      return true;  // float noise: ignore
    }
    double u[3] = {dir[0], dir[1], dir[2]};
    // A point on both planes: (h1 (n2 × u) + h2 (u × n1)) / |u|^2 with h = -d.
    double n2xu[3], uxn1[3], lp[3];
    Cross(C.n, u, n2xu);
    Cross(u, P.n, uxn1);
    for (int i = 0; i < 3; ++i) lp[i] = (-P.d * n2xu[i] - C.d * uxn1[i]) / len2;
    Normalize(u);
    double nx[3];
    int k = -1;
    // The 1-D problem sees only the constraints processed before c.
    if (!Lp1(pi, c, inBox ? c : 6, order, inBox ? 0 : prefixUpto, obj, lp, u, nx, &k, cert))
      return false;
    for (int i = 0; i < 3; ++i) x[i] = nx[i];
    defJ = c, defK = k;
    return true;
  };
  for (int c = 0; c < 6; ++c)
    if (!handle(c, 0, true)) return false;
  for (size_t q = 0; q < upto; ++q)
    if (!handle(order[q], q, false)) return false;
  def[0] = pi, def[1] = defJ, def[2] = defK;
  return true;
}

void Region::PushCons(const Constraint& c) {
  cons_.push_back(c);
  for (int k = 0; k < 3; ++k) soa_[k].push_back(c.n[k]);
  soa_[3].push_back(c.d);
}

void Region::PopCons() {
  cons_.pop_back();
  for (auto& v : soa_) v.pop_back();
}

bool Region::SolveMin(const double obj[3], double x[3], int cert[4]) {
  // Constraint generation: a Seidel LP over a small working set (the newest constraints, which
  // bound a deep cell most tightly, and those recent solves found violated), then the
  // constraints of R checked at its optimum, newest first; the first violated one joins the set
  // and it is solved again. An infeasible working set is a subset of R, so its certificate is one
  // of R; a working optimum that no constraint violates is R's optimum. (Members of the set are
  // satisfied at its optimum up to the LP's tolerance; one flagged by float noise is not added
  // twice.)
  const int nc = int(cons_.size());
  work_.clear();
  lpDone_ = 0;
  if (nc <= kWorkAll) {
    for (int c = 0; c < nc; ++c) work_.push_back(c);
  } else {
    for (int c = nc - kWorkSeed; c < nc; ++c) work_.push_back(c);
    for (int c : hot_)
      if (c < nc - kWorkSeed && std::find(work_.begin(), work_.end(), c) == work_.end())
        work_.push_back(c);
  }
  const double tol = 1e-11 * scale_;
  const double* nx = soa_[0].data();
  const double* ny = soa_[1].data();
  const double* nz = soa_[2].data();
  const double* nd = soa_[3].data();
  while (true) {
    if (!SolveSubset(obj, x, cert)) return false;
    if (nc <= kWorkAll) return true;
    int added = 0;
    int worst[kWorkGrow];
    const double x0 = x[0], x1 = x[1], x2 = x[2];
    // Newest first (a deep cell's tightest constraints); the first kWorkGrow violated ones join
    // the set, so only the round that finds none scans the whole stack (picking the most
    // violated cost a full scan every round: 21 % more merge instructions on Beethoven ∩ Sphere
    // with the fewest-splits trees).
    for (int c = nc - 1; c >= 0 && added < kWorkGrow; --c) {
      double v = nx[c] * x0 + ny[c] * x1 + nz[c] * x2 + nd[c];
      if (v <= tol) continue;
      if (std::find(work_.begin(), work_.end(), c) != work_.end()) continue;  // float noise
      worst[added++] = c;
    }
    if (added == 0) return true;
    for (int k = 0; k < added; ++k) {
      work_.push_back(worst[k]);
      hot_[hotNext_] = worst[k];
      hotNext_ = (hotNext_ + 1) % kHot;
    }
  }
}

bool Region::SolveSubset(const double obj[3], double x[3], int cert[4]) {
  // Seidel's incremental step: the optimum so far satisfies lp_[order_[0..t)]; each further
  // constraint that it violates moves it onto that constraint's plane (Lp2). New working-set
  // members are appended and the loop continues from where it stopped (the order is random
  // only within each batch: that affects the expected time, not the answer).
  if (work_.empty() || lpDone_ == 0) {
    lp_.clear();
    for (HalfSpace h : box_) lp_.push_back(MakeConstraint(h));
    order_.clear();
    for (int k = 0; k < 3; ++k) x[k] = obj[k] > 0 ? double(lo_[k]) : double(hi_[k]);
    def_[0] = obj[0] > 0 ? 1 : 0, def_[1] = obj[1] > 0 ? 3 : 2, def_[2] = obj[2] > 0 ? 5 : 4;
  }
  const size_t start = order_.size();
  for (size_t w = lpDone_; w < work_.size(); ++w) {
    order_.push_back(int(lp_.size()));
    lp_.push_back(cons_[size_t(work_[w])]);
  }
  lpDone_ = work_.size();
  for (size_t i = order_.size(); i > start + 1; --i) {  // deterministic shuffle (xorshift)
    rng_ ^= rng_ << 13, rng_ ^= rng_ >> 7, rng_ ^= rng_ << 17;
    std::swap(order_[i - 1], order_[start + rng_ % (i - start)]);
  }
  const double tol = 1e-11 * scale_;
  for (size_t t = start; t < order_.size(); ++t) {
    const Constraint& C = lp_[order_[t]];
    if (Dot(C.n, x) + C.d <= tol) continue;
    if (!Lp2(order_[t], order_, t, obj, x, def_, cert)) return false;
  }
  cert[0] = def_[0], cert[1] = def_[1], cert[2] = def_[2], cert[3] = -1;
  return true;
}

void Region::Record(HalfSpace h, Undo::Kind kind, int slot, HalfSpace oldBox, int64_t oldValue) {
  ++Count(PlaneOf(h))[h & 1];
  undo_.push_back({h, kind, slot, oldBox, oldValue});
}

void Region::Corners(HalfSpace h, GridPoint* low, GridPoint* high) const {
  // An affine function takes its extremes over a box at two corners, chosen per axis by the
  // sign of its normal.
  const Plane& P = planes_->Get(PlaneOf(h));
  for (int k = 0; k < 3; ++k) {
    const bool up = (P.n[k] > 0) != IsFlipped(h);  // h's value grows with x_k
    (*low)[k] = up ? lo_[k] : hi_[k];
    (*high)[k] = up ? hi_[k] : lo_[k];
  }
}

bool Region::OneSidedCheaply(HalfSpace h) const {
  if (SideOnStack(PlaneOf(h)) != 0) return true;
  GridPoint low, high;
  Corners(h, &low, &high);
  return planes_->SideOfGrid(h, low) >= 0 || planes_->SideOfGrid(h, high) <= 0;
}

bool Region::Push(HalfSpace h) {
  ++stats.calls;
  thin_ = false;
  const uint32_t p = PlaneOf(h);
  const auto& w = witness_.back();
  const bool wOk = witnessOk_.back();
  auto keep = [&](Undo::Kind kind) {  // pushed; the parent's witness stays valid
    Record(h, kind, 0, 0, 0);
    witness_.push_back(w);
    witnessOk_.push_back(wOk);
    return true;
  };
  // 1. The same plane is already on the stack.
  if (p < planeCount_.size()) {
    const std::array<int, 2>& pc = planeCount_[p];
    if (pc[(h & 1) ^ 1] > 0) {  // h and Flip(h): interiors are disjoint
      ++stats.pruned;
      return false;
    }
    if (pc[h & 1] > 0) {
      ++stats.witnessHits;
      return keep(Undo::kDuplicate);
    }
  }
  const Plane& P = planes_->Get(p);
  Constraint C = MakeConstraint(h);
  // 2. Axis-aligned unit planes tighten the box: x_k <= v or x_k >= v with v = -d.
  int axis = -1;
  for (int k = 0; k < 3; ++k)
    if (P.n[k] == 1 && P.n[(k + 1) % 3] == 0 && P.n[(k + 2) % 3] == 0) axis = k;
  bool boxed = false;
  if (axis >= 0) {
    const int64_t v = int64_t(-P.d);
    const bool upper = !IsFlipped(h);
    const int slot = 2 * axis + (upper ? 0 : 1);
    if (upper ? v >= hi_[axis] : v <= lo_[axis]) {
      ++stats.witnessHits;
      return keep(Undo::kDuplicate);  // the box is already tighter
    }
    if (upper ? v <= lo_[axis] : v >= hi_[axis]) {
      ++stats.pruned;
      return false;
    }
    Record(h, Undo::kBox, slot, box_[slot], upper ? hi_[axis] : lo_[axis]);
    box_[slot] = h;
    (upper ? hi_ : lo_)[axis] = v;
    boxed = true;
  } else {
    // 3. The corners of the box decide h alone: h's lowest corner in front of (or on) h
    // empties R ∩ h, its highest corner behind h makes h redundant.
    GridPoint low, high;
    Corners(h, &low, &high);
    if (planes_->SideOfGrid(h, low) >= 0) {  // box ∩ {h < 0} is empty, so is R ∩ h
      ++stats.pruned;
      return false;
    }
    if (planes_->SideOfGrid(h, high) < 0) {  // the box lies strictly behind h: h adds nothing
      ++stats.witnessHits;
      return keep(Undo::kDuplicate);
    }
  }
  // 4. The parent's witness.
  if (wOk) {
    double err, v = planes_->EvalFloat(h, w.data(), &err);
    if (v < -err) {
      ++stats.witnessHits;
      if (!boxed) {
        Record(h, Undo::kGeneral, 0, 0, 0);
        PushCons(C);
      }
      witness_.push_back(w);
      witnessOk_.push_back(1);
      return true;
    }
  }
  // 5. Solve: the deepest point into h of the region (for a box push, R already holds h).
  ++stats.solves;
  double q[3];
  int cert[4];
  bool feasible = SolveMin(C.n, q, cert);
  auto certified = [&](bool withH) {
    HalfSpace ids[4];
    int n = 0;
    if (withH) ids[n++] = h;
    for (int i = 0; i < 4 && n < 4; ++i)
      if (cert[i] >= 0) ids[n++] = lp_[cert[i]].h;
    return CertifyEmpty(ids, n);
  };
  auto reject = [&] {  // undo a box push
    ++stats.pruned;
    if (boxed) UndoRecord();  // the box push was recorded before the solve
    return false;
  };
  const double tolSmall = 1e-9 * scale_;
  bool ok = false;
  double cand[3] = {w[0], w[1], w[2]};
  if (!feasible) {
    if (certified(false)) return reject();
  } else {
    double hq = Dot(C.n, q) + C.d;
    if (hq > -tolSmall) {
      if (cert[1] >= 0 && cert[2] >= 0 && certified(true)) return reject();
    } else if (wOk) {
      if (!boxed) PushCons(C);
      double hp = Dot(C.n, w.data()) + C.d;
      double t0 = hp / (hp - hq);
      for (double t : {0.5, t0 + (1 - t0) * 0.5, t0 + (1 - t0) * 0.9}) {
        if (t <= t0 || t >= 1) continue;
        for (int i = 0; i < 3; ++i) cand[i] = w[i] + t * (q[i] - w[i]);
        if (StrictlyInside(cand)) {
          ok = true;
          break;
        }
      }
      if (!boxed) PopCons();
    }
  }
  if (!ok) ++stats.uncertified, thin_ = true;
  if (!boxed) {
    Record(h, Undo::kGeneral, 0, 0, 0);
    PushCons(C);
  }
  witness_.push_back({cand[0], cand[1], cand[2]});
  witnessOk_.push_back(ok ? 1 : 0);
  return true;
}

}  // namespace bspcsg::kernel
