// eval/builtins.cpp — the builtin functions of OpenSCAD 2021.01 (func.cc), with its warning
// texts: "sin() parameter could not be converted", "... number of parameters does not match".
#include "builtins.h"

#include <cmath>
#include <cstring>
#include <unordered_map>

#include "ops.h"

namespace bspcsg::eval {

namespace {

constexpr double kDegToRad = 0.017453292519943295;  // double nearest pi/180
constexpr double kSqrtHalf = 0.70710678118654752440;
constexpr double kSqrt3Half = 0.8660254037844386;
// rands() returns at most this many values (320 MB of values; a typo like 1e9 must not
// exhaust memory).
constexpr double kMaxRands = 1e7;
// chr() expands ranges of fewer values than this (as OpenSCAD).
constexpr uint32_t kMaxChrRange = 10000;

using Args = std::vector<Value>;

bool CountIs(const Args& a, size_t n, const char* name, BuiltinHost& host) {
  if (a.size() == n) return true;
  host.Warn(std::string(name) + "() number of parameters does not match");
  return false;
}
Value NotConverted(const char* name, BuiltinHost& host) {
  host.Warn(std::string(name) + "() parameter could not be converted");
  return Value();
}

template <double (*F)(double)>
Value Math1Impl(const Args& a, BuiltinHost& host, const char* name) {
  if (!CountIs(a, 1, name, host)) return Value();
  if (!a[0].IsNumber()) return NotConverted(name, host);
  return Value::Number(F(a[0].AsNumber()));
}

double SignOf(double x) { return x < 0 ? -1.0 : x > 0 ? 1.0 : 0.0; }
double Abs(double x) { return std::fabs(x); }
double Floor(double x) { return std::floor(x); }
double Ceil(double x) { return std::ceil(x); }
double Round(double x) { return std::round(x); }
double Sqrt(double x) { return std::sqrt(x); }
double Exp(double x) { return std::exp(x); }
double Ln(double x) { return std::log(x); }

// Inverse trig in degrees: snap to the integer degree whose forward function gives x exactly.
double AsinDeg(double x) {
  double d = std::asin(x) / kDegToRad;
  double r = std::round(d);
  return SinDeg(r) == x ? r : d;
}
double AcosDeg(double x) {
  double d = std::acos(x) / kDegToRad;
  double r = std::round(d);
  return CosDeg(r) == x ? r : d;
}
double AtanDeg(double x) {
  double d = std::atan(x) / kDegToRad;
  double r = std::round(d);
  return TanDeg(r) == x ? r : d;
}

#define BSPCSG_MATH1(fname, F) \
  Value B_##fname(const Args& a, BuiltinHost& h) { return Math1Impl<F>(a, h, #fname); }
BSPCSG_MATH1(abs, Abs)
BSPCSG_MATH1(sign, SignOf)
BSPCSG_MATH1(floor, Floor)
BSPCSG_MATH1(ceil, Ceil)
BSPCSG_MATH1(round, Round)
BSPCSG_MATH1(sqrt, Sqrt)
BSPCSG_MATH1(exp, Exp)
BSPCSG_MATH1(ln, Ln)
BSPCSG_MATH1(sin, SinDeg)
BSPCSG_MATH1(cos, CosDeg)
BSPCSG_MATH1(tan, TanDeg)
BSPCSG_MATH1(asin, AsinDeg)
BSPCSG_MATH1(acos, AcosDeg)
BSPCSG_MATH1(atan, AtanDeg)
#undef BSPCSG_MATH1

Value B_log(const Args& a, BuiltinHost& h) {
  if (a.size() == 1) {
    if (!a[0].IsNumber()) return NotConverted("log", h);
    return Value::Number(std::log10(a[0].AsNumber()));
  }
  if (a.size() == 2) {
    if (!a[0].IsNumber() || !a[1].IsNumber()) return NotConverted("log", h);
    return Value::Number(std::log(a[1].AsNumber()) / std::log(a[0].AsNumber()));
  }
  h.Warn("log() number of parameters does not match");
  return Value();
}
Value B_pow(const Args& a, BuiltinHost& h) {
  if (!CountIs(a, 2, "pow", h)) return Value();
  if (!a[0].IsNumber() || !a[1].IsNumber()) return NotConverted("pow", h);
  return Value::Number(std::pow(a[0].AsNumber(), a[1].AsNumber()));
}
Value B_atan2(const Args& a, BuiltinHost& h) {
  if (!CountIs(a, 2, "atan2", h)) return Value();
  if (!a[0].IsNumber() || !a[1].IsNumber()) return NotConverted("atan2", h);
  double d = std::atan2(a[0].AsNumber(), a[1].AsNumber()) / kDegToRad;
  double r = std::round(d);
  return Value::Number(std::fabs(d - r) < 3e-14 ? r : d);
}

Value MinMax(const Args& a, BuiltinHost& h, bool isMax) {
  const char* name = isMax ? "max" : "min";
  if (a.empty()) {
    h.Warn(std::string(name) + "() number of parameters does not match");
    return Value();
  }
  if (a.size() == 1 && a[0].IsVector()) {
    const ValueList& v = a[0].AsVector();
    if (!v.empty()) {
      Value best = v[0];
      for (size_t i = 1; i < v.size(); ++i) {
        Value c = Binary(isMax ? BinOp::kGt : BinOp::kLt, v[i], best, nullptr);
        if (c.IsBool() && c.AsBool()) best = v[i];
      }
      return best;
    }
    return NotConverted(name, h);
  }
  if (a[0].IsNumber()) {
    double best = a[0].AsNumber();
    for (size_t i = 1; i < a.size(); ++i) {
      if (!a[i].IsNumber()) return NotConverted(name, h);
      double x = a[i].AsNumber();
      best = isMax ? (x > best ? x : best) : (x < best ? x : best);
    }
    return Value::Number(best);
  }
  return NotConverted(name, h);
}
Value B_min(const Args& a, BuiltinHost& h) { return MinMax(a, h, false); }
Value B_max(const Args& a, BuiltinHost& h) { return MinMax(a, h, true); }

Value B_norm(const Args& a, BuiltinHost& h) {
  if (!CountIs(a, 1, "norm", h)) return Value();
  // OpenSCAD 2021.01: a non-vector gives undef silently; a vector with any element that is
  // not a number (string, bool, undef, vector) warns.
  if (!a[0].IsVector()) return Value();
  double s = 0;
  for (const Value& e : a[0].AsVector()) {
    if (!e.IsNumber()) {
      h.Warn("Incorrect arguments to norm()");
      return Value();
    }
    s += e.AsNumber() * e.AsNumber();
  }
  return Value::Number(std::sqrt(s));
}

Value B_cross(const Args& a, BuiltinHost& h) {
  if (!CountIs(a, 2, "cross", h)) return Value();
  if (!a[0].IsVector() || !a[1].IsVector()) {
    h.Warn("Invalid type of parameters for cross()");
    return Value();
  }
  const ValueList& x = a[0].AsVector();
  const ValueList& y = a[1].AsVector();
  if (x.size() == 2 && y.size() == 2) {
    // OpenSCAD 2021.01 checks nothing in 2D: a non-number counts as 0, NaN and INF pass.
    auto d = [](const Value& v) { return v.IsNumber() ? v.AsNumber() : 0.0; };
    return Value::Number(d(x[0]) * d(y[1]) - d(x[1]) * d(y[0]));
  }
  if (x.size() != 3 || y.size() != 3) {
    h.Warn("Invalid vector size of parameter for cross()");
    return Value();
  }
  double p[3] = {0, 0, 0}, q[3] = {0, 0, 0};
  for (size_t i = 0; i < x.size(); ++i) {
    if (!x[i].IsNumber() || !y[i].IsNumber()) {
      h.Warn("Invalid value in parameter vector for cross()");
      return Value();
    }
    p[i] = x[i].AsNumber();
    q[i] = y[i].AsNumber();
    for (double d : {p[i], q[i]}) {
      if (std::isnan(d) || std::isinf(d)) {
        h.Warn(std::string("Invalid value (") + (std::isnan(d) ? "NaN" : "INF") +
               ") in parameter vector for cross()");
        return Value();
      }
    }
  }
  return Value::Vector(ValueList{Value::Number(p[1] * q[2] - p[2] * q[1]),
                                 Value::Number(p[2] * q[0] - p[0] * q[2]),
                                 Value::Number(p[0] * q[1] - p[1] * q[0])});
}

Value B_len(const Args& a, BuiltinHost& h) {
  if (!CountIs(a, 1, "len", h)) return Value();
  if (a[0].IsVector()) return Value::Number(static_cast<double>(a[0].AsVector().size()));
  if (a[0].IsString()) return Value::Number(static_cast<double>(a[0].StringLength()));
  return NotConverted("len", h);
}

Value B_concat(const Args& a, BuiltinHost&) {
  ValueList out;
  for (const Value& v : a) {
    if (out.size() + (v.IsVector() ? v.AsVector().size() : 1) > kMaxVectorElements)
      ThrowVectorTooLong();
    if (v.IsVector())
      out.insert(out.end(), v.AsVector().begin(), v.AsVector().end());
    else
      out.push_back(v);
  }
  return Value::Vector(std::move(out));
}

Value B_str(const Args& a, BuiltinHost&) {
  std::string s;
  for (const Value& v : a) AppendValue(s, v, false);
  if (s.size() > kMaxStringBytes) ThrowStringTooLong();
  return Value::String(std::move(s));
}

void AppendChr(std::string& s, double d) {
  if (!(d > 0) || !(d <= 0x10FFFF)) return;
  s += EncodeUtf8(static_cast<uint32_t>(d));
}
void ChrOf(std::string& s, const Value& v) {
  if (v.IsNumber()) {
    AppendChr(s, v.AsNumber());
  } else if (v.IsVector()) {
    for (const Value& e : v.AsVector()) ChrOf(s, e);
  } else if (v.IsRange()) {
    const Range& r = v.AsRange();
    uint32_t n = r.Count();
    if (r.step != 0 && n < kMaxChrRange)
      for (uint32_t k = 0; k < n; ++k) AppendChr(s, r.At(k));
  }
}
Value B_chr(const Args& a, BuiltinHost&) {
  std::string s;
  for (const Value& v : a) ChrOf(s, v);
  return Value::String(std::move(s));
}

uint32_t DecodeFirst(const std::string& s) {
  unsigned char c = static_cast<unsigned char>(s[0]);
  if (c < 0x80) return c;
  int n = (c >> 5) == 6 ? 2 : (c >> 4) == 14 ? 3 : (c >> 3) == 30 ? 4 : 1;
  if (n == 1 || static_cast<size_t>(n) > s.size()) return c;
  uint32_t cp = c & (0x7F >> n);
  for (int i = 1; i < n; ++i) cp = (cp << 6) | (static_cast<unsigned char>(s[i]) & 0x3F);
  return cp;
}
Value B_ord(const Args& a, BuiltinHost& h) {
  if (a.size() != 1) {
    h.Warn("ord() called with " + std::to_string(a.size()) +
           " arguments, only 1 argument expected");
    return Value();
  }
  if (!a[0].IsString()) {
    h.Warn("ord() argument " + a[0].ToEcho() + " is not of type string");
    return Value();
  }
  const std::string& s = a[0].AsString();
  if (s.empty()) return Value();
  return Value::Number(DecodeFirst(s));
}

bool Vec2(const Value& v, double* x, double* y) {
  if (!v.IsVector() || v.AsVector().size() < 2) return false;
  const ValueList& e = v.AsVector();
  if (!e[0].IsNumber() || !e[1].IsNumber()) return false;
  *x = e[0].AsNumber();
  *y = e[1].AsNumber();
  return true;
}
Value B_lookup(const Args& a, BuiltinHost& h) {
  if (!CountIs(a, 2, "lookup", h)) return Value();
  if (!a[0].IsNumber() || !std::isfinite(a[0].AsNumber())) {
    h.Warn("lookup(" + a[0].ToEcho() + ", ...) first argument is not a number");
    return Value();
  }
  double p = a[0].AsNumber();
  const ValueList& t = a[1].AsVector();
  double lowP, lowV, highP, highV;
  if (t.empty() || !Vec2(t[0], &lowP, &lowV)) return Value();
  highP = lowP;
  highV = lowV;
  for (size_t i = 1; i < t.size(); ++i) {
    double tp, tv;
    if (!Vec2(t[i], &tp, &tv)) continue;
    if (tp <= p && (tp > lowP || lowP > p)) {
      lowP = tp;
      lowV = tv;
    }
    if (tp >= p && (tp < highP || highP < p)) {
      highP = tp;
      highV = tv;
    }
  }
  if (p <= lowP) return Value::Number(highV);
  if (p >= highP) return Value::Number(lowV);
  double f = (p - lowP) / (highP - lowP);
  return Value::Number(highV * f + lowV * (1 - f));
}

// search() of many terms is quadratic (10^5 terms in 10^5 entries: 21 s): each term is charged
// one evaluation step per this many entries (a comparison ~4 ns, a loop step ~40 ns).
constexpr size_t kSearchComparesPerStep = 16;

// search(): see OpenSCAD's builtin_search.
Value B_search(const Args& a, BuiltinHost& h) {
  if (a.size() < 2 || a.size() > 4) {
    h.Warn("search() number of parameters does not match");
    return Value();
  }
  const Value& find = a[0];
  const Value& table = a[1];
  unsigned numReturns = 1;
  if (a.size() > 2 && a[2].IsNumber() && a[2].AsNumber() >= 0)
    numReturns = static_cast<unsigned>(a[2].AsNumber());
  size_t col = 0;
  if (a.size() > 3 && a[3].IsNumber() && a[3].AsNumber() >= 0)
    col = static_cast<size_t>(a[3].AsNumber());
  ValueList out;
  auto matches = [&](const Value& f, const Value& elem) {
    return (col == 0 && f == elem) || (col < elem.AsVector().size() && f == elem.AsVector()[col]);
  };
  if (find.IsNumber()) {
    unsigned count = 0;
    const ValueList& t = table.AsVector();
    for (size_t j = 0; j < t.size(); ++j) {
      if (matches(find, t[j])) {
        out.push_back(Value::Number(static_cast<double>(j)));
        if (numReturns != 0 && ++count >= numReturns) break;
      }
    }
    return Value::Vector(std::move(out));
  }
  if (find.IsString()) {
    std::vector<std::string_view> chars = SplitUtf8(find.AsString());
    std::vector<std::string_view> tchars;
    if (table.IsString()) tchars = SplitUtf8(table.AsString());
    const ValueList& t = table.AsVector();
    size_t tn = table.IsString() ? tchars.size() : t.size();
    if (!table.IsString()) {
      // Every entry of a table must be a row with a column `col`; else nothing is searched.
      for (size_t j = 0; j < t.size(); ++j) {
        if (!t[j].IsVector() || t[j].AsVector().size() <= col) {
          h.Warn("Invalid entry in search vector at index " + std::to_string(j) +
                 ", required number of values in the entry: " + std::to_string(col + 1) +
                 ". Invalid entry: " + t[j].ToEcho());
          return Value::Vector(ValueList{});
        }
      }
    }
    for (std::string_view c : chars) {
      unsigned count = 0;
      bool warnMiss = !table.IsString();  // OpenSCAD warns only for table searches
      ValueList hits;
      size_t j = 0;
      for (; j < tn; ++j) {
        bool hit;
        if (table.IsString()) {
          hit = tchars[j] == c;
        } else {
          const Value& e = t[j];
          const Value* cell = e.IsVector()
                                  ? (col < e.AsVector().size() ? &e.AsVector()[col] : nullptr)
                                  : (col == 0 ? &e : nullptr);
          hit = cell && cell->IsString() && !cell->AsString().empty() &&
                SplitUtf8(cell->AsString())[0] == c;
        }
        if (!hit) continue;
        ++count;
        if (numReturns == 1) {
          out.push_back(Value::Number(static_cast<double>(j)));
          break;
        }
        hits.push_back(Value::Number(static_cast<double>(j)));
        if (numReturns > 1 && count >= numReturns) break;
      }
      if (!h.Steps(1 + j / kSearchComparesPerStep)) return Value();  // the entries compared
      if (count == 0 && warnMiss) h.Warn("search term not found: \"" + std::string(c) + "\"");
      if (numReturns != 1) out.push_back(Value::Vector(std::move(hits)));
    }
    return Value::Vector(std::move(out));
  }
  if (find.IsVector()) {
    const ValueList& t = table.AsVector();
    for (const Value& f : find.AsVector()) {
      unsigned count = 0;
      ValueList hits;
      size_t j = 0;
      for (; j < t.size(); ++j) {
        if (!matches(f, t[j])) continue;
        ++count;
        if (numReturns == 1) {
          out.push_back(Value::Number(static_cast<double>(j)));
          break;
        }
        hits.push_back(Value::Number(static_cast<double>(j)));
        if (numReturns > 1 && count >= numReturns) break;
      }
      if (!h.Steps(1 + j / kSearchComparesPerStep)) return Value();  // the entries compared
      if (numReturns == 1 && count == 0) out.push_back(Value::Vector(ValueList{}));
      if (numReturns != 1) out.push_back(Value::Vector(std::move(hits)));
    }
    return Value::Vector(std::move(out));
  }
  // Any other search term (undef, a bool, a range, a function): undef, and OpenSCAD 2021.01
  // says nothing.
  return Value();
}

Value B_rands(const Args& a, BuiltinHost& h) {
  if (a.size() != 3 && a.size() != 4) {
    h.Warn("rands() number of parameters does not match");
    return Value();
  }
  for (const Value& v : a)
    if (!v.IsNumber()) return Value();
  double lo = a[0].AsNumber(), hi = a[1].AsNumber(), n = a[2].AsNumber();
  if (lo > hi) std::swap(lo, hi);
  if (a.size() == 4) h.Random().seed(SeedHash(a[3].AsNumber()));
  ValueList out;
  n = std::fabs(n);  // as OpenSCAD: the count's sign is ignored
  if (!(n >= 1)) return Value::Vector(std::move(out));
  if (n > kMaxRands)  // was silently cut to kMaxRands values
    throw ValueTooLarge{"rands(): too many values (" + FormatNumber(n) +
                        "; limit kMaxRands = 1e+7)"};
  size_t count = static_cast<size_t>(n);
  std::uniform_real_distribution<double> dist(lo, hi);
  out.reserve(count);
  for (size_t i = 0; i < count; ++i) out.push_back(Value::Number(lo == hi ? lo : dist(h.Random())));
  return Value::Vector(std::move(out));
}

Value B_version(const Args&, BuiltinHost&) {
  return Value::Vector(ValueList{Value::Number(2021), Value::Number(1), Value::Number(0)});
}
Value B_version_num(const Args& a, BuiltinHost&) {
  if (a.empty()) return Value::Number(20210100);
  if (!a[0].IsVector()) return Value();
  double y = 0, m = 0, d = 0;
  const ValueList& v = a[0].AsVector();
  if (v.size() > 0 && v[0].IsNumber()) y = v[0].AsNumber();
  if (v.size() > 1 && v[1].IsNumber()) m = v[1].AsNumber();
  if (v.size() > 2 && v[2].IsNumber()) d = v[2].AsNumber();
  return Value::Number(y * 10000 + m * 100 + d);
}

Value B_parent_module(const Args& a, BuiltinHost& h) {
  double n = 1;
  if (!a.empty()) {
    if (!a[0].IsNumber()) return Value();
    n = a[0].AsNumber();
  }
  if (n < 0) {
    h.Warn("Negative parent module index (" + FormatNumber(n) + ") not allowed");
    return Value();
  }
  size_t k = static_cast<size_t>(n);
  const std::string* name = h.ParentModuleName(k);
  if (!name) {
    h.Warn("Parent module index (" + FormatNumber(n) +
           ") greater than the number of modules on the stack");
    return Value();
  }
  return Value::String(*name);
}

template <Type T>
Value IsType(const Args& a, BuiltinHost& h) {
  if (a.size() != 1) {
    const char* names[] = {"is_undef", "is_bool", "is_num",     "is_string",
                           "is_list",  "",        "is_function"};
    h.Warn(std::string(names[static_cast<int>(T)]) + "() number of parameters does not match");
    return Value();
  }
  if constexpr (T == Type::kNumber)
    return Value::Bool(a[0].IsNumber() && !std::isnan(a[0].AsNumber()));
  return Value::Bool(a[0].type() == T);
}

}  // namespace

// Beyond this magnitude the reduction to [0, 360) has no precision left (OpenSCAD: NaN).
constexpr double kMaxTrigDegrees = 67108864.0 * 360.0 * 67108864.0;

double SinDeg(double x) {
  if (!(std::fabs(x) < kMaxTrigDegrees)) return std::nan("");
  if (x < 0 || x >= 360) x -= 360 * std::floor(x / 360);
  bool neg = false;
  if (x >= 180) {
    neg = true;
    x -= 180;
  }
  if (x > 90) x = 180 - x;
  double r;
  if (x < 45)
    r = x == 30 ? 0.5 : std::sin(x * kDegToRad);
  else if (x == 45)
    r = kSqrtHalf;
  else if (x == 60)
    r = kSqrt3Half;
  else
    r = std::cos((90 - x) * kDegToRad);
  return neg ? -r : r;
}

double CosDeg(double x) {
  if (!(std::fabs(x) < kMaxTrigDegrees)) return std::nan("");
  if (x < 0 || x >= 360) x -= 360 * std::floor(x / 360);
  bool neg = false;
  if (x >= 180) {
    neg = true;
    x -= 180;
  }
  if (x > 90) {
    x = 180 - x;
    neg = !neg;
  }
  double r;
  if (x > 45)
    r = x == 60 ? 0.5 : std::sin((90 - x) * kDegToRad);
  else if (x == 45)
    r = kSqrtHalf;
  else if (x == 30)
    r = kSqrt3Half;
  else
    r = std::cos(x * kDegToRad);
  return neg ? -r : r;
}

double TanDeg(double x) {
  if (!(std::fabs(x) < kMaxTrigDegrees)) return std::nan("");
  // tan has period 180: reduce to [0, 180), then mirror (180 - x) with a sign flip; at 90 the
  // sign of the infinity follows the parity of the half-turns removed (as OpenSCAD).
  double cycles = std::floor(x / 180);
  x -= 180 * cycles;
  if (x == 90) return std::fmod(cycles, 2) == 0 ? INFINITY : -INFINITY;
  bool neg = false;
  if (x > 90) {
    x = 180 - x;
    neg = true;
  }
  double r;
  if (x == 0)
    r = 0;
  else if (x == 30)
    r = 1 / std::sqrt(3.0);
  else if (x == 45)
    r = 1;
  else if (x == 60)
    r = std::sqrt(3.0);
  else if (x == 90)
    r = INFINITY;
  else
    r = std::tan(x * kDegToRad);
  return neg ? -r : r;
}

uint32_t SeedHash(double v) {
  // CPython's _Py_HashDouble with a 31-bit modulus.
  constexpr int kBits = 31;
  constexpr int64_t kModulus = (int64_t{1} << kBits) - 1;
  if (std::isinf(v)) return v > 0 ? 314159u : static_cast<uint32_t>(-314159);
  if (std::isnan(v)) return 0;
  int e;
  double m = std::frexp(v, &e);
  int sign = 1;
  if (m < 0) {
    sign = -1;
    m = -m;
  }
  uint64_t x = 0;
  while (m != 0) {
    x = ((x << 28) & kModulus) | x >> (kBits - 28);
    m *= 268435456.0;
    e -= 28;
    uint64_t y = static_cast<uint64_t>(m);
    m -= static_cast<double>(y);
    x += y;
    if (x >= static_cast<uint64_t>(kModulus)) x -= kModulus;
  }
  e = e >= 0 ? e % kBits : kBits - 1 - ((-1 - e) % kBits);
  x = ((x << e) & kModulus) | x >> (kBits - e);
  int64_t r = static_cast<int64_t>(x) * sign;
  if (r == -1) r = -2;
  return static_cast<uint32_t>(r);
}

BuiltinFunction FindBuiltinFunction(std::string_view name) {
  static const std::unordered_map<std::string_view, BuiltinFunction> kTable = {
      {"abs", B_abs},
      {"sign", B_sign},
      {"floor", B_floor},
      {"ceil", B_ceil},
      {"round", B_round},
      {"sqrt", B_sqrt},
      {"exp", B_exp},
      {"ln", B_ln},
      {"log", B_log},
      {"pow", B_pow},
      {"sin", B_sin},
      {"cos", B_cos},
      {"tan", B_tan},
      {"asin", B_asin},
      {"acos", B_acos},
      {"atan", B_atan},
      {"atan2", B_atan2},
      {"min", B_min},
      {"max", B_max},
      {"norm", B_norm},
      {"cross", B_cross},
      {"len", B_len},
      {"concat", B_concat},
      {"str", B_str},
      {"chr", B_chr},
      {"ord", B_ord},
      {"lookup", B_lookup},
      {"search", B_search},
      {"rands", B_rands},
      {"version", B_version},
      {"version_num", B_version_num},
      {"parent_module", B_parent_module},
      {"is_undef", IsType<Type::kUndef>},
      {"is_bool", IsType<Type::kBool>},
      {"is_num", IsType<Type::kNumber>},
      {"is_string", IsType<Type::kString>},
      {"is_list", IsType<Type::kVector>},
      {"is_function", IsType<Type::kFunction>},
  };
  auto it = kTable.find(name);
  return it == kTable.end() ? nullptr : it->second;
}

}  // namespace bspcsg::eval
