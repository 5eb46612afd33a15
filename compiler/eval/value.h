// eval/value.h — the runtime values of the OpenSCAD language: undef, bool, number, string,
// vector, range and function (closure), with OpenSCAD 2021.01's printing rules (echo, str).
// Values are immutable; strings and vectors are shared, so copies are cheap.
#pragma once
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace bspcsg::eval {

class Value;
struct Closure;  // a function literal with its captured scope (defined by the evaluator)

using ValueList = std::vector<Value>;
using VectorPtr = std::shared_ptr<const ValueList>;
using StringPtr = std::shared_ptr<const std::string>;
using ClosurePtr = std::shared_ptr<const Closure>;

enum class Type : uint8_t { kUndef, kBool, kNumber, kString, kVector, kRange, kFunction };
const char* TypeName(Type t);  // OpenSCAD's names in warnings: "undefined", "bool", "number", ...

struct Range {
  double begin = 0, step = 1, end = 0;
  // Number of values, OpenSCAD's rule (0 for NaN parts or a step pointing away, 2^32-1 when
  // unbounded, modulo 2^32 past that); a step of 0 iterates nothing although it reports 2^32-1.
  uint32_t Count() const;
  double At(uint32_t k) const { return begin + step * k; }
  bool operator==(const Range&) const = default;
};

class Value {
 public:
  Value() = default;  // undef
  static Value Undef() { return Value(); }
  static Value Bool(bool b);
  static Value Number(double d);
  static Value String(std::string s);
  static Value Vector(ValueList items);
  static Value Vector(VectorPtr items);
  static Value RangeOf(const Range& r);
  static Value Function(ClosurePtr f);

  Type type() const { return type_; }
  bool IsUndef() const { return type_ == Type::kUndef; }
  bool IsBool() const { return type_ == Type::kBool; }
  bool IsNumber() const { return type_ == Type::kNumber; }
  bool IsString() const { return type_ == Type::kString; }
  bool IsVector() const { return type_ == Type::kVector; }
  bool IsRange() const { return type_ == Type::kRange; }
  bool IsFunction() const { return type_ == Type::kFunction; }

  bool AsBool() const { return num_ != 0; }  // only for kBool
  double AsNumber() const { return num_; }   // only for kNumber
  const std::string& AsString() const;       // only for kString ("" otherwise)
  const ValueList& AsVector() const;         // only for kVector ([] otherwise)
  VectorPtr VectorShared() const;
  const Range& AsRange() const;   // only for kRange
  ClosurePtr AsFunction() const;  // only for kFunction

  bool Truthy() const;
  // Number of UTF-8 code points of a string.
  size_t StringLength() const;

  // echo() form: strings quoted. str() form: top-level strings bare.
  std::string ToEcho() const;
  std::string ToStr() const;

  bool operator==(const Value& o) const;
  bool operator!=(const Value& o) const { return !(*this == o); }

  // Hash consistent with ==, for CSG parameter hashing.
  size_t Hash() const;

  // Vectors: levels of nesting ([] and [1] are 1, [[1]] 2) and elements in all, nested ones
  // included and a shared sub-vector counted each time it occurs; 0 for other values.
  uint32_t Nesting() const { return depth_; }
  double NestedElements() const { return type_ == Type::kVector ? num_ : 0; }

 private:
  void Measure(const ValueList& items);  // sets depth_ and num_ of a vector, or throws

  // 32 bytes: the tag, a vector's nesting, the number/bool (a vector's nested element count),
  // and one shared payload (string, vector, range or closure) whose type the tag names. Large
  // lists stay compact.
  Type type_ = Type::kUndef;
  uint32_t depth_ = 0;
  double num_ = 0;
  std::shared_ptr<const void> ptr_;
};

// OpenSCAD's number format: 6 significant digits, ties away from zero, fixed for exponents
// -6 < e < 6, otherwise "1.5e+7"; trailing zeros removed; nan, inf, -inf; -0 → "0".
std::string FormatNumber(double d);
// Appends the echo text of v (strings quoted, unescaped) to out.
void AppendValue(std::string& out, const Value& v, bool quoteStrings);

// Size limits of single values, so that a doubling loop (str(s, s), concat(l, l), a list that
// shares itself as x = [x, x] and is then printed) ends in an error at its expression instead
// of exhausting memory. OpenSCAD has none (it runs out of memory).
inline constexpr size_t kMaxStringBytes = size_t{1} << 26;      // 64 MiB of text
inline constexpr size_t kMaxVectorElements = size_t{1} << 24;   // 16 Mi elements (512 MiB)
// Nesting of vectors ([[[...]]] built by a tail-recursive x = [x]): printing, comparing,
// hashing and freeing a value recurse once per level, on the evaluation stack.
inline constexpr uint32_t kMaxVectorNesting = 100000;
// Elements of a vector in all, counting a shared sub-vector each time (y = [x, x] repeated 60
// times is 2^60 elements in a few bytes: fine to hold): two such vectors are not compared (==,
// <, and search, max, ... through them), which would walk every element. Printing one stops at
// once at kMaxStringBytes; arithmetic on one builds real lists, bounded by kMaxValueBytes.
inline constexpr double kMaxNestedElements = double(size_t{1} << 28);
// Memory held by all live strings, vectors, variable scopes and CSG nodes together, so that
// many values each within the limits above (a list of a million 32 MiB strings, a billion
// numbers in lists of a thousand, millions of nested let() scopes, 10^8 nodes of two nested
// for()s) end in an error instead of exhausting memory.
inline constexpr size_t kMaxValueBytes = size_t{2} << 30;  // 2 GiB
// Thrown where a value would pass a limit; the evaluator reports it at the expression.
struct ValueTooLarge {
  std::string message;
};
[[noreturn]] void ThrowStringTooLong();
[[noreturn]] void ThrowVectorTooLong();
// For a comparison of a and b, both vectors beyond kMaxNestedElements.
[[noreturn]] void ThrowTooLargeToCompare(const Value& a, const Value& b);
// Bytes held by live strings, vectors and scopes (what kMaxValueBytes bounds).
size_t LiveValueBytes();
// A share of kMaxValueBytes held by another object of the evaluator (a variable scope, a CSG
// node) while it lives: the constructor and Add throw ValueTooLarge past the limit.
class ValueBytesCharge {
 public:
  ValueBytesCharge() = default;
  explicit ValueBytesCharge(size_t bytes);
  ValueBytesCharge(const ValueBytesCharge& o) : ValueBytesCharge(o.bytes_) {}
  ValueBytesCharge& operator=(const ValueBytesCharge&) { return *this; }
  ~ValueBytesCharge();
  void Add(size_t bytes);  // charges `bytes` more (throws ValueTooLarge past the limit)

 private:
  size_t bytes_ = 0;
};
// Text of a function value, "function(x) (x * 2)"; implemented by the evaluator.
std::string ClosureText(const Closure& c);

// UTF-8 helpers: split into code points (invalid bytes become single characters).
std::vector<std::string_view> SplitUtf8(std::string_view s);
std::string EncodeUtf8(uint32_t codePoint);  // "" for invalid code points

}  // namespace bspcsg::eval
