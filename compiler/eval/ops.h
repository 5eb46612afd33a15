// eval/ops.h — OpenSCAD's operators on values: arithmetic (with vector and matrix forms),
// comparison, indexing. An undefined operation returns undef and, at the top level only,
// sets *warning to OpenSCAD 2021.01's text ("undefined operation (string + number)").
#pragma once
#include <string>

#include "value.h"

namespace bspcsg::eval {

enum class BinOp : uint8_t { kAdd, kSub, kMul, kDiv, kMod, kPow, kLt, kLe, kGt, kGe, kEq, kNe };
const char* BinOpText(BinOp op);  // "+", "<=", ...

Value Binary(BinOp op, const Value& a, const Value& b, std::string* warning);
Value Negate(const Value& a, std::string* warning);
Value Not(const Value& a);
// x[i]: vectors, strings (by code point), ranges ([0] begin, [1] step, [2] end); else undef.
Value Index(const Value& a, const Value& i);

}  // namespace bspcsg::eval
