// front/ast.h — the abstract syntax tree the parser builds and the evaluator walks.
//
// Shape: every node has a `kind` tag and a SourceLoc; walk with a switch on `kind` and
// `node.As<XxxExpr>()`. Children are owned through std::unique_ptr (ExprPtr / StmtPtr); a tree is
// owned by its ParsedFile (front/parser.h). Identifiers are interned Symbols (front/symbol.h).
//
// The parser normalises (all as OpenSCAD does):
//  * `include <f>` is textual: the included statements appear in place; there is no node.
//  * `use <f>` is listed in ParsedFile::uses, not as a statement.
//  * Bare blocks `{ ... }` are not scopes: their statements are spliced into the enclosing list.
//  * Empty statements `;` produce nothing.
//  * `*` (disable) instantiations are dropped (still syntax-checked); they never reach the tree,
//    so they do not count in $children.
//  * Parentheses leave no node: `(a+b)` is the BinaryExpr itself.
//  * `for`, `intersection_for`, `let`, `echo`, `assert`, `each` statements are ModuleCallStmts
//    with that name (the evaluator treats them as builtin modules); `if` is an IfStmt.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "front/source.h"
#include "front/symbol.h"

namespace bspcsg::front {

// ---------------------------------------------------------------------------------------------
// Expressions
// ---------------------------------------------------------------------------------------------

enum class ExprKind : uint8_t {
  kNumber,       // NumberExpr
  kString,       // StringExpr
  kBool,         // BoolExpr
  kUndef,        // UndefExpr
  kIdent,        // IdentExpr           x, $fn, PI
  kVector,       // VectorExpr          [a, b, for(...) c]
  kRange,        // RangeExpr           [b:e], [b:s:e]
  kUnary,        // UnaryExpr           -a, +a, !a, ~a
  kBinary,       // BinaryExpr          a+b ...
  kTernary,      // TernaryExpr         c ? a : b
  kIndex,        // IndexExpr           a[i]
  kMember,       // MemberExpr          a.x
  kCall,         // CallExpr            f(args)  (callee is any expression)
  kFunctionLit,  // FunctionLitExpr     function(x, y=1) body
  kLet,          // LetExpr             let(a=1) body
  kAssert,       // AssertExpr          assert(c, msg) [body]
  kEcho,         // EchoExpr            echo(args) [body]
  // List-comprehension elements: only as VectorExpr elements or inside one another.
  kLcFor,   // LcForExpr               for(i=..., j=...) body
  kLcForC,  // LcForCExpr              for(init; cond; update) body
  kLcIf,    // LcIfExpr                if(c) a [else b]
  kLcEach,  // LcEachExpr              each v
  kLcLet,   // LcLetExpr               let(a=1) <comprehension>
};

enum class UnaryOp : uint8_t { kNeg, kPlus, kNot, kBitNot };

// Ordered lowest to highest precedence group (see grammar/bspcsg.ebnf).
enum class BinaryOp : uint8_t {
  kOr,      // ||
  kAnd,     // &&
  kEq,      // ==
  kNe,      // !=
  kLt,      // <
  kLe,      // <=
  kGt,      // >
  kGe,      // >=
  kBitOr,   // |   (dev syntax)
  kBitAnd,  // &   (dev syntax)
  kShl,     // <<  (dev syntax)
  kShr,     // >>  (dev syntax)
  kAdd,     // +
  kSub,     // -
  kMul,     // *
  kDiv,     // /
  kMod,     // %
  kPow,     // ^   (right-assoc)
};

const char* UnaryOpText(UnaryOp op);    // "-", "+", "!", "~"
const char* BinaryOpText(BinaryOp op);  // "||", "&&", "==", ... "^"
const char* ExprKindName(ExprKind k);   // "number", "vector", ...

struct Expr;
using ExprPtr = std::unique_ptr<Expr>;

// `name = value` or a positional `value` (name.Empty()), in calls, let/for bindings, echo/assert.
struct Argument {
  Symbol name;  // empty for positional arguments
  ExprPtr value;
  SourceLoc loc;  // of the name if named, else of the value
};

// A function/module parameter with an optional default.
struct Parameter {
  Symbol name;
  ExprPtr defaultValue;  // null if none
  SourceLoc loc;
};

struct Expr {
  ExprKind kind;
  SourceLoc loc;  // the first token of the expression, except: binary/ternary/index/member/call
                  // nodes sit at their operator token ('+', '?', '[', '.', '(')

