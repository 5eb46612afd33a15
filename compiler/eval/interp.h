// eval/interp.h — private: the interpreter's scopes, closures and the Interpreter class shared
// by evaluator.cpp (expressions, statements, scoping) and modules.cpp (builtin modules → DAG).
//
// Scopes: `parent` is the lexical chain (plain variables, functions, modules); `caller` is the
// dynamic link set on function/module bodies and children() blocks, followed (instead of
// parent) by $-variable lookups. A scope is shared (closures capture it).
#pragma once
#include <functional>
#include <map>
#include <memory>
#include <random>
#include <set>
#include <string>
#include <string_view>
#include <tuple>
#include <unordered_map>
#include <utility>
#include <vector>

#include "builtins.h"
#include "csg.h"
#include "evaluator.h"
#include "front/ast.h"
#include "front/parser.h"
#include "ops.h"
#include "value.h"

namespace bspcsg::eval {

using front::Symbol;
struct Scope;
using ScopePtr = std::shared_ptr<Scope>;
struct Library;

// A user-module call in progress: what children() in its body refers to.
struct ModuleFrame {
  const front::StmtList* children = nullptr;
  ScopePtr callSite;  // scope the child statements are evaluated in (lexically)
  size_t childCount = 0;
};

// Last entry of a (name, T) list by name: a linear scan for short lists, a hash index built
// incrementally for long ones (a file scope with thousands of assignments must not make every
// lookup linear).
template <class T>
struct NameIndex {
  static constexpr size_t kMinIndexed = 32;  // below this a reverse scan is faster
  mutable std::unordered_map<Symbol, uint32_t, front::SymbolHash> map;
  mutable size_t built = 0;
  int64_t Last(const std::vector<std::pair<Symbol, T>>& items, Symbol name) const {
    if (items.size() < kMinIndexed) {
      for (size_t i = items.size(); i-- > 0;)
        if (items[i].first == name) return int64_t(i);
      return -1;
    }
    if (built > items.size()) map.clear(), built = 0;
    for (; built < items.size(); ++built) map[items[built].first] = uint32_t(built);
    auto it = map.find(name);
    return it == map.end() ? -1 : int64_t(it->second);
  }
};

// What a scope is charged against kMaxValueBytes: about its size with its shared block.
inline constexpr size_t kScopeChargeBytes = 512;

struct Scope {
  ValueBytesCharge charge{kScopeChargeBytes};  // throws ValueTooLarge past kMaxValueBytes
  ScopePtr parent;
  Scope* caller = nullptr;
  std::vector<std::pair<Symbol, Value>> vars;
  std::vector<std::pair<Symbol, const front::FunctionDefStmt*>> functions;
  std::vector<std::pair<Symbol, const front::ModuleDefStmt*>> modules;
  std::vector<Library*> libraries;  // file scopes: the used files, in order
  const ModuleFrame* frame = nullptr;
  NameIndex<Value> varIndex;
  NameIndex<const front::FunctionDefStmt*> functionIndex;
  NameIndex<const front::ModuleDefStmt*> moduleIndex;

