// exact.h — bit budgets and exact integer arithmetic for plane-based geometry.
//
// Notation: grid coordinates are integers with |x| <= 2^25 (Kernel::kGridBits = 26, signed).
//   plane      n·x + d = 0, n from a cross product of grid differences, d = -n·p
//   |n_i|      <= 2 * 2^26 * 2^26        = 2^53      (kNormalBits)
//   |d|        <= 3 * 2^53 * 2^25        < 2^80      (kOffsetBits)
//   vertex     homogeneous (X, Y, Z, W) of three planes by Cramer's rule
//   |W|        <= 6 * (2^53)^3           < 2^162     (kDetBits)
//   |X|        <= 6 * (2^53)^2 * 2^80    < 2^189     (kCoordBits)
//   classify   n·X + d·W                 < 2^244     (kClassifyBits)
//   Farkas     sum of lambda_i d_i, lambda = 3x3 dets of normals: < 2^244
// All fit a signed 256-bit integer; the static_asserts below keep the budget honest.
#pragma once
#include <boost/multiprecision/cpp_int.hpp>
#include <cmath>
#include <cstdint>

namespace bspcsg::exact {

using Int256 = boost::multiprecision::int256_t;
using Int128 = __int128;

// Unit roundoff of IEEE double (2^-53): the float filters' error bounds are multiples of it.
constexpr double kUnitRoundoff = 0x1p-53;

constexpr int kGridBits = 26;
constexpr int kNormalBits = 2 * kGridBits + 1;
constexpr int kOffsetBits = kNormalBits + kGridBits + 2;
constexpr int kDetBits = 3 * kNormalBits + 3;
constexpr int kCoordBits = 2 * kNormalBits + kOffsetBits + 3;
constexpr int kClassifyBits = kNormalBits + kCoordBits + 2;
static_assert(kNormalBits <= 62, "normals must fit int64");
static_assert(kOffsetBits <= 126, "offsets must fit int128");
static_assert(kClassifyBits <= 255, "classification must fit int256");
static_assert(kOffsetBits + kDetBits + 2 <= 255, "Farkas sums must fit int256");

inline int Sign(const Int256& v) { return v.sign(); }
inline int Sign(Int128 v) { return (v > 0) - (v < 0); }
inline int Sign(int64_t v) { return (v > 0) - (v < 0); }
inline int Sign(double v) { return (v > 0) - (v < 0); }

inline Int256 Wide(Int128 v) {
  bool neg = v < 0;
  unsigned __int128 u = neg ? (unsigned __int128)(-(v + 1)) + 1 : (unsigned __int128)v;
  Int256 r = Int256(uint64_t(u >> 64));
  r <<= 64;
  r += uint64_t(u);
  return neg ? Int256(-r) : r;
}

inline double ToDouble(Int128 v) { return double(v); }
inline double ToDouble(const Int256& v) { return v.convert_to<double>(); }

// 3x3 determinant of int64 rows (each |entry| < 2^62 is not required; budget checked by caller).
inline Int256 Det3(const int64_t a[3], const int64_t b[3], const int64_t c[3]) {
  auto m = [](int64_t x, int64_t y) { return Int256(x) * Int256(y); };
  Int256 c0 = m(b[1], c[2]) - m(b[2], c[1]);
  Int256 c1 = m(b[0], c[2]) - m(b[2], c[0]);
  Int256 c2 = m(b[0], c[1]) - m(b[1], c[0]);
  return Int256(a[0]) * c0 - Int256(a[1]) * c1 + Int256(a[2]) * c2;
}

// Correctly rounded num/den (den != 0) by 256-bit division (RoundedQuotient's slow path).
inline double RoundedQuotientByDivision(const Int256& num, const Int256& den) {
  if (num == 0) return 0.0;
  bool neg = (num.sign() < 0) != (den.sign() < 0);
  using U = boost::multiprecision::uint256_t;
  U n = U(abs(num)), d = U(abs(den));
  int nb = int(msb(n)), db = int(msb(d));
  // Scale so the quotient has at least 64 significant bits: q = floor(n * 2^s / d).
  int s = 66 - (nb - db);
  U q, r;
  if (s >= 0) {
    // n * 2^s may overflow 256 bits only if nb + s > 255: then shift d instead.
    if (nb + s <= 254) {
      n <<= s;
    } else {
      int excess = nb + s - 254;
      n <<= (s - excess);
      d >>= excess;  // loses low bits of d only when d is huge; keep sticky below
    }
  } else {
    d <<= -s;
  }
  divide_qr(n, d, q, r);
  // Reduce q to 62 bits + sticky, then convert (uint64 → double rounds to nearest even).
  int qb = int(msb(q));
  int drop = qb > 61 ? qb - 61 : 0;
  bool sticky = r != 0;
  if (drop > 0) {
    U mask = (U(1) << drop) - 1;
    if ((q & mask) != 0) sticky = true;
    q >>= drop;
  }
  uint64_t top = q.convert_to<uint64_t>();
  top = (top << 1) | (sticky ? 1 : 0);
  double v = std::ldexp(double(top), drop - s - 1);
  return neg ? -v : v;
}


// |v| = (top + f) * 2^shift with 2^63 <= top < 2^64 and 0 <= f < 1 (v != 0): its 64 leading bits.
inline uint64_t LeadingBits(const Int256& v, int* shift) {
  using U = boost::multiprecision::uint256_t;
  U u = U(abs(v));
  int b = int(msb(u));
  *shift = b - 63;
  return static_cast<uint64_t>(*shift >= 0 ? U(u >> *shift) : U(u << -*shift));
}

// Correctly rounded num/den (den != 0) to double: the same rational always gives the same
// double, whatever its representation, so exact points weld to identical output coordinates.
// First in 64-bit integers: q = floor(n 2^63 / d) of the leading bits of each is within 2^-61
// relative of num/den (two truncations below 2^-63, the floor below 2^-62); when q ± q/2^59
// round to one double, so does num/den (rounding is monotone; the scaling by 2^k is exact).
// Otherwise (num/den within 2^-59 of a midpoint between doubles: rare) the division decides.
// The fast path on the leading bits n·2^sn of |num| and d·2^sd of |den|: false when the
// quotient is too near a midpoint to decide.
inline bool RoundedFromLeadingBits(uint64_t n, int sn, uint64_t d, int sd, bool negative,
                                   double* out) {
  const uint64_t q = static_cast<uint64_t>((static_cast<unsigned __int128>(n) << 63) / d);
  const uint64_t e = (q >> 59) + 1;  // 2^62 < q < 2^64
  if (q >= UINT64_MAX - e) return false;
  const double lo = static_cast<double>(q - e), hi = static_cast<double>(q + e);
  if (lo != hi) return false;
  const double v = std::ldexp(lo, sn - sd - 63);
  *out = negative ? -v : v;
  return true;
}

inline double RoundedQuotient(const Int256& num, const Int256& den) {
  if (num == 0) return 0.0;
  int sn, sd;
  const uint64_t n = LeadingBits(num, &sn), d = LeadingBits(den, &sd);
  double v;
  if (RoundedFromLeadingBits(n, sn, d, sd, (num.sign() < 0) != (den.sign() < 0), &v)) return v;
  return RoundedQuotientByDivision(num, den);
}

// 256-bit two's-complement integers as four 64-bit limbs (little end first), for the one hot
// product sum of the kernel: a vertex's homogeneous coordinates, sums of three products of
// 128-bit integers (|products| < 2^190, exact.h's budget), which boost's int256 takes several
// times longer to form. Converted to Int256 once, for storage.
struct Limbs256 {
  uint64_t w[4] = {0, 0, 0, 0};
  bool Negative() const { return (w[3] >> 63) != 0; }
  bool Zero() const { return (w[0] | w[1] | w[2] | w[3]) == 0; }
};

inline void Negate(Limbs256* x) {
  uint64_t carry = 1;
  for (uint64_t& v : x->w) {
    v = ~v + carry;
    carry = carry && v == 0;
  }
}

inline void AddTo(Limbs256* x, const Limbs256& y) {
  unsigned __int128 carry = 0;
  for (int i = 0; i < 4; ++i) {
    const unsigned __int128 s = static_cast<unsigned __int128>(x->w[i]) + y.w[i] + carry;
    x->w[i] = static_cast<uint64_t>(s);
    carry = s >> 64;
  }
}

// a * b exactly (|a|, |b| < 2^127).
inline Limbs256 Product(Int128 a, Int128 b) {
  using U = unsigned __int128;
  const bool neg = (a < 0) != (b < 0);
  const U ua = a < 0 ? U(-a) : U(a), ub = b < 0 ? U(-b) : U(b);
  const uint64_t a0 = uint64_t(ua), a1 = uint64_t(ua >> 64), b0 = uint64_t(ub),
                 b1 = uint64_t(ub >> 64);
  const U p00 = U(a0) * b0, p01 = U(a0) * b1, p10 = U(a1) * b0, p11 = U(a1) * b1;
  Limbs256 r;
  r.w[0] = uint64_t(p00);
  const U mid = (p00 >> 64) + uint64_t(p01) + uint64_t(p10);  // < 3 * 2^64
  r.w[1] = uint64_t(mid);
  const U high = (mid >> 64) + (p01 >> 64) + (p10 >> 64) + uint64_t(p11);  // < 2^66
  r.w[2] = uint64_t(high);
  r.w[3] = uint64_t(high >> 64) + uint64_t(p11 >> 64);
  if (neg) Negate(&r);
  return r;
}

inline Int256 ToInt256(const Limbs256& x) {
  Limbs256 m = x;
  const bool neg = x.Negative();
  if (neg) Negate(&m);
  Int256 r = m.w[3];
  for (int i = 2; i >= 0; --i) {
    r <<= 64;
    r += m.w[i];
  }
  return neg ? Int256(-r) : r;
}

// The 64 leading bits of |x| (x != 0): |x| = (top + f) * 2^shift, 2^63 <= top < 2^64, 0 <= f < 1.
inline uint64_t LeadingBits(const Limbs256& x, int* shift) {
  Limbs256 m = x;
  if (x.Negative()) Negate(&m);
  int top = 3;
  while (m.w[top] == 0) --top;
  const int msb = 64 * top + 63 - __builtin_clzll(m.w[top]);
  *shift = msb - 63;
  if (*shift <= 0) return m.w[0] << -*shift;
  const int limb = *shift / 64, bit = *shift % 64;
  const uint64_t lo = m.w[limb], hi = limb + 1 < 4 ? m.w[limb + 1] : 0;
  return bit ? (lo >> bit) | (hi << (64 - bit)) : lo;
}

// RoundedQuotient of limbs: the same 64-bit fast path, the division of the Int256s otherwise.
inline double RoundedQuotient(const Limbs256& num, const Limbs256& den) {
  if (num.Zero()) return 0.0;
  int sn, sd;
  const uint64_t n = LeadingBits(num, &sn), d = LeadingBits(den, &sd);
  double v;
  if (RoundedFromLeadingBits(n, sn, d, sd, num.Negative() != den.Negative(), &v)) return v;
  return RoundedQuotientByDivision(ToInt256(num), ToInt256(den));
}

}  // namespace bspcsg::exact
