// front/ast.cpp — names of AST enums.
#include "front/ast.h"

namespace bspcsg::front {

const char* UnaryOpText(UnaryOp op) {
  switch (op) {
    case UnaryOp::kNeg:
      return "-";
    case UnaryOp::kPlus:
      return "+";
    case UnaryOp::kNot:
      return "!";
    case UnaryOp::kBitNot:
      return "~";
  }
  return "?";
}

const char* BinaryOpText(BinaryOp op) {
  switch (op) {
    case BinaryOp::kOr:
      return "||";
    case BinaryOp::kAnd:
      return "&&";
    case BinaryOp::kEq:
      return "==";
    case BinaryOp::kNe:
      return "!=";
    case BinaryOp::kLt:
      return "<";
    case BinaryOp::kLe:
      return "<=";
    case BinaryOp::kGt:
      return ">";
    case BinaryOp::kGe:
      return ">=";
    case BinaryOp::kBitOr:
      return "|";
    case BinaryOp::kBitAnd:
      return "&";
    case BinaryOp::kShl:
      return "<<";
    case BinaryOp::kShr:
      return ">>";
    case BinaryOp::kAdd:
      return "+";
    case BinaryOp::kSub:
      return "-";
    case BinaryOp::kMul:
      return "*";
    case BinaryOp::kDiv:
      return "/";
    case BinaryOp::kMod:
      return "%";
    case BinaryOp::kPow:
      return "^";
  }
  return "?";
}

const char* ExprKindName(ExprKind k) {
  switch (k) {
    case ExprKind::kNumber:
      return "number";
    case ExprKind::kString:
      return "string";
    case ExprKind::kBool:
      return "bool";
    case ExprKind::kUndef:
      return "undef";
    case ExprKind::kIdent:
      return "identifier";
    case ExprKind::kVector:
      return "vector";
    case ExprKind::kRange:
      return "range";
    case ExprKind::kUnary:
      return "unary";
    case ExprKind::kBinary:
      return "binary";
    case ExprKind::kTernary:
      return "ternary";
    case ExprKind::kIndex:
      return "index";
    case ExprKind::kMember:
      return "member";
    case ExprKind::kCall:
      return "call";
    case ExprKind::kFunctionLit:
      return "function literal";
    case ExprKind::kLet:
      return "let";
    case ExprKind::kAssert:
      return "assert";
    case ExprKind::kEcho:
      return "echo";
    case ExprKind::kLcFor:
      return "list for";
    case ExprKind::kLcForC:
      return "list C-style for";
    case ExprKind::kLcIf:
      return "list if";
    case ExprKind::kLcEach:
      return "each";
    case ExprKind::kLcLet:
      return "list let";
  }
  return "?";
}

const char* StmtKindName(StmtKind k) {
  switch (k) {
    case StmtKind::kAssignment:
      return "assignment";
    case StmtKind::kModuleCall:
      return "module instantiation";
    case StmtKind::kIf:
      return "if";
    case StmtKind::kFunctionDef:
      return "function definition";
    case StmtKind::kModuleDef:
      return "module definition";
  }
  return "?";
}

}  // namespace bspcsg::front
