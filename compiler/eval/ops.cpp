// eval/ops.cpp — operators, following OpenSCAD 2021.01 (value.cc): element-wise vector
// arithmetic truncated to the shorter operand, the four vector/matrix products, and
// same-type-only ordering.
#include "ops.h"

#include <cmath>

namespace bspcsg::eval {

const char* BinOpText(BinOp op) {
  switch (op) {
    case BinOp::kAdd:
      return "+";
    case BinOp::kSub:
      return "-";
    case BinOp::kMul:
      return "*";
    case BinOp::kDiv:
      return "/";
    case BinOp::kMod:
      return "%";
    case BinOp::kPow:
      return "^";
    case BinOp::kLt:
      return "<";
    case BinOp::kLe:
      return "<=";
    case BinOp::kGt:
      return ">";
    case BinOp::kGe:
      return ">=";
    case BinOp::kEq:
      return "==";
    case BinOp::kNe:
      return "!=";
  }
  return "?";
}

namespace {

void Undefined(BinOp op, const Value& a, const Value& b, std::string* warning) {
  if (!warning) return;
  *warning = std::string("undefined operation (") + TypeName(a.type()) + " " + BinOpText(op) + " " +
             TypeName(b.type()) + ")";
}

// + and - element-wise, recursive; nested failures are silent undef elements.
Value AddSub(bool add, const Value& a, const Value& b, std::string* warning) {
  if (a.IsNumber() && b.IsNumber())
    return Value::Number(add ? a.AsNumber() + b.AsNumber() : a.AsNumber() - b.AsNumber());
  if (a.IsVector() && b.IsVector()) {
    const ValueList& x = a.AsVector();
    const ValueList& y = b.AsVector();
    size_t n = std::min(x.size(), y.size());
    ValueList out;
    out.reserve(n);
    for (size_t i = 0; i < n; ++i) out.push_back(AddSub(add, x[i], y[i], nullptr));
    return Value::Vector(std::move(out));
  }
  Undefined(add ? BinOp::kAdd : BinOp::kSub, a, b, warning);
  return Value();
}

// Element-wise scalar op over a vector (recursive): f(elem, s) or f(s, elem).
template <typename F>
Value MapScalar(const Value& v, double s, bool scalarLeft, F f) {
  if (v.IsNumber()) return Value::Number(scalarLeft ? f(s, v.AsNumber()) : f(v.AsNumber(), s));
  if (!v.IsVector()) return Value();
  ValueList out;
  out.reserve(v.AsVector().size());
  for (const Value& e : v.AsVector()) out.push_back(MapScalar(e, s, scalarLeft, f));
  return Value::Vector(std::move(out));
}

// True if m is a rectangular matrix of numbers (*cols its row length); else OpenSCAD's warning.
bool NumericMatrix(const ValueList& m, size_t* cols, std::string* warning = nullptr) {
  if (m.empty() || !m[0].IsVector()) return false;
  *cols = m[0].AsVector().size();
  for (size_t i = 0; i < m.size(); ++i) {
    const Value& row = m[i];
    if (!row.IsVector() || row.AsVector().size() != *cols) {
      if (warning) *warning = "Matrix must be rectangular. Problem at row " + std::to_string(i);
      return false;
    }
    for (size_t j = 0; j < *cols; ++j)
      if (!row.AsVector()[j].IsNumber()) {
        if (warning)
          *warning = "Matrix must contain only numbers. Problem at row " + std::to_string(i) +
                     ", col " + std::to_string(j);
        return false;
      }
  }
  return *cols > 0;
}
bool NumericVector(const ValueList& v) {
  for (const Value& e : v)
    if (!e.IsNumber()) return false;
  return true;
}

std::string Count(size_t a, size_t b) {
  return "(" + std::to_string(a) + " != " + std::to_string(b) + ")";
}

Value VecMul(const Value& a, const Value& b, std::string* warning) {
  const ValueList& x = a.AsVector();
  const ValueList& y = b.AsVector();
  if (x.empty() || y.empty()) {
    if (warning) *warning = "Multiplication is undefined on empty vectors";
    return Value();
  }
  if (x[0].IsNumber() && y[0].IsNumber()) {  // dot product
    if (x.size() != y.size()) {
      if (warning)
        *warning = "vector*vector requires matching lengths " + Count(x.size(), y.size());
      return Value();
    }
    double s = 0;
    for (size_t i = 0; i < x.size(); ++i) {
      if (!x[i].IsNumber() || !y[i].IsNumber()) return Value();
      s += x[i].AsNumber() * y[i].AsNumber();
    }
    return Value::Number(s);
  }
  if (x[0].IsNumber() && y[0].IsVector()) {  // vector * matrix
    size_t cols;
    if (!NumericVector(x) || !NumericMatrix(y, &cols, warning)) return Value();
    if (x.size() != y.size()) {
      if (warning)
        *warning = "vector*matrix requires vector length to match matrix row count " +
                   Count(x.size(), y.size());
      return Value();
    }
    ValueList out;
    out.reserve(cols);
    for (size_t j = 0; j < cols; ++j) {
      double s = 0;
      for (size_t i = 0; i < x.size(); ++i) s += x[i].AsNumber() * y[i].AsVector()[j].AsNumber();
      out.push_back(Value::Number(s));
    }
    return Value::Vector(std::move(out));
  }
  if (x[0].IsVector() && y[0].IsNumber()) {  // matrix * vector
    size_t cols;
    if (!NumericMatrix(x, &cols, warning) || !NumericVector(y)) return Value();
    if (cols != y.size()) {
      if (warning)
        *warning = "matrix*vector requires matrix column count to match vector length " +
                   Count(cols, y.size());
      return Value();
    }
    ValueList out;
    out.reserve(x.size());
    for (const Value& row : x) {
      double s = 0;
      for (size_t j = 0; j < cols; ++j) s += row.AsVector()[j].AsNumber() * y[j].AsNumber();
      out.push_back(Value::Number(s));
    }
    return Value::Vector(std::move(out));
  }
  if (x[0].IsVector() && y[0].IsVector()) {  // matrix * matrix
    size_t xc, yc;
    if (!NumericMatrix(x, &xc, warning) || !NumericMatrix(y, &yc, warning)) return Value();
    if (xc != y.size()) {
      if (warning)
        *warning =
            "matrix*matrix requires left operand column count to match right operand "
            "row count " +
            Count(xc, y.size());
      return Value();
    }
    // 4 ns a multiply-add: two 4000 x 4000 matrices (within kMaxVectorElements) took 4 min.
    constexpr double kMaxMatrixProduct = 2.5e9;  // ~10 s
    if (double terms = double(x.size()) * double(xc) * double(yc); terms > kMaxMatrixProduct) {
      char msg[160];
      snprintf(msg, sizeof msg,
               "matrix*matrix too large: %g multiplications (limit kMaxMatrixProduct = %g)",
               terms, kMaxMatrixProduct);
      throw ValueTooLarge{msg};
    }
    ValueList out;
    out.reserve(x.size());
    for (const Value& row : x) {
      ValueList r;
      r.reserve(yc);
      for (size_t j = 0; j < yc; ++j) {
        double s = 0;
        for (size_t k = 0; k < xc; ++k)
          s += row.AsVector()[k].AsNumber() * y[k].AsVector()[j].AsNumber();
        r.push_back(Value::Number(s));
      }
      out.push_back(Value::Vector(std::move(r)));
    }
    return Value::Vector(std::move(out));
  }
  return Value();
}

// Ordering as OpenSCAD 2021.01's comparison operators. Result: -1 a<b, 0 a==b, 1 a>b,
// 2 unordered (NaN: every comparison false), 3 undefined (the warning is set): different
// types, or two undefs or two functions ("operation undefined (undefined < undefined)").
// Vectors compare element by element, lexicographically; an undefined element comparison
// makes the whole comparison undefined (also for equal elements: [undef, 1] < [undef, 2]).
// Ranges compare by (begin, step, end).
int Compare(BinOp op, const Value& a, const Value& b, std::string* warning) {
  auto num = [](double x, double y) { return x < y ? -1 : x > y ? 1 : x == y ? 0 : 2; };
  if (a.type() != b.type()) {
    Undefined(op, a, b, warning);
    return 3;
  }
  switch (a.type()) {
    case Type::kBool:
    case Type::kNumber:
      return num(a.AsNumber(), b.AsNumber());
    case Type::kString: {
      int c = a.AsString().compare(b.AsString());
      return c < 0 ? -1 : c > 0 ? 1 : 0;
    }
    case Type::kRange: {
      const Range& x = a.AsRange();
      const Range& y = b.AsRange();
      for (int c : {num(x.begin, y.begin), num(x.step, y.step), num(x.end, y.end)})
        if (c != 0) return c;
      return 0;
    }
    case Type::kVector: {
      const ValueList& x = a.AsVector();
      const ValueList& y = b.AsVector();
      size_t n = std::min(x.size(), y.size());
      if (a.NestedElements() > kMaxNestedElements && b.NestedElements() > kMaxNestedElements)
        ThrowTooLargeToCompare(a, b);
      // Elements compare with '<' only, as OpenSCAD: a > b and a <= b as b < a (so a
      // warning names the operands swapped), a >= b as a < b.
      bool swap = op == BinOp::kGt || op == BinOp::kLe;
      for (size_t i = 0; i < n; ++i) {
        int c = swap ? Compare(BinOp::kLt, y[i], x[i], warning)
                     : Compare(BinOp::kLt, x[i], y[i], warning);
        if (c == 3) return 3;
        if (c == -1 || c == 1) return swap ? -c : c;
      }
      return x.size() < y.size() ? -1 : x.size() > y.size() ? 1 : 0;
    }
    default:
      if (warning)
        *warning = std::string("operation undefined (") + TypeName(a.type()) + " " +
                   BinOpText(op) + " " + TypeName(b.type()) + ")";
      return 3;
  }
}

}  // namespace

Value Binary(BinOp op, const Value& a, const Value& b, std::string* warning) {
  switch (op) {
    case BinOp::kAdd:
    case BinOp::kSub:
      return AddSub(op == BinOp::kAdd, a, b, warning);
    case BinOp::kMul:
      if (a.IsNumber() && b.IsNumber()) return Value::Number(a.AsNumber() * b.AsNumber());
      if (a.IsNumber() && b.IsVector())
        return MapScalar(b, a.AsNumber(), true, [](double x, double y) { return x * y; });
      if (a.IsVector() && b.IsNumber())
        return MapScalar(a, b.AsNumber(), false, [](double x, double y) { return x * y; });
      if (a.IsVector() && b.IsVector()) return VecMul(a, b, warning);
      break;
    case BinOp::kDiv:
      if (a.IsNumber() && b.IsNumber()) return Value::Number(a.AsNumber() / b.AsNumber());
      if (a.IsNumber() && b.IsVector())
        return MapScalar(b, a.AsNumber(), true, [](double x, double y) { return x / y; });
      if (a.IsVector() && b.IsNumber())
        return MapScalar(a, b.AsNumber(), false, [](double x, double y) { return x / y; });
      break;
    case BinOp::kMod:
      if (a.IsNumber() && b.IsNumber()) return Value::Number(std::fmod(a.AsNumber(), b.AsNumber()));
      break;
    case BinOp::kPow:
      if (a.IsNumber() && b.IsNumber()) return Value::Number(std::pow(a.AsNumber(), b.AsNumber()));
      break;
    case BinOp::kEq:
      return Value::Bool(a == b);
    case BinOp::kNe:
      return Value::Bool(!(a == b));
    case BinOp::kLt:
    case BinOp::kLe:
    case BinOp::kGt:
    case BinOp::kGe: {
      int c = Compare(op, a, b, warning);
      if (c == 3) return Value();
      if (c == 2) return Value::Bool(false);
      switch (op) {
        case BinOp::kLt:
          return Value::Bool(c < 0);
        case BinOp::kLe:
          return Value::Bool(c <= 0);
        case BinOp::kGt:
          return Value::Bool(c > 0);
        default:
          return Value::Bool(c >= 0);
      }
    }
  }
  Undefined(op, a, b, warning);
  return Value();
}

Value Negate(const Value& a, std::string* warning) {
  if (a.IsNumber()) return Value::Number(-a.AsNumber());
  if (a.IsVector()) {
    ValueList out;
    out.reserve(a.AsVector().size());
    for (const Value& e : a.AsVector()) out.push_back(Negate(e, nullptr));
    return Value::Vector(std::move(out));
  }
  if (warning) *warning = std::string("undefined operation (-") + TypeName(a.type()) + ")";
  return Value();
}

Value Not(const Value& a) { return Value::Bool(!a.Truthy()); }

Value Index(const Value& a, const Value& i) {
  if (!i.IsNumber()) return Value();
  double d = i.AsNumber();
  if (!(d > -1) || std::isnan(d)) return Value();
  double t = std::trunc(d);
  if (t >= 4294967296.0) return Value();
  size_t k = static_cast<size_t>(t);
  switch (a.type()) {
    case Type::kVector: {
      const ValueList& v = a.AsVector();
      return k < v.size() ? v[k] : Value();
    }
    case Type::kString: {
      const std::string& s = a.AsString();
      size_t n = 0;
      for (size_t p = 0; p < s.size();) {
        unsigned char c = static_cast<unsigned char>(s[p]);
        size_t len = c < 0x80 ? 1 : (c >> 5) == 6 ? 2 : (c >> 4) == 14 ? 3 : (c >> 3) == 30 ? 4 : 1;
        if (p + len > s.size()) len = 1;
        if (n == k) return Value::String(s.substr(p, len));
        ++n;
        p += len;
      }
      return Value();
    }
    case Type::kRange: {
      const Range& r = a.AsRange();
      if (k == 0) return Value::Number(r.begin);
      if (k == 1) return Value::Number(r.step);
      if (k == 2) return Value::Number(r.end);
      return Value();
    }
    default:
      return Value();
  }
}

}  // namespace bspcsg::eval