  explicit Expr(ExprKind k, SourceLoc l) : kind(k), loc(l) {}
  virtual ~Expr() = default;
  Expr(const Expr&) = delete;
  Expr& operator=(const Expr&) = delete;

  template <class T>
  const T& As() const {
    return static_cast<const T&>(*this);
  }
  template <class T>
  T& As() {
    return static_cast<T&>(*this);
  }
  // True for the kLc* kinds (list-comprehension elements).
  bool IsComprehension() const { return kind >= ExprKind::kLcFor; }
};

struct NumberExpr : Expr {
  double value;
  NumberExpr(SourceLoc l, double v) : Expr(ExprKind::kNumber, l), value(v) {}
};
struct StringExpr : Expr {
  std::string value;  // escapes decoded, UTF-8
  StringExpr(SourceLoc l, std::string v) : Expr(ExprKind::kString, l), value(std::move(v)) {}
};
struct BoolExpr : Expr {
  bool value;
  BoolExpr(SourceLoc l, bool v) : Expr(ExprKind::kBool, l), value(v) {}
};
struct UndefExpr : Expr {
  explicit UndefExpr(SourceLoc l) : Expr(ExprKind::kUndef, l) {}
};
struct IdentExpr : Expr {
  Symbol name;
  IdentExpr(SourceLoc l, Symbol n) : Expr(ExprKind::kIdent, l), name(n) {}
};
struct VectorExpr : Expr {
  std::vector<ExprPtr> elements;  // plain expressions and/or kLc* elements
  explicit VectorExpr(SourceLoc l) : Expr(ExprKind::kVector, l) {}
};
struct RangeExpr : Expr {
  ExprPtr begin;
  ExprPtr step;  // null for [b:e]
  ExprPtr end;
  explicit RangeExpr(SourceLoc l) : Expr(ExprKind::kRange, l) {}
};
struct UnaryExpr : Expr {
  UnaryOp op;
  ExprPtr operand;
  UnaryExpr(SourceLoc l, UnaryOp o, ExprPtr e)
      : Expr(ExprKind::kUnary, l), op(o), operand(std::move(e)) {}
};
struct BinaryExpr : Expr {
  BinaryOp op;
  ExprPtr lhs;
  ExprPtr rhs;
  BinaryExpr(SourceLoc l, BinaryOp o, ExprPtr a, ExprPtr b)
      : Expr(ExprKind::kBinary, l), op(o), lhs(std::move(a)), rhs(std::move(b)) {}
};
struct TernaryExpr : Expr {
  ExprPtr cond;
  ExprPtr then;
  ExprPtr otherwise;
  explicit TernaryExpr(SourceLoc l) : Expr(ExprKind::kTernary, l) {}
};
struct IndexExpr : Expr {
  ExprPtr object;
  ExprPtr index;
  explicit IndexExpr(SourceLoc l) : Expr(ExprKind::kIndex, l) {}
};
struct MemberExpr : Expr {
  ExprPtr object;
  Symbol member;  // x, y, z (dev: anything)
  explicit MemberExpr(SourceLoc l) : Expr(ExprKind::kMember, l) {}
};
struct CallExpr : Expr {
  ExprPtr callee;  // usually an IdentExpr (named function or variable holding a function)
  std::vector<Argument> args;
  explicit CallExpr(SourceLoc l) : Expr(ExprKind::kCall, l) {}
};
struct FunctionLitExpr : Expr {
  std::vector<Parameter> params;
  ExprPtr body;
  explicit FunctionLitExpr(SourceLoc l) : Expr(ExprKind::kFunctionLit, l) {}
};
struct LetExpr : Expr {
  std::vector<Argument> bindings;  // sequential; positional ones are kept (evaluator warns)
  ExprPtr body;
  explicit LetExpr(SourceLoc l) : Expr(ExprKind::kLet, l) {}
};
struct AssertExpr : Expr {
  std::vector<Argument> args;  // (condition, message)
  ExprPtr body;                // null if absent (value undef)
  explicit AssertExpr(SourceLoc l) : Expr(ExprKind::kAssert, l) {}
};
struct EchoExpr : Expr {
  std::vector<Argument> args;
  ExprPtr body;  // null if absent (value undef)
  explicit EchoExpr(SourceLoc l) : Expr(ExprKind::kEcho, l) {}
};

// for (i = a, j = b) body — several bindings are nested loops, i outermost.
struct LcForExpr : Expr {
  std::vector<Argument> bindings;
  ExprPtr body;  // an expression or another kLc* element
  explicit LcForExpr(SourceLoc l) : Expr(ExprKind::kLcFor, l) {}
};
// for (init; cond; update) body — C-style.
struct LcForCExpr : Expr {
  std::vector<Argument> init;
  ExprPtr cond;
  std::vector<Argument> update;
  ExprPtr body;
  explicit LcForCExpr(SourceLoc l) : Expr(ExprKind::kLcForC, l) {}
};
struct LcIfExpr : Expr {
  ExprPtr cond;
  ExprPtr then;
  ExprPtr otherwise;  // null without else
  explicit LcIfExpr(SourceLoc l) : Expr(ExprKind::kLcIf, l) {}
};
struct LcEachExpr : Expr {
  ExprPtr operand;  // an expression or a kLc* element
  explicit LcEachExpr(SourceLoc l) : Expr(ExprKind::kLcEach, l) {}
};
struct LcLetExpr : Expr {
  std::vector<Argument> bindings;
  ExprPtr body;  // always a kLc* element
  explicit LcLetExpr(SourceLoc l) : Expr(ExprKind::kLcLet, l) {}
};

// ---------------------------------------------------------------------------------------------
// Statements
// ---------------------------------------------------------------------------------------------

enum class StmtKind : uint8_t {
  kAssignment,   // AssignmentStmt     x = e;
  kModuleCall,   // ModuleCallStmt     name(args) child
  kIf,           // IfStmt             if (c) child [else child]
  kFunctionDef,  // FunctionDefStmt    function f(params) = e;
  kModuleDef,    // ModuleDefStmt      module m(params) statement
};

const char* StmtKindName(StmtKind k);

// Modifier bits on instantiations (module calls and if). `*` never appears: such instantiations
// are dropped by the parser.
enum Modifier : uint8_t {
  kModNone = 0,
  kModRoot = 1,        // !
  kModHighlight = 2,   // #
  kModBackground = 4,  // %
  kModDisable = 8,     // * (reserved; the parser drops these)
};

struct Stmt;
using StmtPtr = std::unique_ptr<Stmt>;
using StmtList = std::vector<StmtPtr>;

struct Stmt {
  StmtKind kind;
  SourceLoc loc;  // first token (the name for calls/assignments, the keyword otherwise)

