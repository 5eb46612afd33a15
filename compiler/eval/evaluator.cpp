// eval/evaluator.cpp — the interpreter: expressions (with the tail-call loop), scoping,
// statements, user functions/modules, children(), include/use, -D, echo/assert. Builtin
// geometry modules are in modules.cpp, builtin functions in builtins.cpp.
#include <pthread.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <iostream>

#include "expr_text.h"
#include "interp.h"
#include "render_warnings.h"
#include "stack_guard.h"

namespace bspcsg::eval {

using namespace front;

std::string ClosureText(const Closure& c) {
  return "function(" + ParamsText(c.lit->params) + ") " + ExprText(*c.lit->body);
}

Interpreter::Interpreter(SourceManager& sources, Diagnostics& diags, const EvalOptions& opts,
                         EvalResult& result)
    : sources_(sources), diags_(diags), opts_(opts), result_(result), cache_(sources, diags) {
  echo_ = opts.echo ? opts.echo : &std::cerr;
  sChildren_ = Symbol::Intern("$children");
  sFn_ = Symbol::Intern("$fn");
  sFa_ = Symbol::Intern("$fa");
  sFs_ = Symbol::Intern("$fs");
  sIsUndef_ = Symbol::Intern("is_undef");
  sParentModules_ = Symbol::Intern("$parent_modules");
  root_ = std::make_shared<Scope>();
  auto num = [](double d) { return Value::Number(d); };
  auto vec3 = [&](double a, double b, double c) {
    return Value::Vector(ValueList{num(a), num(b), num(c)});
  };
  root_->Set(Symbol::Intern("PI"), num(M_PI));
  root_->Set(sFn_, num(0));
  root_->Set(sFa_, num(12));
  root_->Set(sFs_, num(2));
  root_->Set(Symbol::Intern("$t"), num(0));
  root_->Set(Symbol::Intern("$preview"), Value::Bool(opts.preview));
  root_->Set(Symbol::Intern("$vpt"), vec3(0, 0, 0));
  root_->Set(Symbol::Intern("$vpr"), vec3(0, 0, 0));
  root_->Set(Symbol::Intern("$vpd"), num(500));
  root_->Set(Symbol::Intern("$vpf"), num(22.5));
  root_->Set(sParentModules_, num(0));
}

void Interpreter::Warning(SourceLoc loc, const std::string& message) {
  if (unwinding_) return;
  if (message.starts_with("DEPRECATED:") &&
      !deprecationsShown_.emplace(message, loc.file, loc.line).second)
    return;
  diags_.Warning(loc, message);
}

void Interpreter::Fail(SourceLoc loc, const std::string& message) {
  if (!unwinding_) diags_.Error(loc, message);
  throw EvalAbort{};
}

// The recursion limit is reported at the innermost call, then every pending call returns
// undef at once (no output, no warnings) down to kUnwindThrowDepth and kMaxThrowStackBytes,
// where an exception ends the run: exceptions are not thrown across thousands of frames or
// hundreds of megabytes of stack (sanitizers mishandle that).
void Interpreter::StartUnwinding(SourceLoc loc, const std::string& message) {
  diags_.Error(loc, message);
  unwinding_ = true;
}
// Which limit a call passed: kMaxCallDepth, or the stack (kEvalStackBytes) when each call nests
// deep expressions or module instantiations of its own (stack_guard.h).
static std::string RecursionLimit(int depth) {
  if (depth >= kMaxCallDepth)
    return "call depth exceeds kMaxCallDepth = " + std::to_string(kMaxCallDepth);
  return "call depth " + std::to_string(depth) + " exhausts the evaluation stack of " +
         "kEvalStackBytes = " + std::to_string(kEvalStackBytes) + " bytes";
}

void Interpreter::TooManySteps(SourceLoc loc) {
  std::string message = "evaluation takes too many steps (limit kMaxEvalSteps = " +
                        std::to_string(kMaxEvalSteps) +
                        " steps: a user function call or a loop iteration is one, a user "
                        "module call " + std::to_string(kModuleCallSteps) + ")";
  if (depth_ < kUnwindThrowDepth && EvalStackUsed() < kMaxThrowStackBytes) Fail(loc, message);
  StartUnwinding(loc, message);
}

void Interpreter::CheckUnwind() const {
  if (unwinding_ && depth_ < kUnwindThrowDepth && EvalStackUsed() < kMaxThrowStackBytes)
    throw EvalAbort{};
}

const std::string* Interpreter::ParentModuleName(size_t n) const {
  if (n >= moduleStack_.size()) return nullptr;
  return &moduleStack_[moduleStack_.size() - 1 - n];
}

// A closure stored in the scope it captured is a reference cycle (scope → value → closure →
// scope); once the run is over every closure drops its scope, which frees all of them.
void Interpreter::ReleaseClosures() {
  for (auto& w : closures_)
    if (auto c = w.lock()) c->scope.reset();
  closures_.clear();
}

void Interpreter::NoteFileRead(const std::string& path) {
  for (const std::string& p : result_.filesRead)
    if (p == path) return;
  result_.filesRead.push_back(path);
}

// --- lookup --------------------------------------------------------------------------------

Value Interpreter::LookupDynamic(const Scope& scope, Symbol name) const {
  for (const Scope* s = &scope; s; s = s->Dynamic())
    if (const Value* v = s->FindVar(name)) return *v;
  return Value();
}

Value Interpreter::EvalIdent(const IdentExpr& e, const Scope& scope, bool silent) {
  Symbol name = e.name;
  if (name.IsSpecial() && name != sChildren_) {
    for (const Scope* s = &scope; s; s = s->Dynamic())
      if (const Value* v = s->FindVar(name)) return *v;
  } else {
    for (const Scope* s = &scope; s; s = s->parent.get())
      if (const Value* v = s->FindVar(name)) return *v;
  }
  if (!silent) Warning(e.loc, "Ignoring unknown variable '" + name.Str() + "'");
  return Value();
}

const FunctionDefStmt* Interpreter::FindFunction(const Scope& scope, Symbol name, ScopePtr* where) {
  for (const Scope* s = &scope; s; s = s->parent.get()) {
    if (const FunctionDefStmt* f = s->FindFunctionHere(name)) {
      // The defining scope is s: find its owning pointer through the child that links it.
      *where = nullptr;
      return f;
    }
    for (auto lit = s->libraries.rbegin(); lit != s->libraries.rend(); ++lit) {
      Library* lib = *lit;
      if (const FunctionDefStmt* f = lib->scope->FindFunctionHere(name)) {
        *where = lib->scope;
        return f;
      }
    }
  }
  return nullptr;
}

const ModuleDefStmt* Interpreter::FindModule(const Scope& scope, Symbol name, ScopePtr* where) {
  for (const Scope* s = &scope; s; s = s->parent.get()) {
    if (const ModuleDefStmt* m = s->FindModuleHere(name)) {
      *where = nullptr;
      return m;
    }
    for (auto lit = s->libraries.rbegin(); lit != s->libraries.rend(); ++lit) {
      Library* lib = *lit;
      if (const ModuleDefStmt* m = lib->scope->FindModuleHere(name)) {
        *where = lib->scope;
        return m;
      }
    }
  }
  return nullptr;
}

// Finds the owning pointer of the scope that defines `name` as a function/module, walking from
// `scope` (whose owning pointer is `self`).
static ScopePtr OwnerOf(const ScopePtr& self, Symbol name, bool module) {
  ScopePtr s = self;
  while (s) {
    if (module ? s->FindModuleHere(name) != nullptr : s->FindFunctionHere(name) != nullptr)
      return s;
    s = s->parent;
  }
  return self;
}

// --- expressions ---------------------------------------------------------------------------

// Call arguments are evaluated last to first, as OpenSCAD 2021.01 does (visible through echo()
// side effects in arguments).
ArgValues Interpreter::EvalArgs(const std::vector<Argument>& args, const ScopePtr& scope) {
  ArgValues out(args.size());
  for (size_t i = args.size(); i-- > 0;)
    out[i] = ArgValue{args[i].name, Eval(*args[i].value, scope), args[i].loc};
  return out;
}

// OpenSCAD 2021.01 resolves a call's arguments before evaluating any: in call order, a named
// argument binds its own name (with a warning when that is no parameter, unless special, and
// when the name is bound already), a positional one the next positional parameter (replacing,
// silently, a named binding of it); a positional argument past the last parameter warns (once
// per call) and is never evaluated, nor is one whose binding a later argument replaced. The
// bindings are kept in a std::unordered_map<std::string, ...> and evaluated in its iteration
// order: the same container (libstdc++'s, as the Debian build of 2021.01) gives the same order
// here, e.g. f(a, b, c) evaluates c, b, a and the unknown q of g(q = 1, a = 2) after a.
ArgPlan Interpreter::MakeArgPlan(const std::vector<Argument>& args,
                                 const std::vector<Symbol>& known, size_t positional,
                                 SourceLoc loc) const {
  ArgPlan plan;
  std::unordered_map<std::string, uint32_t> bound;  // name → argument index
  size_t next = 0;
  bool tooMany = false;
  for (uint32_t i = 0; i < args.size(); ++i) {
    const Argument& a = args[i];
    if (a.name.Empty()) {
      if (next < positional) {
        bound[known[next++].Str()] = i;
      } else if (!tooMany) {
        plan.warnings.emplace_back(loc, "Too many unnamed arguments supplied");
        tooMany = true;  // once per call
      }
      continue;
    }
    if (!a.name.IsSpecial() && std::find(known.begin(), known.end(), a.name) == known.end())
      plan.warnings.emplace_back(a.loc, "variable " + a.name.Str() + " not specified as parameter");
    if (bound.count(a.name.Str()))
      plan.warnings.emplace_back(a.loc, "argument " + a.name.Str() + " supplied more than once");
    bound[a.name.Str()] = i;
  }
  for (const auto& [name, i] : bound) plan.binds.push_back({Symbol::Intern(name), i});
  return plan;
}

const ArgPlan& Interpreter::PlanArgs(const std::vector<Argument>& args,
                                     const std::vector<Parameter>& params, SourceLoc loc) {
  auto key = std::make_pair(static_cast<const void*>(&args), static_cast<const void*>(&params));
  auto it = argPlans_.find(key);
  if (it != argPlans_.end()) return it->second;
  std::vector<Symbol> known;
  known.reserve(params.size());
  for (const Parameter& p : params) known.push_back(p.name);
  return argPlans_.emplace(key, MakeArgPlan(args, known, known.size(), loc)).first->second;
}

ArgValues Interpreter::EvalBuiltinArgs(const std::vector<Argument>& args,
                                       const BuiltinSignature& sig, const ScopePtr& scope,
                                       SourceLoc loc) {
  auto key = std::make_pair(static_cast<const void*>(&args), static_cast<const void*>(&sig));
  auto it = argPlans_.find(key);
  if (it == argPlans_.end())
    it = argPlans_.emplace(key, MakeArgPlan(args, sig.names, sig.positional, loc)).first;
  const ArgPlan& plan = it->second;
  for (const auto& [where, message] : plan.warnings) Warning(where, message);
  ArgValues out;
  out.reserve(plan.binds.size());
  for (const ArgPlan::Bind& b : plan.binds)
    out.push_back(ArgValue{b.name, Eval(*args[b.arg].value, scope), args[b.arg].loc});
  return out;
}

ScopePtr Interpreter::BindLet(const std::vector<Argument>& bindings, const ScopePtr& scope) {
  auto s = std::make_shared<Scope>();
  s->parent = scope;
  for (const Argument& b : bindings) {
    // Sequential: each binding sees the previous ones; a repeated name keeps the first.
    if (!b.name.Empty() && s->FindVar(b.name)) {
      Warning(b.loc, "Ignoring duplicate variable assignment " + b.name.Str() + " = " +
                         ExprText(*b.value));
      continue;
    }
    Value v = Eval(*b.value, s);
    if (b.name.Empty()) continue;
    s->Set(b.name, std::move(v));
  }
  return s;
}

void Interpreter::DoEcho(const std::vector<Argument>& args, const ScopePtr& scope, SourceLoc loc) {
  std::string line = "ECHO: ";
  bool first = true;
  for (const Argument& a : args) {
    Value v = Eval(*a.value, scope);
    if (!first) line += ", ";
    first = false;
    if (!a.name.Empty()) line += a.name.Str() + " = ";
    AppendValue(line, v, true);
  }
  line += '\n';
  if (!opts_.quiet && !unwinding_) {
    *echo_ << line;
    echo_->flush();
  }
}

void Interpreter::DoAssert(const std::vector<Argument>& args, const ScopePtr& scope,
                           SourceLoc loc) {
  // OpenSCAD 2021.01 (evaluate_assert): the arguments are resolved against the parameters
  // (condition, message) in one pass, warning as for any call; then BOTH are evaluated, in
  // that order, whatever the condition's value (the message's echo and warnings appear even
  // when the assertion holds). Arguments that bind to no parameter are never evaluated.
  const Expr* cond = nullptr;
  const Expr* message = nullptr;
  size_t positional = 0;
  bool tooMany = false;
  std::vector<Symbol> named;
  for (const Argument& a : args) {
    if (a.name.Empty()) {
      if (positional < 2)
        (positional++ == 0 ? cond : message) = a.value.get();
      else if (!tooMany) {
        Warning(loc, "Too many unnamed arguments supplied");
        tooMany = true;
      }
      continue;
    }
    std::string n = a.name.Str();
    bool isCond = n == "condition", isMessage = n == "message";
    if (!isCond && !isMessage && !a.name.IsSpecial())
      Warning(a.loc, "variable " + n + " not specified as parameter");
    bool seen = (isCond && cond) || (isMessage && message);
    for (Symbol s : named) seen = seen || s == a.name;
    if (seen) Warning(a.loc, "argument " + n + " supplied more than once");
    named.push_back(a.name);
    if (isCond) cond = a.value.get();
    if (isMessage) message = a.value.get();
  }
  Value c;
  if (cond)
    c = Eval(*cond, scope);
  else
    Warning(loc, "Ignoring unknown variable 'condition'");
  Value m = message ? Eval(*message, scope) : Value();
  if (c.Truthy() || unwinding_) return;
  std::string text = "Assertion" + (cond ? " '" + ExprText(*cond) + "'" : std::string()) + " failed";
  if (!m.IsUndef()) text += ": " + m.ToEcho();
  Fail(loc, text);
}

Value Interpreter::EvalRange(const RangeExpr& e, const ScopePtr& scope) {
  Value b = Eval(*e.begin, scope);
  Value s = e.step ? Eval(*e.step, scope) : Value::Number(1);
  Value en = Eval(*e.end, scope);
  if (!b.IsNumber() || !s.IsNumber() || !en.IsNumber()) return Value();
  Range r{b.AsNumber(), s.AsNumber(), en.AsNumber()};
  auto literal = [](const Expr* x) {
    while (x->kind == ExprKind::kUnary) x = x->As<UnaryExpr>().operand.get();
    return x->kind == ExprKind::kNumber;
  };
  bool isLiteral =
      literal(e.begin.get()) && literal(e.end.get()) && (!e.step || literal(e.step.get()));
  if (!e.step && r.end < r.begin) {
    Warning(e.loc,
            "DEPRECATED: Using ranges of the form [begin:end] with begin value greater than the "
            "end value is deprecated");
    std::swap(r.begin, r.end);
  } else if (e.step && isLiteral) {
    // OpenSCAD checks only ranges written with literal numbers.
    if (r.begin < r.end && r.step < 0)
      Warning(e.loc, "begin is smaller than the end, but step is negative");
    else if (r.begin > r.end && r.step > 0)
      Warning(e.loc, "begin is greater than the end, but step is positive");
  }
  return Value::RangeOf(r);
}

template <typename F>
void Interpreter::Iterate(const Value& v, uint32_t maxRange, SourceLoc loc, F f) {
  switch (v.type()) {
    case Type::kUndef:
      return;
    case Type::kRange: {
      const Range& r = v.AsRange();
      uint32_t n = r.Count();
      if (n >= maxRange) {
        Warning(loc, "Bad range parameter in for statement: too many elements (" +
                         std::to_string(n) + ")");
        return;
      }
      if (r.step == 0) return;
      for (uint32_t k = 0; k < n; ++k) {
        Step(loc);
        f(Value::Number(r.At(k)));
      }
      return;
    }
    case Type::kVector: {
      VectorPtr keep = v.VectorShared();
      for (const Value& e : *keep) {
        Step(loc);
        f(e);
      }
      return;
    }
    case Type::kString: {
      for (std::string_view c : SplitUtf8(v.AsString())) {
        Step(loc);
        f(Value::String(std::string(c)));
      }
      return;
    }
    default:
      f(v);
      return;
  }
}

void Interpreter::EvalElement(const Expr& e, const ScopePtr& scope, ValueList& out) {
  if (out.size() > kMaxVectorElements) ThrowVectorTooLong();  // Eval reports it at the list
  switch (e.kind) {
    case ExprKind::kLcFor: {
      const auto& f = e.As<LcForExpr>();
      // Nested loops over the bindings, the first outermost; one reusable scope per level.
      std::function<void(size_t, const ScopePtr&)> loop = [&](size_t i, const ScopePtr& outer) {
        if (i == f.bindings.size()) {
          EvalElement(*f.body, outer, out);
          return;
        }
        const Argument& b = f.bindings[i];
        Value it = Eval(*b.value, outer);
        ScopePtr s;
        Iterate(it, kMaxListForRange, b.value->loc, [&](const Value& v) {
          if (!s || s.use_count() > 1) {
            s = std::make_shared<Scope>();
            s->parent = outer;
            s->vars.emplace_back(b.name, v);
          } else {
            s->vars.resize(1);
            s->vars[0].second = v;
          }
          loop(i + 1, s);
        });
      };
      loop(0, scope);
      return;
    }
    case ExprKind::kLcForC: {
      const auto& f = e.As<LcForCExpr>();
      ScopePtr s = BindLet(f.init, scope);
      int iterations = 0;
      while (Eval(*f.cond, s).Truthy()) {
        if (++iterations > kMaxForCIterations)
          Fail(e.loc, "for loop counter exceeded limit (kMaxForCIterations = " +
                          std::to_string(kMaxForCIterations) + ")");
        Step(e.loc);
        EvalElement(*f.body, s, out);
        // Updates run in order, each seeing the ones before it (as OpenSCAD).
        auto next = std::make_shared<Scope>();
        next->parent = scope;
        next->vars = s->vars;
        for (const Argument& u : f.update) next->Set(u.name, Eval(*u.value, next));
        s = std::move(next);
      }
      return;
    }
    case ExprKind::kLcIf: {
      const auto& i = e.As<LcIfExpr>();
      if (Eval(*i.cond, scope).Truthy())
        EvalElement(*i.then, scope, out);
      else if (i.otherwise)
        EvalElement(*i.otherwise, scope, out);
      return;
    }
    case ExprKind::kLcEach: {
      const auto& each = e.As<LcEachExpr>();
      if (each.operand->IsComprehension()) {
        ValueList inner;
        EvalElement(*each.operand, scope, inner);
        for (Value& v : inner) {
          if (v.IsVector() || v.IsRange() || v.IsString())
            Iterate(v, kMaxListForRange, e.loc, [&](const Value& x) { out.push_back(x); });
          else if (!v.IsUndef())
            out.push_back(std::move(v));
        }
        return;
      }
      Value v = Eval(*each.operand, scope);
      if (v.IsUndef()) return;
      if (v.IsVector() || v.IsRange() || v.IsString())
        Iterate(v, kMaxListForRange, e.loc, [&](const Value& x) { out.push_back(x); });
      else
        out.push_back(std::move(v));
      return;
    }
    case ExprKind::kLcLet: {
      const auto& l = e.As<LcLetExpr>();
      EvalElement(*l.body, BindLet(l.bindings, scope), out);
      return;
    }
    default:
      out.push_back(Eval(e, scope));
      return;
  }
}

Value Interpreter::EvalVector(const VectorExpr& e, const ScopePtr& scope) {
  ValueList out;
  out.reserve(e.elements.size());
  for (const ExprPtr& el : e.elements) EvalElement(*el, scope, out);
  return Value::Vector(std::move(out));
}

static BinOp ToBinOp(BinaryOp op) {
  switch (op) {
    case BinaryOp::kEq:
      return BinOp::kEq;
    case BinaryOp::kNe:
      return BinOp::kNe;
    case BinaryOp::kLt:
      return BinOp::kLt;
    case BinaryOp::kLe:
      return BinOp::kLe;
    case BinaryOp::kGt:
      return BinOp::kGt;
    case BinaryOp::kGe:
      return BinOp::kGe;
    case BinaryOp::kAdd:
      return BinOp::kAdd;
    case BinaryOp::kSub:
      return BinOp::kSub;
    case BinaryOp::kMul:
      return BinOp::kMul;
    case BinaryOp::kDiv:
      return BinOp::kDiv;
    case BinaryOp::kMod:
      return BinOp::kMod;
    default:
      return BinOp::kPow;
  }
}

Value Interpreter::EvalBinary(const BinaryExpr& e, const ScopePtr& scope) {
  switch (e.op) {
    case BinaryOp::kOr:
      return Value::Bool(Eval(*e.lhs, scope).Truthy() || Eval(*e.rhs, scope).Truthy());
    case BinaryOp::kAnd:
      return Value::Bool(Eval(*e.lhs, scope).Truthy() && Eval(*e.rhs, scope).Truthy());
    case BinaryOp::kBitOr:
    case BinaryOp::kBitAnd:
    case BinaryOp::kShl:
    case BinaryOp::kShr: {
      // Development-version operators: numbers truncated to int64.
      Value a = Eval(*e.lhs, scope), b = Eval(*e.rhs, scope);
      if (!a.IsNumber() || !b.IsNumber()) {
        Warning(e.loc, std::string("undefined operation (") + TypeName(a.type()) + " " +
                           BinaryOpText(e.op) + " " + TypeName(b.type()) + ")");
        return Value();
      }
      int64_t x = static_cast<int64_t>(a.AsNumber()), y = static_cast<int64_t>(b.AsNumber());
      if (e.op == BinaryOp::kBitOr) return Value::Number(static_cast<double>(x | y));
      if (e.op == BinaryOp::kBitAnd) return Value::Number(static_cast<double>(x & y));
      if (y < 0 || y >= 64) return Value();
      return Value::Number(static_cast<double>(e.op == BinaryOp::kShl ? x << y : x >> y));
    }
    default:
      break;
  }
  // OpenSCAD 2021.01 (built with GCC) evaluates the right operand first: echo() side effects
  // inside operands appear in that order.
  Value b = Eval(*e.rhs, scope);
  Value a = Eval(*e.lhs, scope);
  std::string warning;
  Value r = Binary(ToBinOp(e.op), a, b, &warning);
  if (!warning.empty()) Warning(e.loc, warning);
  return r;
}

Value Interpreter::Eval(const Expr& e, const ScopePtr& scope) {
  try {
    return EvalKind(e, scope);
  } catch (const ValueTooLarge& x) {  // reported at the innermost expression
    Fail(e.loc, x.message);
  }
}

Value Interpreter::EvalKind(const Expr& e, const ScopePtr& scope) {
  switch (e.kind) {
    case ExprKind::kNumber:
      return Value::Number(e.As<NumberExpr>().value);
    case ExprKind::kString:
      return Value::String(e.As<StringExpr>().value);
    case ExprKind::kBool:
      return Value::Bool(e.As<BoolExpr>().value);
    case ExprKind::kUndef:
      return Value();
    case ExprKind::kIdent:
      return EvalIdent(e.As<IdentExpr>(), *scope, false);
    case ExprKind::kVector:
      return EvalVector(e.As<VectorExpr>(), scope);
    case ExprKind::kRange:
      return EvalRange(e.As<RangeExpr>(), scope);
    case ExprKind::kUnary: {
      const auto& u = e.As<UnaryExpr>();
      Value v = Eval(*u.operand, scope);
      switch (u.op) {
        case UnaryOp::kNot:
          return Not(v);
        case UnaryOp::kPlus:
          if (v.IsNumber() || v.IsVector()) return v;
          Warning(e.loc, std::string("undefined operation (+") + TypeName(v.type()) + ")");
          return Value();
        case UnaryOp::kBitNot:
          if (v.IsNumber())
            return Value::Number(static_cast<double>(~static_cast<int64_t>(v.AsNumber())));
          Warning(e.loc, std::string("undefined operation (~") + TypeName(v.type()) + ")");
          return Value();
        case UnaryOp::kNeg: {
          std::string w;
          Value r = Negate(v, &w);
          if (!w.empty()) Warning(e.loc, w);
          return r;
        }
      }
      return Value();
    }
    case ExprKind::kBinary:
      return EvalBinary(e.As<BinaryExpr>(), scope);
    case ExprKind::kTernary: {
      const auto& t = e.As<TernaryExpr>();
      return Eval(Eval(*t.cond, scope).Truthy() ? *t.then : *t.otherwise, scope);
    }
    case ExprKind::kIndex: {
      const auto& i = e.As<IndexExpr>();
      Value o = Eval(*i.object, scope);
      Value k = Eval(*i.index, scope);
      return Index(o, k);
    }
    case ExprKind::kMember: {
      const auto& m = e.As<MemberExpr>();
      Value o = Eval(*m.object, scope);
      const std::string& n = m.member.Str();
      if (o.IsVector()) {
        if (n == "x") return Index(o, Value::Number(0));
        if (n == "y") return Index(o, Value::Number(1));
        if (n == "z") return Index(o, Value::Number(2));
      }
      if (o.IsRange()) {
        if (n == "begin") return Value::Number(o.AsRange().begin);
        if (n == "step") return Value::Number(o.AsRange().step);
        if (n == "end") return Value::Number(o.AsRange().end);
      }
      return Value();
    }
    case ExprKind::kCall:
      return EvalCall(e.As<CallExpr>(), scope);
    case ExprKind::kFunctionLit: {
      auto c = std::make_shared<Closure>();
      c->lit = &e.As<FunctionLitExpr>();
      c->scope = scope;
      if (closures_.size() >= closureSweepAt_) {  // forget the dead ones now and then
        std::erase_if(closures_, [](const std::weak_ptr<Closure>& w) { return w.expired(); });
        closureSweepAt_ = std::max<size_t>(1024, 2 * closures_.size());
      }
      closures_.push_back(c);
      return Value::Function(std::move(c));
    }
    case ExprKind::kLet: {
      const auto& l = e.As<LetExpr>();
      return Eval(*l.body, BindLet(l.bindings, scope));
    }
    case ExprKind::kAssert: {
      const auto& a = e.As<AssertExpr>();
      DoAssert(a.args, scope, e.loc);
      return a.body ? Eval(*a.body, scope) : Value();
    }
    case ExprKind::kEcho: {
      const auto& a = e.As<EchoExpr>();
      DoEcho(a.args, scope, e.loc);
      return a.body ? Eval(*a.body, scope) : Value();
    }
    default: {
      // A comprehension element outside a list (the parser should not produce it).
      ValueList out;
      EvalElement(e, scope, out);
      return Value::Vector(std::move(out));
    }
  }
}

Value Interpreter::EvalCall(const CallExpr& e, const ScopePtr& scope) {
  if (e.callee->kind == ExprKind::kIdent) {
    Symbol name = e.callee->As<IdentExpr>().name;
    // A variable holding a function literal wins over a named function (as OpenSCAD 2021.01).
    const Value* held = nullptr;
    for (const Scope* s = scope.get(); s && !held; s = s->parent.get()) held = s->FindVar(name);
    if (held && held->IsFunction()) {
      ClosurePtr c = held->AsFunction();
      return CallUser(nullptr, c.get(), c->scope, e.args, scope, e.loc, name);
    }
    ScopePtr where;
    if (const FunctionDefStmt* def = FindFunction(*scope, name, &where)) {
      if (!where) where = OwnerOf(scope, name, false);
      return CallUser(def, nullptr, where, e.args, scope, e.loc);
    }
    if (BuiltinFunction f = FindBuiltinFunction(name.View())) {
      std::vector<Value> args;
      args.reserve(e.args.size());
      if (name == sIsUndef_ && e.args.size() == 1 && e.args[0].value->kind == ExprKind::kIdent) {
        args.push_back(EvalIdent(e.args[0].value->As<IdentExpr>(), *scope, true));
      } else {
        // Unlike user functions and modules (last to first), OpenSCAD 2021.01's builtin
        // functions evaluate their arguments first to last: rands() after a seeded rands()
        // in concat(f(a), f(b)) draws in that order (BOSL2 shuffle()).
        for (const Argument& a : e.args) args.push_back(Eval(*a.value, scope));
      }
      loc_ = e.loc;
      return f(args, *this);
    }
    Warning(e.loc, "Ignoring unknown function '" + name.Str() + "'");
    return Value();
  }
  Value callee = Eval(*e.callee, scope);
  if (!callee.IsFunction()) {
    Warning(e.loc, std::string("Can't call function on ") + TypeName(callee.type()));
    return Value();
  }
  ClosurePtr c = callee.AsFunction();
  return CallUser(nullptr, c.get(), c->scope, e.args, scope, e.loc);
}

// OpenSCAD evaluates every default (its warnings included), even when overridden, in order
// and before the arguments: plain names resolve in the defining scope (an earlier parameter is
// not visible), special variables dynamically, through the defaults of the earlier
// $-parameters and then the caller's chain (function f(a = $fn) called as let($fn = 9) f()
// gets 9; an argument $fn = 4 to the same call is not seen).
template <typename Sel, typename Out>
void Interpreter::EvalDefaults(const std::vector<Parameter>& params, const ScopePtr& defScope,
                               Scope* caller, Sel selected, Out out) {
  ScopePtr dflts;
  auto defaultScope = [&]() -> const ScopePtr& {
    if (!dflts) {
      dflts = std::make_shared<Scope>();
      dflts->parent = defScope;
      dflts->caller = caller;
    }
    return dflts;
  };
  for (size_t i = 0; i < params.size(); ++i) {
    if (!selected(params[i].name)) continue;
    Value dflt;
    if (const Expr* d = params[i].defaultValue.get()) {
      dflt = Eval(*d, LexicalOnly(*d) ? defScope : defaultScope());
      if (params[i].name.IsSpecial()) defaultScope()->Set(params[i].name, dflt);
    }
    out(params[i].name, std::move(dflt));
  }
}

void Interpreter::BindParams(const std::vector<Parameter>& params,
                             const std::vector<Argument>& args, const ScopePtr& argScope,
                             const ScopePtr& defScope, Scope& body, SourceLoc loc,
                             bool checkUnknown) {
  EvalDefaults(
      params, defScope, body.caller, [](Symbol) { return true; },
      [&](Symbol name, Value v) { body.Set(name, std::move(v)); });
  // Then the arguments (MakeArgPlan). Every binding becomes a variable of the body, an
  // argument no parameter names included (g(q = 5) with function g(a) = q gives 5, warned).
  const ArgPlan& plan = PlanArgs(args, params, loc);
  for (const auto& [where, message] : plan.warnings) {
    // --check-parameters=false (module calls): 2021.01 skips these two checks.
    const bool unknown = message.rfind("variable ", 0) == 0 &&
                         message.size() > 27 &&
                         message.compare(message.size() - 27, 27, " not specified as parameter") == 0;
    if (!checkUnknown && (unknown || message == "Too many unnamed arguments supplied")) continue;
    Warning(where, message);
  }
  for (const ArgPlan::Bind& b : plan.binds) body.Set(b.name, Eval(*args[b.arg].value, argScope));
}

// OpenSCAD 2021.01 runs a function's tail call of itself in a loop that resolves that call
// site's arguments once: its warnings are given the first time only, and the defaults of the
// parameters the site does not bind are evaluated then (after the warnings) and reused by
// every later pass through the site, from any call (function a(n, x = $v) = n == 0 ? x :
// a(n - 1); gives let($v = 2) a(1) the $v of the first a(1) that got there). Defaults of the
// parameters the site binds are not evaluated.
void Interpreter::BindSelfTailParams(const std::vector<Parameter>& params,
                                     const std::vector<Argument>& args, const ScopePtr& argScope,
                                     const ScopePtr& defScope, Scope& body, SourceLoc loc) {
  auto key = std::make_pair(static_cast<const void*>(&args), static_cast<const void*>(&params));
  const ArgPlan& plan = PlanArgs(args, params, loc);
  auto site = tailDefaults_.find(key);
  if (site == tailDefaults_.end()) {
    for (const auto& [where, message] : plan.warnings) Warning(where, message);
    std::vector<std::pair<Symbol, Value>> defaults;
    auto unbound = [&](Symbol name) {
      for (const ArgPlan::Bind& b : plan.binds)
        if (b.name == name) return false;
      return true;
    };
    EvalDefaults(params, defScope, body.caller, unbound,
                 [&](Symbol name, Value v) { defaults.emplace_back(name, std::move(v)); });
    site = tailDefaults_.emplace(key, std::move(defaults)).first;
  }
  for (const auto& [name, v] : site->second) body.Set(name, v);
  for (const ArgPlan::Bind& b : plan.binds) body.Set(b.name, Eval(*args[b.arg].value, argScope));
}

// A default whose value cannot depend on special variables (a literal, a plain name, or a
// vector or negation of those) is evaluated in the defining scope directly.
bool Interpreter::LexicalOnly(const Expr& e) {
  switch (e.kind) {
    case ExprKind::kNumber:
    case ExprKind::kString:
    case ExprKind::kBool:
    case ExprKind::kUndef:
      return true;
    case ExprKind::kIdent:
      return !e.As<IdentExpr>().name.IsSpecial();
    case ExprKind::kUnary:
      return LexicalOnly(*e.As<UnaryExpr>().operand);
    case ExprKind::kVector:
      for (const ExprPtr& x : e.As<VectorExpr>().elements)
        if (!LexicalOnly(*x)) return false;
      return true;
    default:
      return false;
  }
}

Value Interpreter::CallUser(const FunctionDefStmt* def, const Closure* closure, ScopePtr defScope,
                            const std::vector<Argument>& args, const ScopePtr& caller,
                            SourceLoc loc, Symbol calleeName) {
  if (unwinding_) return Value();
  Value v = CallUserBody(def, closure, std::move(defScope), &args, caller, loc, calleeName);
  CheckUnwind();
  return v;
}

Value Interpreter::CallUserBody(const FunctionDefStmt* def, const Closure* closure,
                                ScopePtr defScope, const std::vector<Argument>* args,
                                const ScopePtr& caller, SourceLoc loc, Symbol calleeName) {
  Step(loc);
  if (unwinding_) return Value();
  if (++depth_ > kMaxCallDepth || StackExhausted()) {
    --depth_;
    std::string name = def                  ? def->name.Str()
                       : calleeName.Empty() ? "function literal"
                                            : calleeName.Str();
    StartUnwinding(loc, "Recursion detected calling function '" + name + "' (" +
                            RecursionLimit(depth_) + ")");
    return Value();
  }
  struct DepthGuard {
    int& d;
    ~DepthGuard() { --d; }
  } guard{depth_};
  // Keeps closures alive while their body runs (a tail call may replace the callee).
  ClosurePtr keepClosure;
  // A tail call replaces the frame, but the callee must still see, dynamically, the special
  // variables of the frames it replaces (function f($x) = g(); with g() reading $x, or
  // let($z = 3) g()): they are carried in one scope between the callee and the caller.
  ScopePtr carrier;
  // Where the pending arguments are evaluated: the caller, then the frame a tail call leaves.
  ScopePtr argScope = caller;
  bool selfTail = false;  // the pending call is a tail call of the function itself
  int tailCalls = 0;
  for (;;) {
    if (unwinding_) return Value();
    const std::vector<Parameter>& params = def ? def->params : closure->lit->params;
    const Expr* body = def ? def->body.get() : closure->lit->body.get();
    auto scope = std::make_shared<Scope>();
    scope->parent = defScope;
    scope->caller = carrier ? carrier.get() : caller.get();
    if (selfTail)
      BindSelfTailParams(params, *args, argScope, defScope, *scope, loc);
    else
      BindParams(params, *args, argScope, defScope, *scope, loc);
    ScopePtr cur = scope;
    // Walk the body while it is a tail position form; a final user call loops.
    for (;;) {
      switch (body->kind) {
        case ExprKind::kTernary: {
          const auto& t = body->As<TernaryExpr>();
          body = Eval(*t.cond, cur).Truthy() ? t.then.get() : t.otherwise.get();
          continue;
        }
        case ExprKind::kLet: {
          const auto& l = body->As<LetExpr>();
          cur = BindLet(l.bindings, cur);
          body = l.body.get();
          continue;
        }
        case ExprKind::kAssert: {
          const auto& a = body->As<AssertExpr>();
          DoAssert(a.args, cur, body->loc);
          if (!a.body) return Value();
          body = a.body.get();
          continue;
        }
        case ExprKind::kEcho: {
          const auto& a = body->As<EchoExpr>();
          DoEcho(a.args, cur, body->loc);
          if (!a.body) return Value();
          body = a.body.get();
          continue;
        }
        default:
          break;
      }
      break;
    }
    if (body->kind != ExprKind::kCall) return Eval(*body, cur);
    // Tail call: resolve the callee; a user function loops here instead of nesting.
    const auto& call = body->As<CallExpr>();
    const FunctionDefStmt* nextDef = nullptr;
    ClosurePtr nextClosure;
    ScopePtr nextScope;
    if (call.callee->kind == ExprKind::kIdent) {
      Symbol name = call.callee->As<IdentExpr>().name;
      const Value* held = nullptr;
      for (const Scope* s = cur.get(); s && !held; s = s->parent.get()) held = s->FindVar(name);
      if (held && held->IsFunction()) {
        nextClosure = held->AsFunction();
      } else {
        ScopePtr where;
        nextDef = FindFunction(*cur, name, &where);
        if (nextDef) nextScope = where ? where : OwnerOf(cur, name, false);
      }
    } else if (call.callee->kind == ExprKind::kFunctionLit ||
               call.callee->kind == ExprKind::kIdent) {
      // handled above
    }
    if (!nextDef && !nextClosure) return Eval(*body, cur);
    Step(call.loc);
    if (unwinding_) return Value();
    if (++tailCalls > kMaxTailCalls) {
      std::string name = nextDef ? nextDef->name.Str()
                         : call.callee->kind == ExprKind::kIdent
                             ? call.callee->As<IdentExpr>().name.Str()
                             : "function literal";
      Fail(call.loc, "Recursion detected calling function '" + name +
                         "' (tail calls exceed kMaxTailCalls = " + std::to_string(kMaxTailCalls) +
                         ")");
    }
    args = &call.args;
    argScope = cur;
    selfTail = nextDef ? nextDef == def : closure && nextClosure->lit == closure->lit;
    {
      std::vector<std::pair<Symbol, Value>> dyn;
      for (const Scope* d = cur.get(); d && d != caller.get(); d = d->Dynamic())
        for (const auto& [name, v] : d->vars) {
          if (!name.IsSpecial()) continue;
          bool shadowed = false;
          for (const auto& e : dyn) shadowed = shadowed || e.first == name;
          if (!shadowed) dyn.emplace_back(name, v);
        }
      if (dyn.empty()) {
        carrier.reset();
      } else {
        auto next = std::make_shared<Scope>();
        next->caller = caller.get();
        next->parent = caller;
        for (auto& e : dyn) next->Set(e.first, std::move(e.second));
        carrier = std::move(next);
      }
    }
    loc = call.loc;
    def = nextDef;
    if (nextClosure) {
      keepClosure = nextClosure;
      closure = keepClosure.get();
      defScope = closure->scope;
    } else {
      closure = nullptr;
      defScope = nextScope;
    }
  }
}

// --- statements ----------------------------------------------------------------------------

// OpenSCAD 2021.01's rules: warn when both assignments are in the main file, or in one other
// file on different lines (one file included twice is silent), or when an included file
// overwrites the main file's; the main file overriding an included one is silent.
void Interpreter::OverwriteWarning(SourceLoc first, SourceLoc later, Symbol name) {
  std::string n = name.Str();
  std::string line = std::to_string(first.line);
  if (first.file == mainFile_ && later.file == mainFile_) {
    Warning(later, n + " was assigned on line " + line + " but was overwritten");
  } else if (first.file == later.file) {
    if (first.line != later.line)
      Warning(later, n + " was assigned on line " + line + " of \"" + sources_.Name(first.file) +
                         "\" but was overwritten");
  } else if (first.file == mainFile_) {
    Warning(later, n + " was assigned on line " + line + " of \"" + sources_.Name(first.file) +
                       "\" but was overwritten");
  }
}

const BodyPlan& Interpreter::Plan(const StmtList& body) {
  auto it = plans_.find(&body);
  if (it != plans_.end()) return it->second;
  BodyPlan plan;
  std::unordered_map<Symbol, size_t, SymbolHash> index;
  for (const StmtPtr& sp : body) {
    const Stmt& s = *sp;
    switch (s.kind) {
      case StmtKind::kAssignment: {
        const auto& a = s.As<AssignmentStmt>();
        auto found = index.find(a.name);
        if (found == index.end()) {
          index.emplace(a.name, plan.assigns.size());
          plan.assigns.push_back({a.name, a.value.get(), a.loc});
        } else {
          BodyPlan::Assign& first = plan.assigns[found->second];
          OverwriteWarning(first.loc, a.loc, a.name);
          first.value = a.value.get();
        }
        break;
      }
      case StmtKind::kFunctionDef:
        plan.functions.push_back(&s.As<FunctionDefStmt>());
        break;
      case StmtKind::kModuleDef:
        plan.modules.push_back(&s.As<ModuleDefStmt>());
        break;
      default:
        plan.instantiations.push_back(&s);
        break;
    }
  }
  return plans_.emplace(&body, std::move(plan)).first->second;
}

void Interpreter::PrebuildPlans(const StmtList& body) {
  Plan(body);
  for (const StmtPtr& sp : body) {
    switch (sp->kind) {
      case StmtKind::kModuleDef:
        PrebuildPlans(sp->As<ModuleDefStmt>().body);
        break;
      case StmtKind::kModuleCall:
        PrebuildPlans(sp->As<ModuleCallStmt>().children);
        break;
      case StmtKind::kIf:
        PrebuildPlans(sp->As<IfStmt>().thenBody);
        PrebuildPlans(sp->As<IfStmt>().elseBody);
        break;
      default:
        break;
    }
  }
}

void Interpreter::Hoist(const BodyPlan& plan, Scope& scope) {
  for (const FunctionDefStmt* f : plan.functions) scope.functions.emplace_back(f->name, f);
  for (const ModuleDefStmt* m : plan.modules) scope.modules.emplace_back(m->name, m);
}

void Interpreter::ExecBody(const StmtList& body, const ScopePtr& scope,
                           std::vector<const Node*>& out, const BodyPlan* plan,
                           std::vector<SourceLoc>* locs) {
  if (!plan) plan = &Plan(body);
  Hoist(*plan, *scope);
  for (const BodyPlan::Assign& a : plan->assigns) {
    Value v = Eval(*a.value, scope);
    CheckUnwind();
    scope->Set(a.name, std::move(v));
  }
  for (const Stmt* s : plan->instantiations) {
    Instantiate(*s, scope, out, locs);
    CheckUnwind();
  }
}

const Node* Interpreter::Group(std::vector<const Node*> nodes, SourceLoc loc,
                               std::vector<SourceLoc> childLocs) {
  return result_.dag.Make(NodeKind::kGroup, NodeParams{}, std::move(nodes), kFlagNone, 0, loc,
                          std::move(childLocs));
}

std::vector<const Node*> Interpreter::Children(const StmtList& children, const ScopePtr& scope,
                                               std::vector<SourceLoc>* locs) {
  std::vector<const Node*> out;
  if (children.empty()) return out;
  auto s = std::make_shared<Scope>();
  s->parent = scope;
  ExecBody(children, s, out, nullptr, locs);
  return out;
}

static const Node* WithFlags(Dag& dag, const Node* n, uint8_t flags) {
  if (!n || (n->flags & flags) == flags) return n;
  return dag.Make(n->kind, n->params, n->children, n->flags | flags, n->dim, n->loc, n->childLocs);
}

void Interpreter::Instantiate(const Stmt& s, const ScopePtr& scope, std::vector<const Node*>& out,
                              std::vector<SourceLoc>* locs) {
  try {
    InstantiateStmt(s, scope, out, locs);
  } catch (const ValueTooLarge& x) {  // a statement's own use of a value (echo's text)
    Fail(s.loc, x.message);
  }
}

void Interpreter::InstantiateStmt(const Stmt& s, const ScopePtr& scope,
                                  std::vector<const Node*>& out, std::vector<SourceLoc>* locs) {
  uint8_t mods = 0;
  SourceLoc modLoc;
  const Node* node = nullptr;
  if (s.kind == StmtKind::kIf) {
    const auto& i = s.As<IfStmt>();
    mods = i.modifiers;
    modLoc = i.modifierLoc;
    bool c = Eval(*i.cond, scope).Truthy();
    std::vector<SourceLoc> childLocs;
    std::vector<const Node*> nodes = Children(c ? i.thenBody : i.elseBody, scope, &childLocs);
    // A branch taken is a group, even without geometry (OpenSCAD 2021.01: an operand that
    // empties an intersection); if (false) without else is nothing.
    if (c || i.hasElse) node = Group(std::move(nodes), s.loc, std::move(childLocs));
  } else if (s.kind == StmtKind::kModuleCall) {
    const auto& call = s.As<ModuleCallStmt>();
    mods = call.modifiers;
    modLoc = call.modifierLoc;
    node = ModuleCall(call, scope);
  }
  if (!node) return;
  uint8_t flags = 0;
  if (mods & kModHighlight) flags |= kFlagHighlight;
  if (mods & kModBackground) flags |= kFlagBackground;
  node = WithFlags(result_.dag, node, flags);
  if (mods & kModRoot) {
    if (!rootModifierNode_)
      rootModifierNode_ = node;
    else
      Warning(modLoc.Valid() ? modLoc : s.loc, "More than one Root Modifier (!)");
  }
  out.push_back(node);
  // Instance locations serve only the render warnings; without them nodes keep none.
  if (locs && opts_.renderWarnings) locs->push_back(s.loc);
}

const Node* Interpreter::ModuleCall(const ModuleCallStmt& call, const ScopePtr& scope) {
  bool known = false;
  const Node* n = ControlModule(call, scope, &known);
  if (known) return n;
  ScopePtr where;
  if (const ModuleDefStmt* def = FindModule(*scope, call.name, &where)) {
    if (!where) where = OwnerOf(scope, call.name, true);
    return UserModule(*def, where, call, scope);
  }
  if (!IsBuiltinModule(call.name.Str())) {
    Warning(call.loc, "Ignoring unknown module '" + call.name.Str() + "'");
    return nullptr;
  }
  ArgValues args;
  if (const BuiltinSignature* sig = FindBuiltinSignature(call.name.View()))
    args = EvalBuiltinArgs(call.args, *sig, scope, call.loc);
  // The child block sees the call's $-arguments ($fn = 8 on the call applies to children).
  auto child = std::make_shared<Scope>();
  child->parent = scope;
  for (const ArgValue& a : args)
    if (a.name.IsSpecial()) child->Set(a.name, a.value);
  // Primitives ignore (and never evaluate) their children; BuiltinModule warns.
  static const char* const kLeaves[] = {"cube",   "sphere",  "cylinder", "polyhedron", "square",
                                        "circle", "polygon", "import",   "text",       "surface"};
  bool leaf = false;
  for (const char* l : kLeaves) leaf = leaf || call.name.Str() == l;
  if (leaf && !call.children.empty())
    Warning(call.loc, "module " + call.name.Str() + "() does not support child modules");
  auto children = [&](std::vector<SourceLoc>* locs) {
    std::vector<const Node*> kids;
    if (!call.children.empty() && !leaf) ExecBody(call.children, child, kids, nullptr, locs);
    loc_ = call.loc;  // the children's calls moved it
    return kids;
  };
  loc_ = call.loc;
  return BuiltinModule(call, args, *child, children, &known);
}

const Node* Interpreter::UserModule(const ModuleDefStmt& def, const ScopePtr& defScope,
                                    const ModuleCallStmt& call, const ScopePtr& scope) {
  if (unwinding_) return nullptr;
  Step(call.loc, kModuleCallSteps);
  if (unwinding_) return nullptr;
  if (depth_ + 1 > kMaxCallDepth || StackExhausted()) {
    StartUnwinding(call.loc, "Recursion detected calling module '" + def.name.Str() + "' (" +
                                 RecursionLimit(depth_) + ")");
    return nullptr;
  }
  ++depth_;
  struct Guard {
    Interpreter& in;
    ~Guard() {
      --in.depth_;
      in.moduleStack_.pop_back();
    }
  } guard{*this};
  moduleStack_.push_back(def.name.Str());
  ModuleFrame frame;
  frame.children = &call.children;
  frame.callSite = scope;
  for (const StmtPtr& c : call.children)
    if (c->kind == StmtKind::kModuleCall || c->kind == StmtKind::kIf) ++frame.childCount;
  auto body = std::make_shared<Scope>();
  body->parent = defScope;
  body->caller = scope.get();
  body->frame = &frame;
  body->Set(sChildren_, Value::Number(static_cast<double>(frame.childCount)));
  body->Set(sParentModules_, Value::Number(static_cast<double>(moduleStack_.size())));
  BindParams(def.params, call.args, scope, defScope, *body, call.loc, opts_.checkParameters);
  const BodyPlan& plan = Plan(def.body);
  for (const BodyPlan::Assign& a : plan.assigns) {
    ExprKind k = a.value->kind;
    bool literal = k == ExprKind::kNumber || k == ExprKind::kString || k == ExprKind::kBool ||
                   k == ExprKind::kUndef;
    if (!literal) continue;
    for (const Parameter& p : def.params)
      if (p.name == a.name)
        Warning(a.loc, "Module " + def.name.Str() + ": Parameter " + a.name.Str() +
                           " is overwritten with a literal");
  }
  std::vector<const Node*> nodes;
  std::vector<SourceLoc> childLocs;
  ExecBody(def.body, body, nodes, &plan, &childLocs);
  if (unwinding_) return nullptr;
  return Group(std::move(nodes), call.loc, std::move(childLocs));
}

const Node* Interpreter::ControlModule(const ModuleCallStmt& call, const ScopePtr& scope,
                                       bool* known) {
  const std::string& name = call.name.Str();
  *known = true;
  if (name == "for" || name == "intersection_for") {
    bool inter = name == "intersection_for";
    std::vector<const Node*> nodes;
    std::vector<SourceLoc> childLocs;
    std::function<void(size_t, const ScopePtr&)> loop = [&](size_t i, const ScopePtr& outer) {
      if (i == call.args.size()) {
        // Every iteration's children join the one node, for intersection_for too: OpenSCAD
        // 2021.01 intersects all of them (`intersection_for (i = [0:1]) { a(i); b(i); }` is
        // a0 ∩ b0 ∩ a1 ∩ b1, not (a0 ∪ b0) ∩ (a1 ∪ b1)).
        ExecBody(call.children, outer, nodes, nullptr, &childLocs);
        return;
      }
      const Argument& b = call.args[i];
      Value it = Eval(*b.value, outer);
      Iterate(it, kMaxModuleForRange, call.loc, [&](const Value& v) {
        auto s = std::make_shared<Scope>();
        s->parent = outer;
        if (!b.name.Empty()) s->Set(b.name, v);
        loop(i + 1, s);
      });
    };
    if (!call.args.empty()) loop(0, scope);  // for() without bindings does nothing
    return result_.dag.Make(inter ? NodeKind::kIntersection : NodeKind::kGroup, NodeParams{},
                            std::move(nodes), kFlagNone, 0, call.loc, std::move(childLocs));
  }
  if (name == "let" || name == "assign") {
    if (name == "assign")
      Warning(call.loc,
              "DEPRECATED: The assign() module will be removed in future releases. "
              "Use a regular assignment instead.");
    ScopePtr s = BindLet(call.args, scope);
    std::vector<const Node*> nodes;
    std::vector<SourceLoc> childLocs;
    ExecBody(call.children, s, nodes, nullptr, &childLocs);
    return Group(std::move(nodes), call.loc, std::move(childLocs));  // a group, even empty
  }
  if (name == "echo" || name == "assert") {
    if (name == "echo")
      DoEcho(call.args, scope, call.loc);
    else
      DoAssert(call.args, scope, call.loc);
    std::vector<SourceLoc> childLocs;
    std::vector<const Node*> nodes = Children(call.children, scope, &childLocs);
    return nodes.empty() ? nullptr : Group(std::move(nodes), call.loc, std::move(childLocs));
  }
  if (name == "children" || name == "child") {
    if (name == "child")
      Warning(SourceLoc{},
              "DEPRECATED: child() will be removed in future releases. Use "
              "children() instead.");
    // Nearest enclosing user-module body (lexically).
    const Scope* s = scope.get();
    while (s && !s->frame) s = s->parent.get();
    if (!s) return nullptr;
    const ModuleFrame& f = *s->frame;
    ArgValues args = EvalArgs(call.args, scope);
    // Instantiable children in order; child assignments still run in the block's scope.
    std::vector<const Stmt*> insts;
    for (const StmtPtr& c : *f.children)
      if (c->kind == StmtKind::kModuleCall || c->kind == StmtKind::kIf) insts.push_back(c.get());
    std::vector<size_t> pick;
    bool single = !args.empty() && args[0].value.IsNumber();  // the child itself, no group
    if (name == "child") {
      // child(n): the child (n truncated; anything but a number is child 0), located warnings.
      single = true;
      double d =
          !args.empty() && args[0].value.IsNumber() ? std::trunc(args[0].value.AsNumber()) : 0;
      if (d < 0) {
        Warning(call.loc, "Negative child index (" + FormatNumber(d) + ") not allowed");
        return nullptr;
      }
      if (!(d < static_cast<double>(insts.size()))) {
        Warning(call.loc, "Child index (" + FormatNumber(d) + ") out of bounds (" +
                              std::to_string(insts.size()) + " children)");
        return nullptr;
      }
      pick.push_back(static_cast<size_t>(d));
    } else if (args.empty()) {
      for (size_t i = 0; i < insts.size(); ++i) pick.push_back(i);
    } else {
      auto add = [&](const Value& v) {
        if (!v.IsNumber()) {
          Warning(call.loc, "Bad parameter type (" + v.ToEcho() +
                                ") for children, only accept: "
                                "empty, number, vector, range");
          return;
        }
        double d = v.AsNumber();
        // OpenSCAD prints these two without a location.
        if (d < 0) {
          Warning(SourceLoc{}, "Negative children index (" + FormatNumber(d) + ") not allowed");
          return;
        }
        if (d >= static_cast<double>(insts.size())) {
          Warning(SourceLoc{}, "Children index (" + FormatNumber(d) + ") out of bounds (" +
                                   std::to_string(insts.size()) + " children)");
          return;
        }
        pick.push_back(static_cast<size_t>(d));
      };
      const Value& a = args[0].value;
      if (a.IsNumber()) {
        add(a);
      } else if (a.IsVector()) {
        for (const Value& v : a.AsVector()) add(v);
      } else if (a.IsRange()) {
        Iterate(a, kMaxModuleForRange, call.loc, add);
      } else {
        add(a);
      }
    }
    // The child block is one scope per children() call: its assignments, then the picks.
    auto block = std::make_shared<Scope>();
    block->parent = f.callSite;
    block->caller = scope.get();
    const BodyPlan& plan = Plan(*f.children);
    Hoist(plan, *block);
    for (const BodyPlan::Assign& a : plan.assigns) block->Set(a.name, Eval(*a.value, block));
    std::vector<const Node*> nodes;
    std::vector<SourceLoc> childLocs;
    // The module stays on the module stack while its children run (parent_module()).
    for (size_t i : pick) Instantiate(*insts[i], block, nodes, &childLocs);
    // children(i) and child() are the child itself; children(), children([..]) and ranges are a
    // group (empty or not, as OpenSCAD prints them).
    if (single) return nodes.empty() ? nullptr : nodes[0];
    return Group(std::move(nodes), call.loc, std::move(childLocs));
  }
  *known = false;
  return nullptr;
}

// --- files ---------------------------------------------------------------------------------

Library* Interpreter::GetLibrary(uint32_t fileId) {
  auto it = libraries_.find(fileId);
  if (it != libraries_.end()) return it->second.get();
  auto lib = std::make_unique<Library>();
  Library* raw = lib.get();
  libraries_.emplace(fileId, std::move(lib));
  raw->file = &cache_.Get(fileId);
  NoteFileRead(sources_.Path(fileId).empty() ? sources_.Name(fileId) : sources_.Path(fileId));
  for (uint32_t inc : raw->file->includes)
    NoteFileRead(sources_.Path(inc).empty() ? sources_.Name(inc) : sources_.Path(inc));
  if (!raw->file->Ok()) throw EvalAbort{};
  raw->scope = std::make_shared<Scope>();
  raw->scope->parent = root_;
  PrebuildPlans(raw->file->statements);
  const BodyPlan& plan = Plan(raw->file->statements);
  Hoist(plan, *raw->scope);
  AddUses(raw->file->uses, *raw->scope);
  // A used file runs no statements, but its top-level variables are visible to its functions.
  for (const BodyPlan::Assign& a : plan.assigns)
    raw->scope->Set(a.name, Eval(*a.value, raw->scope));
  return raw;
}

void Interpreter::AddUses(const std::vector<UseDecl>& uses, Scope& scope) {
  for (const UseDecl& u : uses) {
    if (u.fileId == kNoFile) continue;  // the parser has warned
    Library* lib = GetLibrary(u.fileId);
    bool have = false;
    for (Library* l : scope.libraries) have = have || l == lib;
    if (!have) scope.libraries.push_back(lib);
  }
}

void Interpreter::Run(uint32_t mainFile) {
  mainFile_ = mainFile;
  const ParsedFile& file = cache_.Get(mainFile);
  NoteFileRead(sources_.Path(mainFile).empty() ? sources_.Name(mainFile) : sources_.Path(mainFile));
  for (uint32_t inc : file.includes)
    NoteFileRead(sources_.Path(inc).empty() ? sources_.Name(inc) : sources_.Path(inc));
  if (!file.Ok() || diags_.HasErrors()) throw EvalAbort{};
  // -D name=value: parsed as expressions; they replace the file's assignment of that name at
  // its position, silently, or are appended.
  std::vector<std::pair<Symbol, const Expr*>> defines;
  for (size_t index = 0; index < opts_.defines.size(); ++index) {
    const std::string& d = opts_.defines[index];
    size_t eq = d.find('=');
    if (eq == std::string::npos || eq == 0) {
      diags_.Error(SourceLoc{}, "-D expects name=value, got '" + d + "'");
      throw EvalAbort{};
    }
    // The name: one identifier ([$]word characters), blanks around it ignored (OpenSCAD parses
    // "name=value;" as a statement, so anything else there is its syntax error).
    std::string name = d.substr(0, eq);
    auto blank = [](char c) { return c == ' ' || c == '\t'; };
    while (!name.empty() && blank(name.back())) name.pop_back();
    name.erase(0, std::min(name.size(), name.find_first_not_of(" \t")));
    bool word = !name.empty() && name != "$";
    for (size_t i = 0; i < name.size(); ++i) {
      unsigned char c = static_cast<unsigned char>(name[i]);
      if (!std::isalnum(c) && c != '_' && !(c == '$' && i == 0)) word = false;
    }
    if (!word) {
      diags_.Error(SourceLoc{}, "-D expects name=value with a variable name, got '" + d + "'");
      throw EvalAbort{};
    }
    // A trailing ';' is accepted, as OpenSCAD's "name=value;" line makes it an empty statement.
    std::string value = d.substr(eq + 1);
    while (!value.empty() && (blank(value.back()) || value.back() == '\n')) value.pop_back();
    if (!value.empty() && value.back() == ';') value.pop_back();
    // OpenSCAD appends "\n\x03\n" and one "name=value;" line per -D to the main file, so its
    // messages about a -D expression name a line past the end of the main file. Ours name the
    // -D text itself: "<command line -D N>:1:COL" (N counts the -D options from 1), with that
    // text as the excerpt.
    std::string text = d.substr(0, eq + 1) + value;
    for (char& c : text)
      if (c == '\n' || c == '\r') c = ' ';  // one line: columns stay those of the -D text
    std::string source = index < opts_.defineSources.size() ? opts_.defineSources[index] : "";
    if (source.empty()) source = "<command line -D " + std::to_string(index + 1) + ">";
    uint32_t id = sources_.AddString(std::move(source), std::move(text));
    ExprPtr e = ParseExpression(sources_, id, diags_, static_cast<uint32_t>(eq + 1));
    if (!e) throw EvalAbort{};
    defines.emplace_back(Symbol::Intern(name), e.get());
    defineExprs_.push_back(std::move(e));
  }
  PrebuildPlans(file.statements);
  BodyPlan plan = Plan(file.statements);
  for (auto& [name, expr] : defines) {
    bool replaced = false;
    for (auto& a : plan.assigns)
      if (a.name == name) {
        a.value = expr;
        replaced = true;
      }
    if (!replaced) plan.assigns.push_back({name, expr, expr->loc});
  }
  auto top = std::make_shared<Scope>();
  top->parent = root_;
  AddUses(file.uses, *top);
  std::vector<const Node*> nodes;
  std::vector<SourceLoc> childLocs;
  ExecBody(file.statements, top, nodes, &plan, &childLocs);
  const Node* rootNode;
  try {  // a node is charged against kMaxValueBytes; the root is made outside any statement
    if (rootModifierNode_)
      rootNode = result_.dag.Make(NodeKind::kRoot, NodeParams{}, {rootModifierNode_}, kFlagNone,
                                  0, {}, {rootModifierNode_->loc});
    else
      rootNode = result_.dag.Make(NodeKind::kRoot, NodeParams{}, std::move(nodes), kFlagNone, 0,
                                  {}, std::move(childLocs));
  } catch (const ValueTooLarge& x) {
    Fail(SourceLoc{}, x.message);
  }
  result_.dag.SetRoot(rootNode);
  // OpenSCAD's render-time warnings about children of the wrong dimension, after every
  // evaluation message as in OpenSCAD.
  if (opts_.renderWarnings && !diags_.HasErrors()) ReportRenderWarnings(result_.dag, diags_);
}

// --- entry ---------------------------------------------------------------------------------

namespace {

struct RunArgs {
  Interpreter* in;
  uint32_t file;
  bool ok = false;
  size_t stackBytes = 0;  // of the thread RunThread runs on; 0: unknown (no stack check)
};

void* RunThread(void* p) {
  auto* a = static_cast<RunArgs*>(p);
  SetEvalStack(a->stackBytes);
  try {
    a->in->Run(a->file);
    a->ok = true;
  } catch (const EvalAbort&) {
    a->ok = false;
  }
  a->in->ReleaseClosures();
  return nullptr;
}

}  // namespace

EvalResult Evaluate(SourceManager& sources, Diagnostics& diags, uint32_t mainFile,
                    const EvalOptions& options) {
  EvalResult result;
  Interpreter in(sources, diags, options, result);
  RunArgs args{&in, mainFile};
  // A thread with a big stack, so deep (non-tail) recursion reaches kMaxCallDepth instead of
  // overflowing the C++ stack.
  pthread_attr_t attr;
  pthread_attr_init(&attr);
  pthread_attr_setstacksize(&attr, kEvalStackBytes);
  pthread_t thread;
  args.stackBytes = kEvalStackBytes;
  if (pthread_create(&thread, &attr, RunThread, &args) == 0) {
    pthread_join(thread, nullptr);
  } else {
    args.stackBytes = 0;  // on the caller's stack, of unknown size: kMaxCallDepth only
    RunThread(&args);
  }
  pthread_attr_destroy(&attr);
  result.ok = args.ok && !diags.HasErrors();
  return result;
}

}  // namespace bspcsg::eval