  const Value* FindVar(Symbol name) const {
    int64_t i = varIndex.Last(vars, name);
    return i < 0 ? nullptr : &vars[size_t(i)].second;
  }
  const front::FunctionDefStmt* FindFunctionHere(Symbol name) const {
    int64_t i = functionIndex.Last(functions, name);
    return i < 0 ? nullptr : functions[size_t(i)].second;
  }
  const front::ModuleDefStmt* FindModuleHere(Symbol name) const {
    int64_t i = moduleIndex.Last(modules, name);
    return i < 0 ? nullptr : modules[size_t(i)].second;
  }
  void Set(Symbol name, Value v) {
    int64_t i = varIndex.Last(vars, name);
    if (i >= 0) {
      vars[size_t(i)].second = std::move(v);
      return;
    }
    vars.emplace_back(name, std::move(v));
  }
  Scope* Dynamic() const { return caller ? caller : parent.get(); }
};

struct Library {
  const front::ParsedFile* file = nullptr;
  ScopePtr scope;
};

struct Closure {
  const front::FunctionLitExpr* lit = nullptr;
  ScopePtr scope;
};

// An argument after evaluation.
struct ArgValue {
  Symbol name;  // empty: positional
  Value value;
  front::SourceLoc loc;
};
using ArgValues = std::vector<ArgValue>;

// How the arguments of one call site bind to one callee's parameters (OpenSCAD 2021.01's
// resolution, Interpreter::MakeArgPlan): which arguments are evaluated, in which order, under
// which name, and the warnings every such call gives. Built once per (call site, callee).
struct ArgPlan {
  struct Bind {
    Symbol name;
    uint32_t arg;  // index into the call's arguments
  };
  std::vector<Bind> binds;  // in evaluation order
  std::vector<std::pair<front::SourceLoc, std::string>> warnings;
};

// A builtin module's parameters as OpenSCAD 2021.01 declares them: `names` are the positional
// ones (the first `positional`) and then the named-only ones.
struct BuiltinSignature {
  std::vector<Symbol> names;
  size_t positional = 0;
};

// Statement order of one scope: OpenSCAD runs every assignment first (the last expression of a
// name at its first position), then the instantiations.
struct BodyPlan {
  struct Assign {
    Symbol name;
    const front::Expr* value;
    front::SourceLoc loc;
  };
  std::vector<Assign> assigns;
  std::vector<const front::FunctionDefStmt*> functions;
  std::vector<const front::ModuleDefStmt*> modules;
  std::vector<const front::Stmt*> instantiations;
};

struct EvalAbort {};  // thrown after an error has been reported: evaluation stops
// Depth below which a pending recursion-limit abort is thrown (see StartUnwinding).
inline constexpr int kUnwindThrowDepth = 32;

// Whether `name` is a module BuiltinModule implements (modules.cpp keeps the one list). A call
// of any other name that no user module defines is unknown: OpenSCAD 2021.01 warns and evaluates
// neither its arguments nor its children.
bool IsBuiltinModule(std::string_view name);
// The parameters of builtin module `name`; nullptr for the ones that never read their
// arguments (group, union, difference, intersection: the arguments are neither evaluated nor
// checked).
const BuiltinSignature* FindBuiltinSignature(std::string_view name);

class Interpreter : public BuiltinHost {
 public:
  Interpreter(front::SourceManager& sources, front::Diagnostics& diags, const EvalOptions& opts,
              EvalResult& result);
  void Run(uint32_t mainFile);
  void ReleaseClosures();

  // BuiltinHost
  void Warn(const std::string& message) override { Warning(loc_, message); }
  const std::string* ParentModuleName(size_t n) const override;
  size_t ModuleDepth() const override { return moduleStack_.size(); }
  std::mt19937& Random() override { return rng_; }
  bool Steps(uint64_t n) override {
    Step(loc_, n);
    return !unwinding_;
  }

  void Warning(front::SourceLoc loc, const std::string& message);
  void StartUnwinding(front::SourceLoc loc, const std::string& message);
  void CheckUnwind() const;
  // Evaluation steps (a user function call or a loop iteration 1, a user module call
  // kModuleCallSteps): past kMaxEvalSteps, an error (thrown here when the stack is shallow,
  // else by unwinding).
  void Step(front::SourceLoc loc, uint64_t steps = 1) {
    if ((steps_ += steps) > kMaxEvalSteps && !unwinding_) TooManySteps(loc);
  }
  void TooManySteps(front::SourceLoc loc);
  [[noreturn]] void Fail(front::SourceLoc loc, const std::string& message);

  // --- used by modules.cpp ---
  Value LookupDynamic(const Scope& scope, Symbol name) const;
  Fragments FragmentsAt(const Scope& scope);
  Dag& dag() { return result_.dag; }
  front::SourceManager& sources() { return sources_; }
  void NoteFileRead(const std::string& path);
  // Builtin geometry module `name`; nullptr result with *known=false if there is none.
  // `children` evaluates the call's children; it runs once, after the module's own parameters
  // are read (their warnings come first, as OpenSCAD 2021.01 instantiates children last).
  const Node* BuiltinModule(
      const front::ModuleCallStmt& call, const ArgValues& args, Scope& scope,
      const std::function<std::vector<const Node*>(std::vector<front::SourceLoc>*)>& children,
      bool* known);

