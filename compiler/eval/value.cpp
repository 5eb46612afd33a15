// eval/value.cpp — construction, comparison, hashing and OpenSCAD-exact printing of values.
#include "value.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <functional>

namespace bspcsg::eval {

const char* TypeName(Type t) {
  switch (t) {
    case Type::kUndef:
      return "undefined";
    case Type::kBool:
      return "bool";
    case Type::kNumber:
      return "number";
    case Type::kString:
      return "string";
    case Type::kVector:
      return "vector";
    case Type::kRange:
      return "range";
    case Type::kFunction:
      return "function";
  }
  return "?";
}

uint32_t Range::Count() const {
  constexpr uint32_t kMax = 0xffffffffu;  // OpenSCAD reports unbounded ranges as 2^32-1
  if (std::isnan(begin) || std::isnan(step) || std::isnan(end)) return 0;
  if ((step < 0 && begin < end) || (step >= 0 && begin > end)) return 0;
  if (begin == end || std::isinf(step)) return 1;
  if (std::isinf(begin) || std::isinf(end) || step == 0) return kMax;
  // The number of steps is nudged toward 2^32-1 (up below it, down above it) and converted to
  // 32 bits as OpenSCAD 2021.01's x86-64 build does: through a 64-bit signed truncation,
  // keeping the low 32 bits (0 from 2^63 up). So a longer range wraps around: [0:1:1e10] has
  // 1410065408 values, [0:1:4294967297] one, and [0:1:1e10] != [0:1:1e10+1].
  double n = std::nextafter((end - begin) / step, static_cast<double>(kMax));
  uint32_t steps = n < 9223372036854775808.0
                       ? static_cast<uint32_t>(static_cast<uint64_t>(static_cast<int64_t>(n)))
                       : 0;
  return steps == kMax ? kMax : steps + 1;
}

Value Value::Bool(bool b) {
  Value v;
  v.type_ = Type::kBool;
  v.num_ = b ? 1 : 0;
  return v;
}
Value Value::Number(double d) {
  Value v;
  v.type_ = Type::kNumber;
  v.num_ = d;
  return v;
}
namespace {

// Accounting of kMaxValueBytes: every string and vector payload is charged when it is made and
// released by its destructor (values may be freed on another thread than the evaluator's).
std::atomic<size_t> liveValueBytes{0};
constexpr size_t kPayloadOverhead = 64;  // the shared block and the allocator's header

void Charge(size_t bytes) {
  size_t now = liveValueBytes.fetch_add(bytes, std::memory_order_relaxed) + bytes;
  if (now > kMaxValueBytes) {
    liveValueBytes.fetch_sub(bytes, std::memory_order_relaxed);
    throw ValueTooLarge{"evaluation uses too much memory (limit kMaxValueBytes = " +
                        std::to_string(kMaxValueBytes) +
                        " bytes of values, scopes and CSG nodes)"};
  }
}
void Release(size_t bytes) { liveValueBytes.fetch_sub(bytes, std::memory_order_relaxed); }

size_t StringCharge(const std::string& s) { return s.capacity() + kPayloadOverhead; }
size_t ListCharge(const ValueList& l) { return l.capacity() * sizeof(Value) + kPayloadOverhead; }

struct ChargedString final : std::string {
  explicit ChargedString(std::string s) : std::string(std::move(s)) {}
  ~ChargedString() { Release(StringCharge(*this)); }
};
struct ChargedList final : ValueList {
  explicit ChargedList(ValueList l) : ValueList(std::move(l)) {}
  ~ChargedList() { Release(ListCharge(*this)); }
};

}  // namespace

size_t LiveValueBytes() { return liveValueBytes.load(std::memory_order_relaxed); }
ValueBytesCharge::ValueBytesCharge(size_t bytes) : bytes_(bytes) { Charge(bytes); }
ValueBytesCharge::~ValueBytesCharge() { Release(bytes_); }
void ValueBytesCharge::Add(size_t bytes) {
  Charge(bytes);
  bytes_ += bytes;
}

Value Value::String(std::string s) {
  Value v;
  v.type_ = Type::kString;
  Charge(StringCharge(s));
  std::shared_ptr<const std::string> p = std::make_shared<const ChargedString>(std::move(s));
  v.ptr_ = std::move(p);
  return v;
}
// A vector's nesting (kMaxVectorNesting, checked before the list is kept) and nested element
// count (kMaxNestedElements).
void Value::Measure(const ValueList& items) {
  uint32_t depth = 0;
  double elements = double(items.size());
  for (const Value& item : items)
    if (item.type_ == Type::kVector) {
      depth = std::max(depth, item.depth_);
      elements += item.num_;
    }
  if (depth >= kMaxVectorNesting)
    throw ValueTooLarge{"vector nested too deep (limit kMaxVectorNesting = " +
                        std::to_string(kMaxVectorNesting) + " levels)"};
  depth_ = depth + 1;
  num_ = elements;
}
Value Value::Vector(ValueList items) {
  Value v;
  v.type_ = Type::kVector;
  v.Measure(items);
  Charge(ListCharge(items));
  std::shared_ptr<const ValueList> p = std::make_shared<const ChargedList>(std::move(items));
  v.ptr_ = std::move(p);
  return v;
}
Value Value::Vector(VectorPtr items) {
  if (!items) return Vector(ValueList{});
  Value v;
  v.type_ = Type::kVector;
  v.Measure(*items);
  v.ptr_ = std::move(items);
  return v;
}
Value Value::RangeOf(const Range& r) {
  Value v;
  v.type_ = Type::kRange;
  v.ptr_ = std::make_shared<const Range>(r);
  return v;
}
Value Value::Function(ClosurePtr f) {
  Value v;
  v.type_ = Type::kFunction;
  v.ptr_ = std::move(f);
  return v;
}

const std::string& Value::AsString() const {
  static const std::string kEmpty;
  return type_ == Type::kString ? *static_cast<const std::string*>(ptr_.get()) : kEmpty;
}
const ValueList& Value::AsVector() const {
  static const ValueList kEmpty;
  return type_ == Type::kVector ? *static_cast<const ValueList*>(ptr_.get()) : kEmpty;
}
VectorPtr Value::VectorShared() const {
  if (type_ != Type::kVector) return std::make_shared<const ValueList>();
  return VectorPtr(ptr_, static_cast<const ValueList*>(ptr_.get()));
}
const Range& Value::AsRange() const {
  static const Range kEmpty;
  return type_ == Type::kRange ? *static_cast<const Range*>(ptr_.get()) : kEmpty;
}
ClosurePtr Value::AsFunction() const {
  if (type_ != Type::kFunction) return nullptr;
  return ClosurePtr(ptr_, static_cast<const Closure*>(ptr_.get()));
}

bool Value::Truthy() const {
  switch (type_) {
    case Type::kUndef:
      return false;
    case Type::kBool:
      return num_ != 0;
    case Type::kNumber:
      return num_ != 0;  // NaN is true
    case Type::kString:
      return !AsString().empty();
    case Type::kVector:
      return !AsVector().empty();
    case Type::kRange:
      return true;
    case Type::kFunction:
      return true;
  }
  return false;
}

size_t Value::StringLength() const {
  size_t n = 0;
  for (unsigned char c : AsString())
    if ((c & 0xC0) != 0x80) ++n;
  return n;
}

bool Value::operator==(const Value& o) const {
  if (type_ != o.type_) return false;
  switch (type_) {
    case Type::kUndef:
      return true;
    case Type::kBool:
    case Type::kNumber:
      return num_ == o.num_;
    case Type::kString:
      return ptr_ == o.ptr_ || AsString() == o.AsString();
    case Type::kVector: {
      const ValueList& a = AsVector();
      const ValueList& b = o.AsVector();
      if (a.size() != b.size()) return false;
      if (num_ > kMaxNestedElements && o.num_ > kMaxNestedElements)
        ThrowTooLargeToCompare(*this, o);
      for (size_t i = 0; i < a.size(); ++i)
        if (!(a[i] == b[i])) return false;
      return true;
    }
    case Type::kRange: {
      // OpenSCAD 2021.01 (RangeType::operator==): two empty ranges are equal (NaN parts or a
      // step pointing away, so [0:NAN:INF] == itself), otherwise begin, step and the number
      // of values must agree ([0:1:3] == [0:1:3.5]).
      const Range& x = AsRange();
      const Range& y = o.AsRange();
      uint32_t n = x.Count(), m = y.Count();
      if (n == 0 || m == 0) return n == m;
      return ptr_ == o.ptr_ || (x.begin == y.begin && x.step == y.step && n == m);
    }
    case Type::kFunction:
      return ptr_ == o.ptr_;
  }
  return false;
}

size_t Value::Hash() const {
  size_t h = static_cast<size_t>(type_) * 0x9e3779b97f4a7c15ull;
  auto mix = [&h](size_t x) { h ^= x + 0x9e3779b97f4a7c15ull + (h << 6) + (h >> 2); };
  switch (type_) {
    case Type::kUndef:
      break;
    case Type::kBool:
    case Type::kNumber:
      mix(std::hash<double>()(num_ == 0 ? 0.0 : num_));
      break;
    case Type::kString:
      mix(std::hash<std::string>()(AsString()));
      break;
    case Type::kVector:
      if (num_ > kMaxNestedElements) ThrowTooLargeToCompare(*this, *this);
      for (const Value& v : AsVector()) mix(v.Hash());
      break;
    case Type::kRange: {
      // Consistent with operator==: empty ranges alike, else begin, step and count.
      const Range& r = AsRange();
      uint32_t n = r.Count();
      mix(n);
      if (n == 0) break;
      mix(std::hash<double>()(r.begin == 0 ? 0.0 : r.begin));
      mix(std::hash<double>()(r.step == 0 ? 0.0 : r.step));
      break;
    }
    case Type::kFunction:
      mix(std::hash<const void*>()(ptr_.get()));
      break;
  }
  return h;
}

// --- number formatting ---------------------------------------------------------------------

std::string FormatNumber(double d) {
  if (std::isnan(d)) return "nan";
  if (std::isinf(d)) return d < 0 ? "-inf" : "inf";
  if (d == 0) return "0";
  // Exact decimal expansion (glibc prints exact digits), then round half away from zero at
  // six significant digits; 40 digits decide every tie a double can produce in practice.
  char buf[80];
  std::snprintf(buf, sizeof buf, "%.40e", std::fabs(d));
  char digits[8];
  int ndig = 0;
  const char* p = buf;
  for (; *p && *p != 'e' && ndig < 7; ++p)
    if (*p >= '0' && *p <= '9') digits[ndig++] = *p;
  while (*p && *p != 'e') ++p;
  int exp10 = std::atoi(p + 1);
  bool up = digits[6] >= '5';
  int mant[6];
  for (int i = 0; i < 6; ++i) mant[i] = digits[i] - '0';
  if (up) {
    int i = 5;
    while (i >= 0 && mant[i] == 9) mant[i--] = 0;
    if (i < 0) {
      mant[0] = 1;
      for (int k = 1; k < 6; ++k) mant[k] = 0;
      ++exp10;
    } else {
      ++mant[i];
    }
  }
  int last = 5;  // last non-zero significant digit
  while (last > 0 && mant[last] == 0) --last;
  std::string out = d < 0 ? "-" : "";
  if (exp10 > -6 && exp10 < 6) {
    if (exp10 >= 0) {
      for (int i = 0; i <= exp10; ++i) out += static_cast<char>('0' + mant[i]);
      if (last > exp10) {
        out += '.';
        for (int i = exp10 + 1; i <= last; ++i) out += static_cast<char>('0' + mant[i]);
      }
    } else {
      out += "0.";
      for (int i = 0; i < -exp10 - 1; ++i) out += '0';
      for (int i = 0; i <= last; ++i) out += static_cast<char>('0' + mant[i]);
    }
  } else {
    out += static_cast<char>('0' + mant[0]);
    if (last > 0) {
      out += '.';
      for (int i = 1; i <= last; ++i) out += static_cast<char>('0' + mant[i]);
    }
    out += 'e';
    out += exp10 < 0 ? '-' : '+';
    out += std::to_string(exp10 < 0 ? -exp10 : exp10);
  }
  return out;
}

static void AppendRange(std::string& out, const Range& r) {
  out += '[';
  out += FormatNumber(r.begin);
  out += " : ";
  out += FormatNumber(r.step);
  out += " : ";
  out += FormatNumber(r.end);
  out += ']';
}

void ThrowStringTooLong() {
  throw ValueTooLarge{"string too long (limit kMaxStringBytes = " +
                      std::to_string(kMaxStringBytes) + " bytes)"};
}
void ThrowTooLargeToCompare(const Value& a, const Value& b) {
  throw ValueTooLarge{"vector too large to compare: " +
                      FormatNumber(std::min(a.NestedElements(), b.NestedElements())) +
                      " elements in all, counting each occurrence of a shared sub-vector" +
                      " (limit kMaxNestedElements = " +
                      std::to_string(uint64_t(kMaxNestedElements)) + ")"};
}
void ThrowVectorTooLong() {
  throw ValueTooLarge{"vector too long (limit kMaxVectorElements = " +
                      std::to_string(kMaxVectorElements) + " elements)"};
}

void AppendValue(std::string& out, const Value& v, bool quoteStrings) {
  if (out.size() > kMaxStringBytes) ThrowStringTooLong();
  switch (v.type()) {
    case Type::kUndef:
      out += "undef";
      break;
    case Type::kBool:
      out += v.AsBool() ? "true" : "false";
      break;
    case Type::kNumber:
      out += FormatNumber(v.AsNumber());
      break;
    case Type::kString:
      if (quoteStrings) out += '"';
      out += v.AsString();
      if (quoteStrings) out += '"';
      break;
    case Type::kVector: {
      // Every element prints at least one byte: a vector sharing more elements than that
      // (kMaxNestedElements) would only reach the limit after a long walk.
      if (v.NestedElements() > double(kMaxStringBytes)) ThrowStringTooLong();
      out += '[';
      bool first = true;
      for (const Value& e : v.AsVector()) {
        if (!first) out += ", ";
        first = false;
        AppendValue(out, e, true);
      }
      out += ']';
      break;
    }
    case Type::kRange:
      AppendRange(out, v.AsRange());
      break;
    case Type::kFunction:
      out += ClosureText(*v.AsFunction());
      break;
  }
}

std::string Value::ToEcho() const {
  std::string s;
  AppendValue(s, *this, true);
  return s;
}
std::string Value::ToStr() const {
  std::string s;
  AppendValue(s, *this, false);
  return s;
}

// --- UTF-8 ---------------------------------------------------------------------------------

std::vector<std::string_view> SplitUtf8(std::string_view s) {
  std::vector<std::string_view> out;
  size_t i = 0;
  while (i < s.size()) {
    unsigned char c = static_cast<unsigned char>(s[i]);
    size_t n = c < 0x80 ? 1 : (c >> 5) == 6 ? 2 : (c >> 4) == 14 ? 3 : (c >> 3) == 30 ? 4 : 1;
    if (i + n > s.size()) n = 1;
    for (size_t k = 1; k < n; ++k)
      if ((static_cast<unsigned char>(s[i + k]) & 0xC0) != 0x80) {
        n = 1;
        break;
      }
    out.push_back(s.substr(i, n));
    i += n;
  }
  return out;
}

std::string EncodeUtf8(uint32_t cp) {
  std::string s;
  if (cp == 0 || cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF)) return s;
  if (cp < 0x80) {
    s += static_cast<char>(cp);
  } else if (cp < 0x800) {
    s += static_cast<char>(0xC0 | (cp >> 6));
    s += static_cast<char>(0x80 | (cp & 0x3F));
  } else if (cp < 0x10000) {
    s += static_cast<char>(0xE0 | (cp >> 12));
    s += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
    s += static_cast<char>(0x80 | (cp & 0x3F));
  } else {
    s += static_cast<char>(0xF0 | (cp >> 18));
    s += static_cast<char>(0x80 | ((cp >> 12) & 0x3F));
    s += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
    s += static_cast<char>(0x80 | (cp & 0x3F));
  }
  return s;
}

}  // namespace bspcsg::eval
