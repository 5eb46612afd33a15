// eval/expr_text.h — prints an expression the way OpenSCAD 2021.01 does in assertion messages
// and function values: every binary operation parenthesised, "(c ? a : b)", "let(a = 1) e".
#pragma once
#include <string>

#include "front/ast.h"

namespace bspcsg::eval {

std::string ExprText(const front::Expr& e);
std::string ParamsText(const std::vector<front::Parameter>& params);  // "x, y = 2"

}  // namespace bspcsg::eval