 private:
  friend struct ModuleCalls;
  // Expressions
  Value Eval(const front::Expr& e, const ScopePtr& scope);  // EvalKind + value-size errors
  Value EvalKind(const front::Expr& e, const ScopePtr& scope);
  Value EvalIdent(const front::IdentExpr& e, const Scope& scope, bool silent);
  Value EvalCall(const front::CallExpr& e, const ScopePtr& scope);
  Value EvalRange(const front::RangeExpr& e, const ScopePtr& scope);
  Value EvalVector(const front::VectorExpr& e, const ScopePtr& scope);
  void EvalElement(const front::Expr& e, const ScopePtr& scope, ValueList& out);
  Value EvalBinary(const front::BinaryExpr& e, const ScopePtr& scope);
  ScopePtr BindLet(const std::vector<front::Argument>& bindings, const ScopePtr& scope);
  void DoEcho(const std::vector<front::Argument>& args, const ScopePtr& scope,
              front::SourceLoc loc);
  void DoAssert(const std::vector<front::Argument>& args, const ScopePtr& scope,
                front::SourceLoc loc);
  ArgValues EvalArgs(const std::vector<front::Argument>& args, const ScopePtr& scope);
  // OpenSCAD 2021.01's argument resolution of `args` against `known` (the first `positional`
  // of them take positional arguments); see evaluator.cpp.
  ArgPlan MakeArgPlan(const std::vector<front::Argument>& args, const std::vector<Symbol>& known,
                      size_t positional, front::SourceLoc loc) const;
  const ArgPlan& PlanArgs(const std::vector<front::Argument>& args,
                          const std::vector<front::Parameter>& params, front::SourceLoc loc);
  // A builtin module's arguments, resolved and evaluated: every one named by its parameter.
  ArgValues EvalBuiltinArgs(const std::vector<front::Argument>& args, const BuiltinSignature& sig,
                            const ScopePtr& scope, front::SourceLoc loc);
  // Calls user function (def or closure) with the tail-call loop; `args` are evaluated in
  // `argScope` once the callee's defaults are.
  Value CallUser(const front::FunctionDefStmt* def, const Closure* closure, ScopePtr defScope,
                 const std::vector<front::Argument>& args, const ScopePtr& caller,
                 front::SourceLoc loc, Symbol calleeName = Symbol());
  Value CallUserBody(const front::FunctionDefStmt* def, const Closure* closure, ScopePtr defScope,
                     const std::vector<front::Argument>* args, const ScopePtr& caller,
                     front::SourceLoc loc, Symbol calleeName);
  // checkUnknown false: no unknown-name / too-many-arguments warnings (--check-parameters).
  void BindParams(const std::vector<front::Parameter>& params,
                  const std::vector<front::Argument>& args, const ScopePtr& argScope,
                  const ScopePtr& defScope, Scope& body, front::SourceLoc loc,
                  bool checkUnknown = true);
  // A function's tail call of itself (see evaluator.cpp): the site's warnings and the defaults
  // of the parameters it does not bind come once per call site.
  void BindSelfTailParams(const std::vector<front::Parameter>& params,
                          const std::vector<front::Argument>& args, const ScopePtr& argScope,
                          const ScopePtr& defScope, Scope& body, front::SourceLoc loc);
  // The defaults of the parameters given by BindParams, in order; only those selected.
  template <typename Sel, typename Out>
  void EvalDefaults(const std::vector<front::Parameter>& params, const ScopePtr& defScope,
                    Scope* caller, Sel selected, Out out);
  static bool LexicalOnly(const front::Expr& e);
  const front::FunctionDefStmt* FindFunction(const Scope& scope, Symbol name, ScopePtr* where);
  const front::ModuleDefStmt* FindModule(const Scope& scope, Symbol name, ScopePtr* where);
  // Iteration of for(): calls f(value) for each value; false = stopped (range too long).
  template <typename F>
  void Iterate(const Value& v, uint32_t maxRange, front::SourceLoc loc, F f);