  explicit Stmt(StmtKind k, SourceLoc l) : kind(k), loc(l) {}
  virtual ~Stmt() = default;
  Stmt(const Stmt&) = delete;
  Stmt& operator=(const Stmt&) = delete;

  template <class T>
  const T& As() const {
    return static_cast<const T&>(*this);
  }
  template <class T>
  T& As() {
    return static_cast<T&>(*this);
  }
};

struct AssignmentStmt : Stmt {
  Symbol name;
  ExprPtr value;
  AssignmentStmt(SourceLoc l, Symbol n) : Stmt(StmtKind::kAssignment, l), name(n) {}
};

// An instantiation `name(args) child`. children: the flattened child statements
// (instantiations, and assignments from a child block). Calls to for, intersection_for, let,
// echo, assert, each are ModuleCallStmts too.
struct ModuleCallStmt : Stmt {
  uint8_t modifiers = kModNone;  // Modifier bits
  Symbol name;
  std::vector<Argument> args;
  StmtList children;
  SourceLoc modifierLoc;  // of the first modifier character, if any
  ModuleCallStmt(SourceLoc l, Symbol n) : Stmt(StmtKind::kModuleCall, l), name(n) {}
};

struct IfStmt : Stmt {
  uint8_t modifiers = kModNone;
  ExprPtr cond;
  StmtList thenBody;
  StmtList elseBody;
  bool hasElse = false;
  SourceLoc elseLoc;  // of `else` if present
  SourceLoc modifierLoc;
  explicit IfStmt(SourceLoc l) : Stmt(StmtKind::kIf, l) {}
};

struct FunctionDefStmt : Stmt {
  Symbol name;
  std::vector<Parameter> params;
  ExprPtr body;
  SourceLoc nameLoc;
  FunctionDefStmt(SourceLoc l, Symbol n) : Stmt(StmtKind::kFunctionDef, l), name(n) {}
};

struct ModuleDefStmt : Stmt {
  Symbol name;
  std::vector<Parameter> params;
  StmtList body;  // flattened; may contain definitions
  SourceLoc nameLoc;
  ModuleDefStmt(SourceLoc l, Symbol n) : Stmt(StmtKind::kModuleDef, l), name(n) {}
};

}  // namespace bspcsg::front
