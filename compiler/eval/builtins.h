// eval/builtins.h — OpenSCAD 2021.01's builtin functions (math, lists, strings, search,
// rands, version, is_*), and the exact-degree trigonometry the geometry builtins share.
// As in 2021.01, builtin functions take their arguments by position (names are ignored);
// wrong counts or types give undef and a warning through the host.
#pragma once
#include <random>
#include <string>
#include <string_view>
#include <vector>

#include "value.h"

namespace bspcsg::eval {

// What a builtin function may ask of the evaluator.
class BuiltinHost {
 public:
  virtual ~BuiltinHost() = default;
  virtual void Warn(const std::string& message) = 0;
  // Name of the n-th enclosing user module (0 = current); nullptr when out of range.
  virtual const std::string* ParentModuleName(size_t n) const = 0;
  virtual size_t ModuleDepth() const = 0;
  virtual std::mt19937& Random() = 0;
  // Charges `n` evaluation steps (kMaxEvalSteps) for a builtin's own work; false when the
  // evaluation must stop (the error is reported): the builtin returns at once.
  virtual bool Steps(uint64_t n) = 0;
};

using BuiltinFunction = Value (*)(const std::vector<Value>& args, BuiltinHost& host);
// nullptr if `name` is not a builtin function.
BuiltinFunction FindBuiltinFunction(std::string_view name);

// Exact-degree trig (OpenSCAD's sin_degrees etc.): exact at multiples of 30/45/90 degrees.
double SinDeg(double deg);
double CosDeg(double deg);
double TanDeg(double deg);

// The Python-style hash OpenSCAD 2021.01 uses to turn a rands() seed into an mt19937 seed.
uint32_t SeedHash(double seed);
// Seed of the shared generator before any seeded rands() call: fixed, so builds stay
// deterministic (OpenSCAD seeds unseeded rands() from the clock).
inline constexpr uint32_t kDefaultRandomSeed = 5489u;

}  // namespace bspcsg::eval
