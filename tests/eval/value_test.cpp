// tests/eval/value_test.cpp — value printing (expected strings captured from OpenSCAD 2021.01's
// echo()) and the operators.
#include "eval/value.h"

#include <gtest/gtest.h>

#include <cmath>

#include "eval/ops.h"

namespace bspcsg::eval {
namespace {

Value N(double d) { return Value::Number(d); }
Value V(ValueList v) { return Value::Vector(std::move(v)); }

TEST(ValueFormat, SixSignificantDigits) {
  EXPECT_EQ(FormatNumber(1.0 / 3), "0.333333");
  EXPECT_EQ(FormatNumber(1e20), "1e+20");
  EXPECT_EQ(FormatNumber(1e100), "1e+100");
  EXPECT_EQ(FormatNumber(1234567), "1.23457e+6");
  EXPECT_EQ(FormatNumber(123456), "123456");
  EXPECT_EQ(FormatNumber(0.0000123), "0.0000123");
  EXPECT_EQ(FormatNumber(1e-6), "1e-6");
  EXPECT_EQ(FormatNumber(-1.5e-7), "-1.5e-7");
  EXPECT_EQ(FormatNumber(0.5), "0.5");
  EXPECT_EQ(FormatNumber(std::pow(2, 53)), "9.0072e+15");
  EXPECT_EQ(FormatNumber(5e-324), "4.94066e-324");
}

TEST(ValueFormat, TiesAwayFromZero) {
  EXPECT_EQ(FormatNumber(123456.5), "123457");
  EXPECT_EQ(FormatNumber(1234565), "1.23457e+6");
  EXPECT_EQ(FormatNumber(99999.95), "99999.9");  // the double is just below the tie
  EXPECT_EQ(FormatNumber(999999.5), "1e+6");
}

TEST(ValueFormat, SpecialNumbers) {
  EXPECT_EQ(FormatNumber(-0.0), "0");
  EXPECT_EQ(FormatNumber(NAN), "nan");
  EXPECT_EQ(FormatNumber(INFINITY), "inf");
  EXPECT_EQ(FormatNumber(-INFINITY), "-inf");
}

TEST(ValueFormat, EchoAndStrForms) {
  Value v = V({N(1), Value::String("b"), V({N(2)}), Value(), Value::Bool(true)});
  EXPECT_EQ(v.ToEcho(), "[1, \"b\", [2], undef, true]");
  EXPECT_EQ(Value::String("q\"x").ToEcho(), "\"q\"x\"");  // no escaping, as OpenSCAD
  EXPECT_EQ(Value::String("a").ToStr(), "a");
  EXPECT_EQ(Value::RangeOf({0, 1, 5}).ToEcho(), "[0 : 1 : 5]");
}

TEST(ValueTruth, OpenScadTruthiness) {
  EXPECT_FALSE(Value().Truthy());
  EXPECT_FALSE(N(0).Truthy());
  EXPECT_TRUE(N(NAN).Truthy());
  EXPECT_FALSE(Value::String("").Truthy());
  EXPECT_FALSE(V({}).Truthy());
  EXPECT_TRUE(V({N(0)}).Truthy());
  EXPECT_TRUE(Value::RangeOf({1, 1, 0}).Truthy());
}

TEST(ValueRange, Counts) {
  EXPECT_EQ((Range{0, 0.1, 0.3}).Count(), 4u);
  EXPECT_EQ((Range{0, 1, 5}).Count(), 6u);
  EXPECT_EQ((Range{0, -1, 3}).Count(), 0u);
  EXPECT_EQ((Range{2, 1, 2}).Count(), 1u);
  EXPECT_EQ((Range{0, 1, INFINITY}).Count(), 0xffffffffu);
  EXPECT_EQ((Range{0, NAN, 1}).Count(), 0u);
}

TEST(ValueIndex, StringsByCodePoint) {
  EXPECT_EQ(Index(Value::String("héllo"), N(1)).ToEcho(), "\"é\"");
  EXPECT_EQ(Value::String("héllo").StringLength(), 5u);
  EXPECT_EQ(Index(V({N(1), N(2), N(3)}), N(1.7)).ToEcho(), "2");
  EXPECT_EQ(Index(V({N(1), N(2)}), N(-0.5)).ToEcho(), "1");
  EXPECT_TRUE(Index(V({N(1)}), N(-1)).IsUndef());
  EXPECT_EQ(Index(Value::RangeOf({1, 2, 9}), N(1)).ToEcho(), "2");
}

std::string Op(BinOp op, const Value& a, const Value& b, std::string* w = nullptr) {
  std::string warning;
  Value r = Binary(op, a, b, &warning);
  if (w) *w = warning;
  return r.ToEcho();
}

TEST(Operators, VectorArithmeticTruncatesToShorter) {
  EXPECT_EQ(Op(BinOp::kAdd, V({N(1), N(2), N(3)}), V({N(1), N(1)})), "[2, 3]");
  EXPECT_EQ(Op(BinOp::kAdd, V({N(1)}), V({V({N(2)})})), "[undef]");
  EXPECT_EQ(Op(BinOp::kMul, V({N(1), Value::String("a")}), N(2)), "[2, undef]");
  EXPECT_EQ(Op(BinOp::kDiv, N(2), V({N(1), N(2)})), "[2, 1]");
}

TEST(Operators, Products) {
  Value m = V({V({N(1), N(2)}), V({N(3), N(4)})});
  EXPECT_EQ(Op(BinOp::kMul, V({N(1), N(2)}), V({N(3), N(4)})), "11");
  EXPECT_EQ(Op(BinOp::kMul, m, V({N(1), N(1)})), "[3, 7]");
  EXPECT_EQ(Op(BinOp::kMul, V({N(1), N(1)}), m), "[4, 6]");
  EXPECT_EQ(Op(BinOp::kMul, m, V({V({N(1), N(0)}), V({N(0), N(1)})})), "[[1, 2], [3, 4]]");
  std::string w;
  EXPECT_EQ(Op(BinOp::kMul, V({N(1), N(2)}), V({N(1), N(2), N(3)}), &w), "undef");
  EXPECT_EQ(w, "vector*vector requires matching lengths (2 != 3)");
  EXPECT_EQ(Op(BinOp::kMul, V({}), V({}), &w), "undef");
  EXPECT_EQ(w, "Multiplication is undefined on empty vectors");
  EXPECT_EQ(Op(BinOp::kMul, m, V({N(1)}), &w), "undef");
  EXPECT_EQ(w, "matrix*vector requires matrix column count to match vector length (2 != 1)");
}

TEST(Operators, UndefinedOperationWarnings) {
  std::string w;
  EXPECT_EQ(Op(BinOp::kAdd, Value::String("a"), N(1), &w), "undef");
  EXPECT_EQ(w, "undefined operation (string + number)");
  EXPECT_EQ(Op(BinOp::kAdd, Value::Bool(true), Value::Bool(true), &w), "undef");
  EXPECT_EQ(w, "undefined operation (bool + bool)");
  EXPECT_EQ(Op(BinOp::kLt, Value(), N(1), &w), "undef");
  EXPECT_EQ(w, "undefined operation (undefined < number)");
  Value neg = Negate(Value::String("a"), &w);
  EXPECT_TRUE(neg.IsUndef());
  EXPECT_EQ(w, "undefined operation (-string)");
}

TEST(Operators, ComparisonsAndModulo) {
  EXPECT_EQ(Op(BinOp::kEq, N(1), Value::Bool(true)), "false");
  EXPECT_EQ(Op(BinOp::kEq, Value(), Value()), "true");
  EXPECT_EQ(Op(BinOp::kLt, V({N(1), N(2)}), V({N(1), N(2), N(0)})), "true");
  EXPECT_EQ(Op(BinOp::kLt, Value::String("a"), Value::String("b")), "true");
  EXPECT_EQ(Op(BinOp::kMod, N(-7), N(3)), "-1");
  EXPECT_EQ(Op(BinOp::kMod, N(5.5), N(2)), "1.5");
  EXPECT_EQ(Op(BinOp::kPow, N(2), N(10)), "1024");
  EXPECT_EQ(Op(BinOp::kDiv, N(1), N(0)), "inf");
}

}  // namespace
}  // namespace bspcsg::eval
