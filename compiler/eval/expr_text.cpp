// eval/expr_text.cpp — OpenSCAD's Expression::print, reproduced node by node.
#include "expr_text.h"

#include "front/ast_dump.h"
#include "value.h"

namespace bspcsg::eval {

using namespace front;

namespace {


std::string ArgsText(const std::vector<Argument>& args, const char* sep = ", ") {
  std::string s;
  for (size_t i = 0; i < args.size(); ++i) {
    if (i) s += sep;
    if (!args[i].name.Empty()) s += args[i].name.Str() + " = ";
    s += ExprText(*args[i].value);
  }
  return s;
}

std::string LcBody(const Expr& e) { return "(" + ExprText(e) + ")"; }

}  // namespace

std::string ParamsText(const std::vector<Parameter>& params) {
  std::string s;
  for (size_t i = 0; i < params.size(); ++i) {
    if (i) s += ", ";
    s += params[i].name.Str();
    if (params[i].defaultValue) s += " = " + ExprText(*params[i].defaultValue);
  }
  return s;
}

std::string ExprText(const Expr& e) {
  switch (e.kind) {
    case ExprKind::kNumber:
      return FormatNumber(e.As<NumberExpr>().value);
    case ExprKind::kString:
      return front::QuoteString(e.As<StringExpr>().value);
    case ExprKind::kBool:
      return e.As<BoolExpr>().value ? "true" : "false";
    case ExprKind::kUndef:
      return "undef";
    case ExprKind::kIdent:
      return e.As<IdentExpr>().name.Str();
    case ExprKind::kVector: {
      std::string s = "[";
      const auto& v = e.As<VectorExpr>().elements;
      for (size_t i = 0; i < v.size(); ++i) {
        if (i) s += ", ";
        s += ExprText(*v[i]);
      }
      return s + "]";
    }
    case ExprKind::kRange: {
      const auto& r = e.As<RangeExpr>();
      std::string s = "[" + ExprText(*r.begin);
      if (r.step) s += " : " + ExprText(*r.step);
      return s + " : " + ExprText(*r.end) + "]";
    }
    case ExprKind::kUnary: {
      const auto& u = e.As<UnaryExpr>();
      if (u.op == UnaryOp::kPlus) return ExprText(*u.operand);
      return std::string(UnaryOpText(u.op)) + ExprText(*u.operand);
    }
    case ExprKind::kBinary: {
      const auto& b = e.As<BinaryExpr>();
      return "(" + ExprText(*b.lhs) + " " + BinaryOpText(b.op) + " " + ExprText(*b.rhs) + ")";
    }
    case ExprKind::kTernary: {
      const auto& t = e.As<TernaryExpr>();
      return "(" + ExprText(*t.cond) + " ? " + ExprText(*t.then) + " : " + ExprText(*t.otherwise) +
             ")";
    }
    case ExprKind::kIndex: {
      const auto& i = e.As<IndexExpr>();
      return ExprText(*i.object) + "[" + ExprText(*i.index) + "]";
    }
    case ExprKind::kMember: {
      const auto& m = e.As<MemberExpr>();
      return ExprText(*m.object) + "." + m.member.Str();
    }
    case ExprKind::kCall: {
      const auto& c = e.As<CallExpr>();
      std::string callee = ExprText(*c.callee);
      if (c.callee->kind != ExprKind::kIdent) callee = "(" + callee + ")";
      return callee + "(" + ArgsText(c.args) + ")";
    }
    case ExprKind::kFunctionLit: {
      const auto& f = e.As<FunctionLitExpr>();
      return "function(" + ParamsText(f.params) + ") " + ExprText(*f.body);
    }
    case ExprKind::kLet: {
      const auto& l = e.As<LetExpr>();
      return "let(" + ArgsText(l.bindings) + ") " + ExprText(*l.body);
    }
    case ExprKind::kAssert: {
      const auto& a = e.As<AssertExpr>();
      return "assert(" + ArgsText(a.args) + ")" + (a.body ? " " + ExprText(*a.body) : "");
    }
    case ExprKind::kEcho: {
      const auto& a = e.As<EchoExpr>();
      return "echo(" + ArgsText(a.args) + ")" + (a.body ? " " + ExprText(*a.body) : "");
    }
    case ExprKind::kLcFor: {
      // Several bindings print as nested loops, as OpenSCAD's parser builds them.
      const auto& f = e.As<LcForExpr>();
      std::string s;
      std::string close;
      for (size_t i = 0; i < f.bindings.size(); ++i) {
        if (i) s += "(";
        s += "for(" + f.bindings[i].name.Str() + " = " + ExprText(*f.bindings[i].value) + ") ";
        if (i) close += ")";
      }
      return s + LcBody(*f.body) + close;
    }
    case ExprKind::kLcForC: {
      const auto& f = e.As<LcForCExpr>();
      return "for(" + ArgsText(f.init) + ";" + ExprText(*f.cond) + ";" + ArgsText(f.update) + ") " +
             ExprText(*f.body);
    }
    case ExprKind::kLcIf: {
      const auto& i = e.As<LcIfExpr>();
      std::string s = "if(" + ExprText(*i.cond) + ") " + LcBody(*i.then);
      if (i.otherwise) s += " else " + LcBody(*i.otherwise);
      return s;
    }
    case ExprKind::kLcEach:
      return "each " + LcBody(*e.As<LcEachExpr>().operand);
    case ExprKind::kLcLet: {
      const auto& l = e.As<LcLetExpr>();
      return "let(" + ArgsText(l.bindings) + ") " + LcBody(*l.body);
    }
  }
  return "?";
}

}  // namespace bspcsg::eval