  // Statements
  const BodyPlan& Plan(const front::StmtList& body);
  void OverwriteWarning(front::SourceLoc first, front::SourceLoc later, Symbol name);
  void PrebuildPlans(const front::StmtList& body);
  // Instantiates a block's statements into `out`; `locs` (if given) gets, for each node, where
  // that instance was written (a node shared by identical instances keeps only the first's).
  void ExecBody(const front::StmtList& body, const ScopePtr& scope, std::vector<const Node*>& out,
                const BodyPlan* plan = nullptr, std::vector<front::SourceLoc>* locs = nullptr);
  void Hoist(const BodyPlan& plan, Scope& scope);
  void Instantiate(const front::Stmt& s, const ScopePtr& scope, std::vector<const Node*>& out,
                   std::vector<front::SourceLoc>* locs = nullptr);
  void InstantiateStmt(const front::Stmt& s, const ScopePtr& scope, std::vector<const Node*>& out,
                   std::vector<front::SourceLoc>* locs = nullptr);
  const Node* ModuleCall(const front::ModuleCallStmt& call, const ScopePtr& scope);
  const Node* UserModule(const front::ModuleDefStmt& def, const ScopePtr& defScope,
                         const front::ModuleCallStmt& call, const ScopePtr& scope);
  const Node* ControlModule(const front::ModuleCallStmt& call, const ScopePtr& scope, bool* known);
  std::vector<const Node*> Children(const front::StmtList& children, const ScopePtr& scope,
                                    std::vector<front::SourceLoc>* locs = nullptr);
  const Node* Group(std::vector<const Node*> nodes, front::SourceLoc loc = {},
                    std::vector<front::SourceLoc> childLocs = {});
  Library* GetLibrary(uint32_t fileId);
  void AddUses(const std::vector<front::UseDecl>& uses, Scope& scope);

  front::SourceManager& sources_;
  front::Diagnostics& diags_;
  const EvalOptions& opts_;
  EvalResult& result_;
  front::ParseCache cache_;
  ScopePtr root_;  // builtin variables ($fn, PI, ...)
  front::SourceLoc loc_;
  uint32_t mainFile_ = front::kNoFile;
  int depth_ = 0;
  uint64_t steps_ = 0;  // Step() calls so far
  bool unwinding_ = false;
  std::vector<std::weak_ptr<Closure>> closures_;  // every function literal value made
  size_t closureSweepAt_ = 1024;  // the recursion limit was hit: return undef up to the throw depth
  std::vector<std::string> moduleStack_;
  std::mt19937 rng_{kDefaultRandomSeed};
  std::unordered_map<const front::StmtList*, BodyPlan> plans_;
  struct PtrPairHash {
    size_t operator()(const std::pair<const void*, const void*>& p) const {
      return std::hash<const void*>()(p.first) * 31 + std::hash<const void*>()(p.second);
    }
  };
  // By (call site's argument list, callee's parameter list or builtin signature).
  std::unordered_map<std::pair<const void*, const void*>, ArgPlan, PtrPairHash> argPlans_;
  // Self tail call sites (argument list, parameter list): the defaults bound there.
  std::unordered_map<std::pair<const void*, const void*>, std::vector<std::pair<Symbol, Value>>,
                     PtrPairHash>
      tailDefaults_;
  std::map<uint32_t, std::unique_ptr<Library>> libraries_;
  std::vector<front::ExprPtr> defineExprs_;
  const Node* rootModifierNode_ = nullptr;
  // DEPRECATED warnings already printed, by message, file and line: OpenSCAD 2021.01 prints each
  // once per source line, however often that line runs (a library's assign() in a loop).
  std::set<std::tuple<std::string, uint32_t, uint32_t>> deprecationsShown_;
  std::ostream* echo_;
  // Interned names used on hot paths.
  Symbol sChildren_, sFn_, sFa_, sFs_, sIsUndef_, sParentModules_;
};

}  // namespace bspcsg::eval
