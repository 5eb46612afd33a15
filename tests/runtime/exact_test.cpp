// exact.h: the correctly rounded quotient's 64-bit fast path against 256-bit division, on
// random rationals and on the cases that defeat a filter: exact halves (midpoints between
// doubles), exact binary fractions, and quotients of one ulp either side of a midpoint.
#include <gtest/gtest.h>

#include <random>

#include "exact.h"

using bspcsg::exact::Int256;
using bspcsg::exact::RoundedQuotient;
using bspcsg::exact::RoundedQuotientByDivision;

TEST(RoundedQuotient, FastPathAgreesWithDivisionOnRandomAndMidpointRationals) {
  std::mt19937_64 g(20261220);
  auto bits = [&](int max) { return Int256(int64_t(g() >> (1 + g() % uint64_t(max)))); };
  int checked = 0;
  for (int i = 0; i < 60000; ++i) {
    Int256 d = bits(60) + 1;
    d <<= 1 + int(g() % 99);  // even: d / 2 is exact
    Int256 n;
    switch (i % 4) {
      case 0: n = (bits(60) << int(g() % 120)) + bits(62); break;      // random
      case 1: n = d * bits(40) + (d >> 1); break;                      // k + 1/2
      case 2:  // 2^52 + 1/2 (the midpoint of 2^52 and 2^52 + 1), exactly or 1/d either side
        n = (Int256(1) << 52) * d + d / 2 + int(g() % 3) - 1;
        break;
      default: d = Int256(1) << int(g() % 100), n = bits(62); break;   // binary fractions
    }
    if (g() & 1) n = -n;
    ASSERT_EQ(RoundedQuotient(n, d), RoundedQuotientByDivision(n, d)) << n << " / " << d;
    ++checked;
  }
  EXPECT_EQ(checked, 60000);
  // Exact values: 1/3 rounds down, 2/3 up; 2^53 + 1 (a midpoint) to even, 2^53 + 3 up.
  EXPECT_EQ(RoundedQuotient(Int256(1), Int256(3)), 1.0 / 3.0);
  EXPECT_EQ(RoundedQuotient(Int256(-2), Int256(3)), -2.0 / 3.0);
  EXPECT_EQ(RoundedQuotient((Int256(1) << 53) + 1, Int256(1)), 0x1p53);
  EXPECT_EQ(RoundedQuotient((Int256(1) << 53) + 3, Int256(1)), 0x1p53 + 4);
}

// The limb arithmetic of vertex coordinates (sums of three 128-bit products) against boost's
// int256, with the budgets' extreme magnitudes and both signs, and its rounded quotient.
TEST(Limbs256, ProductSumsAndQuotientsEqualInt256) {
  using bspcsg::exact::Int128;
  using bspcsg::exact::Limbs256;
  std::mt19937_64 g(20261221);
  auto wide = [&](int bits) {  // |v| < 2^bits, random sign and length
    const int b = 1 + int(g() % uint64_t(bits));
    unsigned __int128 u = (static_cast<unsigned __int128>(g()) << 64) | g();
    u >>= 128 - b;
    return (g() & 1) ? -Int128(u) : Int128(u);
  };
  for (int i = 0; i < 20000; ++i) {
    Limbs256 num, den;
    Int256 ref = 0, refDen = 0;
    for (int r = 0; r < 3; ++r) {
      const Int128 a = wide(80), b = wide(107), c = wide(53), d = wide(107);
      bspcsg::exact::AddTo(&num, bspcsg::exact::Product(a, b));
      bspcsg::exact::AddTo(&den, bspcsg::exact::Product(c, d));
      ref += Int256(a) * Int256(b);
      refDen += Int256(c) * Int256(d);
    }
    ASSERT_EQ(bspcsg::exact::ToInt256(num), ref) << i;
    ASSERT_EQ(bspcsg::exact::ToInt256(den), refDen) << i;
    if (refDen == 0) continue;
    ASSERT_EQ(RoundedQuotient(num, den), RoundedQuotient(ref, refDen)) << ref << " / " << refDen;
  }
  // Zero, exact halves and the smallest values.
  Limbs256 zero, one = bspcsg::exact::Product(1, 1), three = bspcsg::exact::Product(3, 1);
  EXPECT_EQ(RoundedQuotient(zero, three), 0.0);
  EXPECT_EQ(RoundedQuotient(one, three), 1.0 / 3.0);
  Limbs256 minusOne = one;
  bspcsg::exact::Negate(&minusOne);
  EXPECT_EQ(bspcsg::exact::ToInt256(minusOne), Int256(-1));
  EXPECT_EQ(RoundedQuotient(minusOne, bspcsg::exact::Product(2, 1)), -0.5);
}
