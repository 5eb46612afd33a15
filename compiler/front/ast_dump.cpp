// front/ast_dump.cpp — the S-expression dump described in ast_dump.h.
#include "front/ast_dump.h"

#include <charconv>
#include <cmath>

namespace bspcsg::front {

std::string QuoteString(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    switch (c) {
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\";
        break;
      case '\n':
        out += "\\n";
        break;
      case '\t':
        out += "\\t";
        break;
      case '\r':
        out += "\\r";
        break;
      default:
        out += c;
    }
  }
  return out + "\"";
}
namespace {

class Dumper {
 public:
  std::string out;

  void Number(double v) {
    if (std::isnan(v)) {
      out += "nan";
    } else if (std::isinf(v)) {
      out += v < 0 ? "-inf" : "inf";
    } else {
      char buf[32];
      auto r = std::to_chars(buf, buf + sizeof buf, v);
      out.append(buf, r.ptr);
    }
  }
  void String(const std::string& s) { out += QuoteString(s); }
  void Args(const std::vector<Argument>& args) {
    out += '(';
    for (size_t i = 0; i < args.size(); ++i) {
      if (i) out += ' ';
      Arg(args[i]);
    }
    out += ')';
  }
  void Arg(const Argument& a) {
    if (a.name.Empty()) {
      Expr(*a.value);
    } else {
      out += "(= " + a.name.Str() + ' ';
      Expr(*a.value);
      out += ')';
    }
  }
  void Params(const std::vector<Parameter>& ps) {
    out += '(';
    for (size_t i = 0; i < ps.size(); ++i) {
      if (i) out += ' ';
      if (ps[i].defaultValue) {
        out += "(= " + ps[i].name.Str() + ' ';
        Expr(*ps[i].defaultValue);
        out += ')';
      } else {
        out += ps[i].name.Str();
      }
    }
    out += ')';
  }
  void Opt(const ExprPtr& e) {
    if (e) {
      out += ' ';
      Expr(*e);
    }
  }
  void Expr(const front::Expr& e) {
    switch (e.kind) {
      case ExprKind::kNumber:
        Number(e.As<NumberExpr>().value);
        return;
      case ExprKind::kString:
        String(e.As<StringExpr>().value);
        return;
      case ExprKind::kBool:
        out += e.As<BoolExpr>().value ? "true" : "false";
        return;
      case ExprKind::kUndef:
        out += "undef";
        return;
      case ExprKind::kIdent:
        out += e.As<IdentExpr>().name.Str();
        return;
      case ExprKind::kVector: {
        out += "(vec";
        for (const ExprPtr& x : e.As<VectorExpr>().elements) Opt(x);
        out += ')';
        return;
      }
      case ExprKind::kRange: {
        const auto& r = e.As<RangeExpr>();
        out += "(range";
        Opt(r.begin);
        Opt(r.step);
        Opt(r.end);
        out += ')';
        return;
      }
      case ExprKind::kUnary: {
        const auto& u = e.As<UnaryExpr>();
        static const char* const kNames[] = {"neg", "pos", "not", "bitnot"};
        out += '(';
        out += kNames[static_cast<int>(u.op)];
        Opt(u.operand);
        out += ')';
        return;
      }
      case ExprKind::kBinary: {
        const auto& b = e.As<BinaryExpr>();
        out += '(';
        out += BinaryOpText(b.op);
        Opt(b.lhs);
        Opt(b.rhs);
        out += ')';
        return;
      }
      case ExprKind::kTernary: {
        const auto& t = e.As<TernaryExpr>();
        out += "(?";
        Opt(t.cond);
        Opt(t.then);
        Opt(t.otherwise);
        out += ')';
        return;
      }
      case ExprKind::kIndex: {
        const auto& i = e.As<IndexExpr>();
        out += "(index";
        Opt(i.object);
        Opt(i.index);
        out += ')';
        return;
      }
      case ExprKind::kMember: {
        const auto& m = e.As<MemberExpr>();
        out += "(member";
        Opt(m.object);
        out += ' ' + m.member.Str() + ')';
        return;
      }
      case ExprKind::kCall: {
        const auto& c = e.As<CallExpr>();
        out += "(call";
        Opt(c.callee);
        for (const Argument& a : c.args) {
          out += ' ';
          Arg(a);
        }
        out += ')';
        return;
      }
      case ExprKind::kFunctionLit: {
        const auto& f = e.As<FunctionLitExpr>();
        out += "(function ";
        Params(f.params);
        Opt(f.body);
        out += ')';
        return;
      }
      case ExprKind::kLet:
      case ExprKind::kLcLet: {
        bool lc = e.kind == ExprKind::kLcLet;
        out += lc ? "(lc-let " : "(let ";
        Args(lc ? e.As<LcLetExpr>().bindings : e.As<LetExpr>().bindings);
        Opt(lc ? e.As<LcLetExpr>().body : e.As<LetExpr>().body);
        out += ')';
        return;
      }
      case ExprKind::kAssert: {
        out += "(assert ";
        Args(e.As<AssertExpr>().args);
        Opt(e.As<AssertExpr>().body);
        out += ')';
        return;
      }
      case ExprKind::kEcho: {
        out += "(echo ";
        Args(e.As<EchoExpr>().args);
        Opt(e.As<EchoExpr>().body);
        out += ')';
        return;
      }
      case ExprKind::kLcFor: {
        out += "(lc-for ";
        Args(e.As<LcForExpr>().bindings);
        Opt(e.As<LcForExpr>().body);
        out += ')';
        return;
      }
      case ExprKind::kLcForC: {
        const auto& f = e.As<LcForCExpr>();
        out += "(lc-forc ";
        Args(f.init);
        Opt(f.cond);
        out += ' ';
        Args(f.update);
        Opt(f.body);
        out += ')';
        return;
      }
      case ExprKind::kLcIf: {
        const auto& i = e.As<LcIfExpr>();
        out += "(lc-if";
        Opt(i.cond);
        Opt(i.then);
        Opt(i.otherwise);
        out += ')';
        return;
      }
      case ExprKind::kLcEach: {
        out += "(lc-each";
        Opt(e.As<LcEachExpr>().operand);
        out += ')';
        return;
      }
    }
  }
  void Mods(uint8_t m) {
    if (m == kModNone) return;
    out += " mods:";
    if (m & kModRoot) out += '!';
    if (m & kModHighlight) out += '#';
    if (m & kModBackground) out += '%';
    if (m & kModDisable) out += '*';
  }
  void Body(const StmtList& list) {
    out += '(';
    for (size_t i = 0; i < list.size(); ++i) {
      if (i) out += ' ';
      Stmt(*list[i]);
    }
    out += ')';
  }
  void Stmt(const front::Stmt& s) {
    switch (s.kind) {
      case StmtKind::kAssignment: {
        const auto& a = s.As<AssignmentStmt>();
        out += "(= " + a.name.Str();
        Opt(a.value);
        out += ')';
        return;
      }
      case StmtKind::kModuleCall: {
        const auto& c = s.As<ModuleCallStmt>();
        out += "(inst";
        Mods(c.modifiers);
        out += ' ' + c.name.Str() + ' ';
        Args(c.args);
        for (const StmtPtr& child : c.children) {
          out += ' ';
          Stmt(*child);
        }
        out += ')';
        return;
      }
      case StmtKind::kIf: {
        const auto& i = s.As<IfStmt>();
        out += "(if";
        Mods(i.modifiers);
        Opt(i.cond);
        out += ' ';
        Body(i.thenBody);
        if (i.hasElse) {
          out += ' ';
          Body(i.elseBody);
        }
        out += ')';
        return;
      }
      case StmtKind::kFunctionDef: {
        const auto& f = s.As<FunctionDefStmt>();
        out += "(function " + f.name.Str() + ' ';
        Params(f.params);
        Opt(f.body);
        out += ')';
        return;
      }
      case StmtKind::kModuleDef: {
        const auto& m = s.As<ModuleDefStmt>();
        out += "(module " + m.name.Str() + ' ';
        Params(m.params);
        for (const StmtPtr& b : m.body) {
          out += ' ';
          Stmt(*b);
        }
        out += ')';
        return;
      }
    }
  }
};

}  // namespace

std::string DumpExpr(const Expr& e) {
  Dumper d;
  d.Expr(e);
  return d.out;
}

std::string DumpStmt(const Stmt& s) {
  Dumper d;
  d.Stmt(s);
  return d.out;
}

std::string DumpFile(const ParsedFile& f) {
  Dumper d;
  for (const UseDecl& u : f.uses) {
    d.out += "(use ";
    d.String(u.path);
    d.out += ")\n";
  }
  for (const StmtPtr& s : f.statements) {
    d.Stmt(*s);
    d.out += '\n';
  }
  return d.out;
}

}  // namespace bspcsg::front
