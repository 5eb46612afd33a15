// front/parser.cpp — the hand-written recursive-descent parser. Each parse function starts with
// the rule of grammar/bspcsg.ebnf it implements. Errors: one report per syntax error, then panic
// mode (further reports suppressed) until the statement loop resynchronises at ';' or '}'.
#include "front/parser.h"

#include <algorithm>

#include "front/lexer.h"

namespace bspcsg::front {
namespace {

std::string LocText(SourceLoc loc) {
  return std::to_string(loc.line) + ":" + std::to_string(loc.col);
}

class Parser {
 public:
  Parser(SourceManager& sources, uint32_t fileId, Diagnostics& diags,
         const ParseOptions& options = {})
      : sources_(sources), diags_(diags), lex_(sources, fileId, diags, options.start),
        fileId_(fileId) {
    lex_.SetMissingIncludeIsError(options.missingIncludeIsError);
    Fill(0);
    SkipErrorTokens();
  }

  ParsedFile ParseFile();
  ExprPtr ParseWholeExpression();
  int ErrorCount() const { return errors_ + lex_.ErrorCount(); }

 private:
  // ---- tokens ---------------------------------------------------------------------------------
  const Token& Cur() const { return buf_[head_]; }
  Tok Kind() const { return buf_[head_].kind; }
  Tok PeekKind(size_t ahead) {
    Fill(ahead);
    return buf_[head_ + ahead].kind;
  }
  void Fill(size_t ahead) {
    while (buf_.size() - head_ <= ahead) {
      if (!buf_.empty() && buf_.back().kind == Tok::kEof) {
        buf_.push_back(buf_.back());
      } else {
        buf_.push_back(lex_.Next());
      }
    }
  }
  void Advance() {
    prevEnd_ = Cur().end;
    prevKind_ = Kind();
    if (Kind() != Tok::kEof) ++head_;
    ++consumed_;
    // Keep the lookahead buffer small: drop consumed tokens once they dominate it.
    if (head_ >= 256 && head_ * 2 >= buf_.size()) {
      buf_.erase(buf_.begin(), buf_.begin() + static_cast<std::ptrdiff_t>(head_));
      head_ = 0;
    }
    Fill(0);
    SkipErrorTokens();
  }
  // Lexical errors were already reported by the lexer: just enter panic mode.
  void SkipErrorTokens() {
    while (Kind() == Tok::kError) {
      panic_ = true;
      ++head_;
      Fill(0);
      if (ErrorCount() >= kMaxSyntaxErrors) {
        Abort(Cur().loc, TooManyErrorsMessage());
        return;
      }
    }
  }
  static std::string TooManyErrorsMessage() {
    return "too many errors, giving up (limit kMaxSyntaxErrors = " +
           std::to_string(kMaxSyntaxErrors) + ")";
  }
  bool Match(Tok t) {
    if (Kind() != t) return false;
    Advance();
    return true;
  }
  static bool CanStartInstantiation(Tok t) {
    switch (t) {
      case Tok::kIdent:
      case Tok::kFor:
      case Tok::kLet:
      case Tok::kAssert:
      case Tok::kEcho:
      case Tok::kEach:
      case Tok::kIf:
      case Tok::kBang:
      case Tok::kHash:
      case Tok::kPercent:
      case Tok::kStar:
        return true;
      default:
        return false;
    }
  }
  static bool CanStartExpr(Tok t) {
    switch (t) {
      case Tok::kNumber:
      case Tok::kString:
      case Tok::kIdent:
      case Tok::kTrue:
      case Tok::kFalse:
      case Tok::kUndef:
      case Tok::kLParen:
      case Tok::kLBracket:
      case Tok::kPlus:
      case Tok::kMinus:
      case Tok::kBang:
      case Tok::kTilde:
      case Tok::kFunction:
      case Tok::kLet:
      case Tok::kAssert:
      case Tok::kEcho:
        return true;
      default:
        return false;
    }
  }

  // ---- diagnostics ----------------------------------------------------------------------------
  std::string Describe(const Token& t) const {
    if (t.kind == Tok::kEof) return "end of file";
    std::string_view s = lex_.Spelling(t);
    constexpr size_t kMaxShown = 24;  // keep messages one line long
    std::string shown(s.substr(0, std::min(s.size(), kMaxShown)));
    shown.erase(std::find(shown.begin(), shown.end(), '\n'), shown.end());
    if (shown.size() < s.size()) shown += "...";
    return "'" + shown + "'";
  }
  void Report(SourceLoc loc, std::string message) {
    if (aborted_) return;
    ++errors_;
    diags_.Error(loc, std::move(message));
    if (ErrorCount() >= kMaxSyntaxErrors) Abort(loc, TooManyErrorsMessage());
  }
  // A syntax error: reported unless already panicking; enters panic mode.
  void ErrorAt(SourceLoc loc, std::string message) {
    if (panic_ || aborted_) return;
    panic_ = true;
    Report(loc, std::move(message));
  }
  // An error after which parsing goes on normally (the construct was understood).
  void SoftError(SourceLoc loc, std::string message) {
    if (panic_ || aborted_) return;
    Report(loc, std::move(message));
  }
  [[gnu::noinline, gnu::cold]] void SoftError(SourceLoc loc, const char* message) {
    SoftError(loc, std::string(message));
  }
  [[gnu::noinline, gnu::cold]] void NestingTooDeep(SourceLoc loc) {
    Abort(loc, "nesting too deep (limit kMaxNesting = " + std::to_string(kMaxNesting) + ")");
  }
  // Stops parsing this file: everything after reads as end of file.
  void Abort(SourceLoc loc, std::string message) {
    if (aborted_) return;
    ++errors_;
    diags_.Error(loc, std::move(message));
    aborted_ = true;
    Token eof;
    eof.kind = Tok::kEof;
    eof.loc = Cur().loc;
    eof.end = Cur().loc;
    buf_.assign(1, eof);
    head_ = 0;
  }
  // "expected X" points at the offending token, like OpenSCAD's parser (whose line numbers
  // users and tests compare with), even when the missing token belongs at the end of the line
  // before.
  // Error paths are kept out of line (and cold) so that the recursive parse functions keep
  // small stack frames: the depth limit is reached with far less stack (sanitizer builds too).
  [[gnu::noinline, gnu::cold]] void ErrorExpected(const char* what, const char* suffix = "") {
    ErrorAt(Cur().loc, std::string("expected ") + what + " before " + Describe(Cur()) + suffix);
  }
  [[gnu::noinline, gnu::cold]] void ErrorUnclosed(Tok close, Tok open, SourceLoc openLoc) {
    std::string suffix =
        std::string(" (to close ") + TokName(open) + " at " + LocText(openLoc) + ")";
    ErrorExpected(TokName(close), suffix.c_str());
  }
  [[gnu::noinline, gnu::cold]] void ErrorUnsupportedOperator(SourceLoc loc, Tok op) {
    SoftError(loc, std::string("operator ") + TokName(op) +
                       " is not supported (OpenSCAD 2021.01 has no bitwise operators)");
  }
  [[gnu::noinline, gnu::cold]] void ErrorPrefixOperand(SourceLoc loc, Tok t) {
    SoftError(
        loc, std::string(TokName(t)) + " expression used as an operand must be put in parentheses");
  }
  [[gnu::noinline, gnu::cold]] void ErrorUnexpected() {
    if (Kind() == Tok::kEof) {
      ErrorAt(Cur().loc, "unexpected end of file");
    } else {
      ErrorAt(Cur().loc, "unexpected token " + Describe(Cur()));
    }
  }
  [[gnu::noinline, gnu::cold]] void SoftExpectedSemicolon() {
    SoftError(Cur().loc, "expected ';' before " + Describe(Cur()));
  }
  // True when the current token starts on a later line (or file) than the previous one ended.
  bool OnNewLine() const {
    return prevEnd_.Valid() && (prevEnd_.file != Cur().loc.file || prevEnd_.line < Cur().loc.line);
  }
  bool Expect(Tok t) {
    if (Match(t)) return true;
    ErrorExpected(TokName(t));
    return false;
  }
  bool ExpectClosing(Tok close, Tok open, SourceLoc openLoc) {
    if (Match(close)) return true;
    ErrorUnclosed(close, open, openLoc);
    return false;
  }
  // ';' that ends a statement. When it is missing at the end of a line, the statement is
  // complete anyway: report without panic so the next line parses normally.
  void ExpectSemicolon() {
    if (Match(Tok::kSemicolon)) return;
    if (OnNewLine() && Kind() != Tok::kEof) {
      SoftExpectedSemicolon();
    } else {
      ErrorExpected("';'");
    }
  }
  // Panic-mode recovery: skip to just after a ';' or after a whole '{ ... }' block, or to a '}'
  // that closes an enclosing block, or to a definition keyword.
  void Synchronize() {
    panic_ = false;
    while (Kind() != Tok::kEof) {
      // A statement ends after ';' or after its child block.
      if (prevKind_ == Tok::kSemicolon || prevKind_ == Tok::kRBrace) return;
      switch (Kind()) {
        case Tok::kRBrace:
        case Tok::kModule:
        case Tok::kFunction:
          return;
        case Tok::kLBrace: {
          for (int open = 0; Kind() != Tok::kEof;) {
            if (Kind() == Tok::kLBrace) ++open;
            if (Kind() == Tok::kRBrace && --open == 0) break;
            Advance();
          }
          Advance();       // the matching '}'
          panic_ = false;  // lexical errors inside the skipped block need no recovery
          return;
        }
        default:
          Advance();
      }
    }
    panic_ = false;
  }

  // Nesting guard: one per recursive construct, see kMaxNesting.
  struct Nest {
    Parser& p;
    bool ok;
    Nest(Parser& parser, SourceLoc loc) : p(parser) {
      ok = ++p.depth_ <= kMaxNesting;
      if (!ok) p.NestingTooDeep(loc);
    }
    ~Nest() { --p.depth_; }
  };
  // For left-deep chains (a+b+c..., f()()[0]...): each link counts as one nesting level.
  bool Deepen(SourceLoc loc) {
    if (++depth_ <= kMaxNesting) return true;
    NestingTooDeep(loc);
    return false;
  }

  ExprPtr Undef() { return std::make_unique<UndefExpr>(Cur().loc); }

  // ---- grammar --------------------------------------------------------------------------------
  void ParseStatement(StmtList& out);
  void ParseBlockBody(StmtList& out, SourceLoc openLoc);
  void ParseChild(StmtList& out);
  void ParseChildBlockItem(StmtList& out);
  void ParseInstantiation(StmtList& out, bool statementLevel);
  StmtPtr ParseIfInstantiation();
  StmtPtr ParseAssignment();
  StmtPtr ParseModuleDef();
  StmtPtr ParseFunctionDef();
  void ParseParams(std::vector<Parameter>& out, SourceLoc openLoc);
  void ParseArgs(std::vector<Argument>& out);
  void ParseParenArgs(std::vector<Argument>& out);
  // [[gnu::noinline]] on the helpers keeps each recursive function's frame small (see
  // ErrorExpected): locals of one alternative do not sit in every level's frame.
  ExprPtr ParseExpr();
  [[gnu::noinline]] ExprPtr ParseFunctionLiteral();
  [[gnu::noinline]] ExprPtr ParseLetExpr();
  [[gnu::noinline]] ExprPtr ParseAssertOrEcho();
  [[gnu::noinline]] ExprPtr ParseCallSuffix(ExprPtr callee);
  [[gnu::noinline]] ExprPtr ParseIndexSuffix(ExprPtr object);
  [[gnu::noinline]] ExprPtr ParseMemberSuffix(ExprPtr object);
  [[gnu::noinline]] ExprPtr ParseLiteral();
  [[gnu::noinline]] ExprPtr ParseRangeRest(SourceLoc open, ExprPtr first);
  ExprPtr ParseTernary();
  ExprPtr ParseBinary(int minLevel);
  ExprPtr ParseUnary();
  ExprPtr ParsePower();
  ExprPtr ParsePostfix();
  ExprPtr ParsePrimary();
  ExprPtr ParseVectorOrRange();
  ExprPtr ParseElement();
  ExprPtr ParseComprehension(bool parenAllowed = true);
  bool IsComprehensionStart();

  SourceManager& sources_;
  Diagnostics& diags_;
  Lexer lex_;
  uint32_t fileId_;
  std::vector<Token> buf_;
  size_t head_ = 0;
  uint64_t consumed_ = 0;
  SourceLoc prevEnd_;
  Tok prevKind_ = Tok::kEof;
  bool panic_ = false;
  bool aborted_ = false;
  int errors_ = 0;
  int depth_ = 0;
  std::vector<UseDecl> uses_;
};

// ------------------------------------------------------------------------------------------------
// Files and statements
// ------------------------------------------------------------------------------------------------

// file = { use_decl | statement } ;
// use_decl = "use" path ;
ParsedFile Parser::ParseFile() {
  ParsedFile file;
  file.fileId = fileId_;
  while (Kind() != Tok::kEof) {
    uint64_t before = consumed_;
    if (Kind() == Tok::kUse) {
      UseDecl use;
      use.path = Cur().text;
      use.loc = Cur().loc;
      if (auto id = sources_.Resolve(use.path, use.loc.file)) {
        use.fileId = *id;
      } else {
        diags_.Warning(use.loc, "Can't open library '" + use.path + "'.");  // OpenSCAD's text
      }
      uses_.push_back(std::move(use));
      Advance();
      continue;
    }
    if (Kind() == Tok::kRBrace) {
      ErrorAt(Cur().loc, "unexpected token '}'");
    } else {
      ParseStatement(file.statements);
    }
    if (panic_) Synchronize();
    if (consumed_ == before) Advance();  // always make progress
  }
  file.uses = std::move(uses_);
  file.includes = lex_.Includes();
  file.errorCount = ErrorCount();
  return file;
}

ExprPtr Parser::ParseWholeExpression() {
  ExprPtr e = ParseExpr();
  if (Kind() != Tok::kEof) {
    ErrorAt(Cur().loc, "unexpected token " + Describe(Cur()) + " after the expression");
  }
  if (ErrorCount() > 0) return nullptr;
  return e;
}

// statement = ";" | "{" { statement } "}" | module_def | function_def | assignment
//           | instantiation ;
void Parser::ParseStatement(StmtList& out) {
  switch (Kind()) {
    case Tok::kSemicolon:
      Advance();
      return;
    case Tok::kLBrace: {
      Nest nest(*this, Cur().loc);
      if (!nest.ok) return;
      SourceLoc open = Cur().loc;
      Advance();
      ParseBlockBody(out, open);
      return;
    }
    case Tok::kModule:
      if (StmtPtr s = ParseModuleDef()) out.push_back(std::move(s));
      return;
    case Tok::kFunction:
      if (StmtPtr s = ParseFunctionDef()) out.push_back(std::move(s));
      return;
    case Tok::kUse:
      SoftError(Cur().loc, "'use' is only allowed at file level");
      Advance();
      return;
    case Tok::kIdent:
      if (PeekKind(1) == Tok::kAssign) {
        out.push_back(ParseAssignment());
        return;
      }
      break;
    default:
      break;
  }
  ParseInstantiation(out, /*statementLevel=*/true);
}

// The statements of a "{ ... }" after its '{', up to and including the '}'.
void Parser::ParseBlockBody(StmtList& out, SourceLoc openLoc) {
  while (Kind() != Tok::kRBrace && Kind() != Tok::kEof) {
    uint64_t before = consumed_;
    ParseStatement(out);
    if (panic_) Synchronize();
    if (consumed_ == before && Kind() != Tok::kRBrace) Advance();
  }
  ExpectClosing(Tok::kRBrace, Tok::kLBrace, openLoc);
}

// assignment = ID "=" expr ";" ;
StmtPtr Parser::ParseAssignment() {
  auto a = std::make_unique<AssignmentStmt>(Cur().loc, Cur().sym);
  Advance();  // ID
  Advance();  // =
  a->value = ParseExpr();
  ExpectSemicolon();
  return a;
}

// module_def = "module" ID "(" params ")" statement ;
StmtPtr Parser::ParseModuleDef() {
  SourceLoc loc = Cur().loc;
  Advance();
  if (Kind() != Tok::kIdent) {
    ErrorExpected("module name");
    return nullptr;
  }
  auto m = std::make_unique<ModuleDefStmt>(loc, Cur().sym);
  m->nameLoc = Cur().loc;
  Advance();
  SourceLoc open = Cur().loc;
  if (!Expect(Tok::kLParen)) return m;
  ParseParams(m->params, open);
  Nest nest(*this, loc);
  if (!nest.ok) return m;
  ParseStatement(m->body);
  return m;
}

// function_def = "function" ID "(" params ")" "=" expr ";" ;
StmtPtr Parser::ParseFunctionDef() {
  SourceLoc loc = Cur().loc;
  Advance();
  if (Kind() != Tok::kIdent) {
    ErrorExpected("function name");
    return nullptr;
  }
  auto f = std::make_unique<FunctionDefStmt>(loc, Cur().sym);
  f->nameLoc = Cur().loc;
  Advance();
  SourceLoc open = Cur().loc;
  if (!Expect(Tok::kLParen)) return f;
  ParseParams(f->params, open);
  if (!Expect(Tok::kAssign)) {
    f->body = Undef();
    return f;
  }
  f->body = ParseExpr();
  ExpectSemicolon();
  return f;
}

// child = ";" | "{" { child_item } "}" | instantiation ;
void Parser::ParseChild(StmtList& out) {
  switch (Kind()) {
    case Tok::kSemicolon:
      Advance();
      return;
    case Tok::kLBrace: {
      Nest nest(*this, Cur().loc);
      if (!nest.ok) return;
      SourceLoc open = Cur().loc;
      Advance();
      while (Kind() != Tok::kRBrace && Kind() != Tok::kEof) {
        uint64_t before = consumed_;
        ParseChildBlockItem(out);
        if (panic_) Synchronize();
        if (consumed_ == before && Kind() != Tok::kRBrace) Advance();
      }
      ExpectClosing(Tok::kRBrace, Tok::kLBrace, open);
      return;
    }
    case Tok::kIdent:
      if (PeekKind(1) == Tok::kAssign) {
        SoftError(Cur().loc, "an assignment cannot be a single child statement (put it in { })");
        ParseAssignment();  // parsed for recovery, dropped
        return;
      }
      break;
    case Tok::kModule:
    case Tok::kFunction:
      ParseChildBlockItem(out);
      return;
    default:
      break;
  }
  if (!CanStartInstantiation(Kind())) {
    ErrorExpected("';'");  // `cube() }`: the child is missing, most likely its ';'
    return;
  }
  ParseInstantiation(out, /*statementLevel=*/false);
}

// child_item = child | assignment ;   (definitions are not allowed in a child block)
void Parser::ParseChildBlockItem(StmtList& out) {
  switch (Kind()) {
    case Tok::kIdent:
      if (PeekKind(1) == Tok::kAssign) {
        out.push_back(ParseAssignment());
        return;
      }
      break;
    case Tok::kModule:
      SoftError(Cur().loc, "module definitions are not allowed inside a module instantiation");
      ParseModuleDef();  // parsed for recovery, dropped
      return;
    case Tok::kFunction:
      SoftError(Cur().loc, "function definitions are not allowed inside a module instantiation");
      ParseFunctionDef();
      return;
    case Tok::kUse:
      SoftError(Cur().loc, "'use' is only allowed at file level");
      Advance();
      return;
    default:
      break;
  }
  ParseChild(out);
}

// instantiation = { modifier } ( if_instantiation | call_name "(" args ")" child ) ;
// modifier = "!" | "#" | "%" | "*" ;
// call_name = ID | "for" | "let" | "assert" | "echo" | "each" ;
void Parser::ParseInstantiation(StmtList& out, bool statementLevel) {
  Nest nest(*this, Cur().loc);
  if (!nest.ok) return;
  uint8_t mods = kModNone;
  SourceLoc modLoc;
  for (;;) {
    uint8_t bit = Kind() == Tok::kBang      ? kModRoot
                  : Kind() == Tok::kHash    ? kModHighlight
                  : Kind() == Tok::kPercent ? kModBackground
                  : Kind() == Tok::kStar    ? kModDisable
                                            : 0;
    if (bit == 0) break;
    if (mods == kModNone) modLoc = Cur().loc;
    mods |= bit;
    Advance();
  }
  StmtPtr stmt;
  switch (Kind()) {
    case Tok::kIf:
      stmt = ParseIfInstantiation();
      break;
    case Tok::kIdent:
    case Tok::kFor:
    case Tok::kLet:
    case Tok::kAssert:
    case Tok::kEcho:
    case Tok::kEach: {
      bool plainName = Kind() == Tok::kIdent;
      Symbol name = plainName ? Cur().sym : Symbol::Intern(lex_.Spelling(Cur()));
      auto call = std::make_unique<ModuleCallStmt>(Cur().loc, name);
      Advance();
      if (Kind() != Tok::kLParen) {
        // A plain name at statement level may also have been meant as an assignment.
        ErrorExpected(statementLevel && plainName && mods == kModNone ? "'=' or '('" : "'('");
        return;
      }
      ParseParenArgs(call->args);
      ParseChild(call->children);
      stmt = std::move(call);
      break;
    }
    default:
      if (mods != kModNone) {
        ErrorExpected("a module instantiation after the modifier");
      } else {
        ErrorUnexpected();
      }
      return;
  }
  if (mods & kModDisable) return;  // `*`: parsed, then dropped
  if (stmt->kind == StmtKind::kIf) {
    stmt->As<IfStmt>().modifiers = mods;
    stmt->As<IfStmt>().modifierLoc = modLoc;
  } else {
    stmt->As<ModuleCallStmt>().modifiers = mods;
    stmt->As<ModuleCallStmt>().modifierLoc = modLoc;
  }
  out.push_back(std::move(stmt));
}

// if_instantiation = "if" "(" expr ")" child [ "else" child ] ;
StmtPtr Parser::ParseIfInstantiation() {
  auto s = std::make_unique<IfStmt>(Cur().loc);
  Advance();
  SourceLoc open = Cur().loc;
  if (Expect(Tok::kLParen)) {
    s->cond = ParseExpr();
    ExpectClosing(Tok::kRParen, Tok::kLParen, open);
  } else {
    s->cond = Undef();
  }
  ParseChild(s->thenBody);
  if (Kind() == Tok::kElse) {
    s->hasElse = true;
    s->elseLoc = Cur().loc;
    Advance();
    ParseChild(s->elseBody);
  }
  return s;
}

// params = [ param { "," { "," } param } ] { "," } ;
// param = ID [ "=" expr ] ;
// (called after the '('; consumes the ')')
void Parser::ParseParams(std::vector<Parameter>& out, SourceLoc openLoc) {
  while (Kind() == Tok::kIdent) {
    Parameter p;
    p.name = Cur().sym;
    p.loc = Cur().loc;
    Advance();
    if (Match(Tok::kAssign)) p.defaultValue = ParseExpr();
    out.push_back(std::move(p));
    if (Kind() != Tok::kComma) break;
    while (Match(Tok::kComma)) {
    }
  }
  ExpectClosing(Tok::kRParen, Tok::kLParen, openLoc);
}

// args = [ arg { "," { "," } arg } ] ;
// arg = [ ID "=" ] expr ;
void Parser::ParseArgs(std::vector<Argument>& out) {
  while (CanStartExpr(Kind())) {
    Argument a;
    a.loc = Cur().loc;
    if (Kind() == Tok::kIdent && PeekKind(1) == Tok::kAssign) {
      a.name = Cur().sym;
      Advance();
      Advance();
    }
    a.value = ParseExpr();
    out.push_back(std::move(a));
    if (Kind() != Tok::kComma) break;
    while (Match(Tok::kComma)) {
    }
    if (Kind() == Tok::kRParen || Kind() == Tok::kSemicolon) {
      // OpenSCAD 2021.01 allows repeated commas between arguments but not a trailing one.
      SoftError(Cur().loc, "trailing ',' in an argument list");
    }
  }
}

// "(" args ")"
void Parser::ParseParenArgs(std::vector<Argument>& out) {
  SourceLoc open = Cur().loc;
  if (!Expect(Tok::kLParen)) return;
  ParseArgs(out);
  ExpectClosing(Tok::kRParen, Tok::kLParen, open);
}

// ------------------------------------------------------------------------------------------------
// Expressions
// ------------------------------------------------------------------------------------------------

// expr = "function" "(" params ")" expr
//      | "let" "(" args ")" expr
//      | ( "assert" | "echo" ) "(" args ")" [ expr ]
//      | ternary ;
ExprPtr Parser::ParseExpr() {
  Nest nest(*this, Cur().loc);
  if (!nest.ok) return Undef();
  switch (Kind()) {
    case Tok::kFunction:
      return ParseFunctionLiteral();
    case Tok::kLet:
      return ParseLetExpr();
    case Tok::kAssert:
    case Tok::kEcho:
      return ParseAssertOrEcho();
    default:
      return ParseTernary();
  }
}

// "function" "(" params ")" expr
ExprPtr Parser::ParseFunctionLiteral() {
  auto f = std::make_unique<FunctionLitExpr>(Cur().loc);
  Advance();
  SourceLoc open = Cur().loc;
  if (Expect(Tok::kLParen)) ParseParams(f->params, open);
  f->body = ParseExpr();
  return f;
}

// "let" "(" args ")" expr
ExprPtr Parser::ParseLetExpr() {
  auto l = std::make_unique<LetExpr>(Cur().loc);
  Advance();
  ParseParenArgs(l->bindings);
  l->body = ParseExpr();
  return l;
}

// ( "assert" | "echo" ) "(" args ")" [ expr ]
ExprPtr Parser::ParseAssertOrEcho() {
  SourceLoc loc = Cur().loc;
  bool isAssert = Kind() == Tok::kAssert;
  Advance();
  std::vector<Argument> args;
  ParseParenArgs(args);
  ExprPtr body = CanStartExpr(Kind()) ? ParseExpr() : nullptr;
  if (isAssert) {
    auto a = std::make_unique<AssertExpr>(loc);
    a->args = std::move(args);
    a->body = std::move(body);
    return a;
  }
  auto e = std::make_unique<EchoExpr>(loc);
  e->args = std::move(args);
  e->body = std::move(body);
  return e;
}

// ternary = or_expr [ "?" expr ":" expr ] ;
ExprPtr Parser::ParseTernary() {
  ExprPtr cond = ParseBinary(1);
  if (Kind() != Tok::kQuestion) return cond;
  auto t = std::make_unique<TernaryExpr>(Cur().loc);
  Advance();
  t->cond = std::move(cond);
  t->then = ParseExpr();
  if (Expect(Tok::kColon)) {
    t->otherwise = ParseExpr();
  } else {
    t->otherwise = Undef();
  }
  return t;
}

namespace {
// Binary precedence levels, lowest first (0 = not a binary operator).
int BinaryLevel(Tok t, BinaryOp* op) {
  switch (t) {
    case Tok::kOrOr:
      *op = BinaryOp::kOr;
      return 1;
    case Tok::kAndAnd:
      *op = BinaryOp::kAnd;
      return 2;
    case Tok::kEqEq:
      *op = BinaryOp::kEq;
      return 3;
    case Tok::kNe:
      *op = BinaryOp::kNe;
      return 3;
    case Tok::kLt:
      *op = BinaryOp::kLt;
      return 4;
    case Tok::kLe:
      *op = BinaryOp::kLe;
      return 4;
    case Tok::kGt:
      *op = BinaryOp::kGt;
      return 4;
    case Tok::kGe:
      *op = BinaryOp::kGe;
      return 4;
    case Tok::kPipe:
      *op = BinaryOp::kBitOr;
      return 5;
    case Tok::kAmp:
      *op = BinaryOp::kBitAnd;
      return 6;
    case Tok::kShl:
      *op = BinaryOp::kShl;
      return 7;
    case Tok::kShr:
      *op = BinaryOp::kShr;
      return 7;
    case Tok::kPlus:
      *op = BinaryOp::kAdd;
      return 8;
    case Tok::kMinus:
      *op = BinaryOp::kSub;
      return 8;
    case Tok::kStar:
      *op = BinaryOp::kMul;
      return 9;
    case Tok::kSlash:
      *op = BinaryOp::kDiv;
      return 9;
    case Tok::kPercent:
      *op = BinaryOp::kMod;
      return 9;
    default:
      return 0;
  }
}
}  // namespace

// Precedence climbing over the left-associative binary levels:
// or_expr    = and_expr { "||" and_expr } ;
// and_expr   = eq_expr { "&&" eq_expr } ;
// eq_expr    = cmp_expr { ( "==" | "!=" ) cmp_expr } ;
// cmp_expr   = add_expr { ( "<" | "<=" | ">" | ">=" ) add_expr } ;
// add_expr   = mul_expr { ( "+" | "-" ) mul_expr } ;
// mul_expr   = unary { ( "*" | "/" | "%" ) unary } ;
ExprPtr Parser::ParseBinary(int minLevel) {
  ExprPtr lhs = ParseUnary();
  int savedDepth = depth_;
  for (;;) {
    BinaryOp op;
    int level = BinaryLevel(Kind(), &op);
    if (level == 0 || level < minLevel) break;
    SourceLoc loc = Cur().loc;
    // | & << >> exist only in newer OpenSCAD: reported, then parsed as if valid.
    if (level >= 5 && level <= 7) ErrorUnsupportedOperator(loc, Kind());
    Advance();
    if (!Deepen(loc)) break;
    ExprPtr rhs = ParseBinary(level + 1);
    lhs = std::make_unique<BinaryExpr>(loc, op, std::move(lhs), std::move(rhs));
  }
  depth_ = savedDepth;
  return lhs;
}

// unary = ( "+" | "-" | "!" ) unary | power ;
ExprPtr Parser::ParseUnary() {
  UnaryOp op;
  SourceLoc loc = Cur().loc;
  switch (Kind()) {
    case Tok::kMinus:
      op = UnaryOp::kNeg;
      break;
    case Tok::kPlus:
      op = UnaryOp::kPlus;
      break;
    case Tok::kBang:
      op = UnaryOp::kNot;
      break;
    case Tok::kTilde:
      op = UnaryOp::kBitNot;
      ErrorUnsupportedOperator(loc, Tok::kTilde);
      break;
    default:
      return ParsePower();
  }
  Nest nest(*this, loc);
  if (!nest.ok) return Undef();
  Advance();
  return std::make_unique<UnaryExpr>(loc, op, ParseUnary());
}

// power = postfix [ "^" unary ] ;   (right-associative: 2^3^2 = 2^(3^2); -2^2 = -(2^2))
ExprPtr Parser::ParsePower() {
  ExprPtr base = ParsePostfix();
  if (Kind() != Tok::kCaret) return base;
  SourceLoc loc = Cur().loc;
  Nest nest(*this, loc);
  if (!nest.ok) return base;
  Advance();
  return std::make_unique<BinaryExpr>(loc, BinaryOp::kPow, std::move(base), ParseUnary());
}

// postfix = primary { "(" args ")" | "[" expr "]" | "." ID } ;
ExprPtr Parser::ParsePostfix() {
  ExprPtr e = ParsePrimary();
  int savedDepth = depth_;
  for (;;) {
    Tok t = Kind();
    if (t != Tok::kLParen && t != Tok::kLBracket && t != Tok::kDot) break;
    if (!Deepen(Cur().loc)) break;
    e = t == Tok::kLParen     ? ParseCallSuffix(std::move(e))
        : t == Tok::kLBracket ? ParseIndexSuffix(std::move(e))
                              : ParseMemberSuffix(std::move(e));
  }
  depth_ = savedDepth;
  return e;
}

// "(" args ")" after a postfix operand
ExprPtr Parser::ParseCallSuffix(ExprPtr callee) {
  auto call = std::make_unique<CallExpr>(Cur().loc);
  call->callee = std::move(callee);
  ParseParenArgs(call->args);
  return call;
}

// "[" expr "]" after a postfix operand
ExprPtr Parser::ParseIndexSuffix(ExprPtr object) {
  SourceLoc loc = Cur().loc;
  auto index = std::make_unique<IndexExpr>(loc);
  Advance();
  index->object = std::move(object);
  index->index = ParseExpr();
  ExpectClosing(Tok::kRBracket, Tok::kLBracket, loc);
  return index;
}

// "." ID after a postfix operand
ExprPtr Parser::ParseMemberSuffix(ExprPtr object) {
  auto member = std::make_unique<MemberExpr>(Cur().loc);
  Advance();
  member->object = std::move(object);
  if (Kind() == Tok::kIdent) {
    member->member = Cur().sym;
    Advance();
  } else {
    ErrorExpected("member name");
  }
  return member;
}

// primary = "true" | "false" | "undef" | NUMBER | STRING | ID | "(" expr ")"
//         | vector | range ;
ExprPtr Parser::ParsePrimary() {
  SourceLoc loc = Cur().loc;
  switch (Kind()) {
    case Tok::kNumber:
    case Tok::kString:
    case Tok::kIdent:
    case Tok::kTrue:
    case Tok::kFalse:
    case Tok::kUndef:
      return ParseLiteral();
    case Tok::kLParen: {  // (nesting is counted by ParseExpr)
      Advance();
      ExprPtr e = ParseExpr();
      ExpectClosing(Tok::kRParen, Tok::kLParen, loc);
      return e;
    }
    case Tok::kLBracket:
      return ParseVectorOrRange();
    case Tok::kFunction:
    case Tok::kLet:
    case Tok::kAssert:
    case Tok::kEcho:
      // OpenSCAD only accepts these prefix forms as a whole expression, not as an operand.
      ErrorPrefixOperand(loc, Kind());
      return ParseExpr();
    default:
      ErrorExpected("expression");
      return Undef();
  }
}

// "true" | "false" | "undef" | NUMBER | STRING | ID
ExprPtr Parser::ParseLiteral() {
  SourceLoc loc = Cur().loc;
  ExprPtr e;
  switch (Kind()) {
    case Tok::kNumber:
      e = std::make_unique<NumberExpr>(loc, Cur().number);
      break;
    case Tok::kString:
      e = std::make_unique<StringExpr>(loc, std::move(buf_[head_].text));
      break;
    case Tok::kIdent:
      e = std::make_unique<IdentExpr>(loc, Cur().sym);
      break;
    case Tok::kTrue:
      e = std::make_unique<BoolExpr>(loc, true);
      break;
    case Tok::kFalse:
      e = std::make_unique<BoolExpr>(loc, false);
      break;
    default:
      e = std::make_unique<UndefExpr>(loc);
      break;
  }
  Advance();
  return e;
}

// vector = "[" { "," } "]"
//        | "[" first_element { "," { "," } element } { "," } "]" ;
// first_element = comprehension | expr ;
// range  = "[" expr ":" expr [ ":" expr ] "]" ;
ExprPtr Parser::ParseVectorOrRange() {
  SourceLoc open = Cur().loc;  // (nesting is counted by ParseExpr / ParseComprehension)
  Advance();
  auto vec = std::make_unique<VectorExpr>(open);
  if (Kind() == Tok::kComma) {
    size_t k = 0;
    while (PeekKind(k) == Tok::kComma) ++k;
    if (PeekKind(k) == Tok::kRBracket) {  // [,] [,,] = []
      for (size_t i = 0; i <= k; ++i) Advance();
      return vec;
    }
  }
  if (Match(Tok::kRBracket)) return vec;
  if (IsComprehensionStart()) {
    // OpenSCAD 2021.01 quirk: the first element may not be a parenthesised comprehension.
    vec->elements.push_back(ParseComprehension(/*parenAllowed=*/false));
  } else {
    ExprPtr first = ParseExpr();
    if (Kind() == Tok::kColon) return ParseRangeRest(open, std::move(first));
    vec->elements.push_back(std::move(first));
  }
  while (Kind() == Tok::kComma) {
    while (Match(Tok::kComma)) {
    }
    if (Kind() == Tok::kRBracket) break;
    vec->elements.push_back(ParseElement());
  }
  ExpectClosing(Tok::kRBracket, Tok::kLBracket, open);
  return vec;
}

// The rest of a range after "[" expr, at the first ":".
ExprPtr Parser::ParseRangeRest(SourceLoc open, ExprPtr first) {
  auto range = std::make_unique<RangeExpr>(open);
  Advance();
  range->begin = std::move(first);
  ExprPtr second = ParseExpr();
  if (Match(Tok::kColon)) {
    range->step = std::move(second);
    range->end = ParseExpr();
  } else {
    range->end = std::move(second);
  }
  ExpectClosing(Tok::kRBracket, Tok::kLBracket, open);
  return range;
}

// Lookahead: does a comprehension start here? Skips '(' and "let ( ... )" prefixes, then looks
// for "for", "each" or "if" (which cannot start an expression).
bool Parser::IsComprehensionStart() {
  size_t k = 0;
  for (;;) {
    Tok t = PeekKind(k);
    if (t == Tok::kFor || t == Tok::kEach || t == Tok::kIf) return true;
    if (t == Tok::kLParen) {
      ++k;
      continue;
    }
    if (t != Tok::kLet || PeekKind(k + 1) != Tok::kLParen) return false;
    k += 2;
    for (int open = 1; open > 0; ++k) {
      Tok u = PeekKind(k);
      if (u == Tok::kEof) return false;
      if (u == Tok::kLParen) ++open;
      if (u == Tok::kRParen) --open;
    }
  }
}

// element = paren_comprehension | expr ;
ExprPtr Parser::ParseElement() {
  if (IsComprehensionStart()) return ParseComprehension();
  return ParseExpr();
}

// comprehension = "for" "(" args ")" element
//               | "for" "(" args ";" expr ";" args ")" element
//               | "if" "(" expr ")" element [ "else" element ]
//               | "each" element
//               | "let" "(" args ")" paren_comprehension ;
// paren_comprehension = comprehension | "(" comprehension ")" ;
// (element uses paren_comprehension, except for a vector's first element)
ExprPtr Parser::ParseComprehension(bool parenAllowed) {
  SourceLoc loc = Cur().loc;
  Nest nest(*this, loc);
  if (!nest.ok) return Undef();
  switch (Kind()) {
    case Tok::kLParen: {
      // One level of parentheses, not around a vector's first element (2021.01; newer versions
      // accept more): reported, then parsed as if valid.
      if (!parenAllowed) SoftError(loc, "a list comprehension cannot be put in parentheses here");
      Advance();
      ExprPtr c = ParseComprehension(/*parenAllowed=*/false);
      ExpectClosing(Tok::kRParen, Tok::kLParen, loc);
      return c;
    }
    case Tok::kLet: {
      auto l = std::make_unique<LcLetExpr>(loc);
      Advance();
      ParseParenArgs(l->bindings);
      l->body = ParseComprehension();
      return l;
    }
    case Tok::kEach: {
      auto e = std::make_unique<LcEachExpr>(loc);
      Advance();
      e->operand = ParseElement();
      return e;
    }
    case Tok::kIf: {
      auto i = std::make_unique<LcIfExpr>(loc);
      Advance();
      SourceLoc open = Cur().loc;
      if (Expect(Tok::kLParen)) {
        i->cond = ParseExpr();
        ExpectClosing(Tok::kRParen, Tok::kLParen, open);
      } else {
        i->cond = Undef();
      }
      i->then = ParseElement();
      if (Match(Tok::kElse)) i->otherwise = ParseElement();
      return i;
    }
    case Tok::kFor: {
      Advance();
      SourceLoc open = Cur().loc;
      std::vector<Argument> init;
      if (!Expect(Tok::kLParen)) {
        auto f = std::make_unique<LcForExpr>(loc);
        f->body = Undef();
        return f;
      }
      ParseArgs(init);
      if (Match(Tok::kSemicolon)) {
        auto f = std::make_unique<LcForCExpr>(loc);
        f->init = std::move(init);
        f->cond = ParseExpr();
        Expect(Tok::kSemicolon);
        ParseArgs(f->update);
        ExpectClosing(Tok::kRParen, Tok::kLParen, open);
        f->body = ParseElement();
        return f;
      }
      auto f = std::make_unique<LcForExpr>(loc);
      f->bindings = std::move(init);
      ExpectClosing(Tok::kRParen, Tok::kLParen, open);
      f->body = ParseElement();
      return f;
    }
    default:
      ErrorExpected("list comprehension");
      return Undef();
  }
}

}  // namespace

ParsedFile Parse(SourceManager& sources, uint32_t fileId, Diagnostics& diags) {
  return Parse(sources, fileId, diags, ParseOptions{});
}

ParsedFile Parse(SourceManager& sources, uint32_t fileId, Diagnostics& diags,
                 const ParseOptions& options) {
  Parser parser(sources, fileId, diags, options);
  return parser.ParseFile();
}

ExprPtr ParseExpression(SourceManager& sources, uint32_t fileId, Diagnostics& diags,
                        uint32_t start) {
  ParseOptions options;
  options.start = start;
  Parser parser(sources, fileId, diags, options);
  return parser.ParseWholeExpression();
}

ParsedFile ParseString(SourceManager& sources, std::string name, std::string text,
                       Diagnostics& diags) {
  uint32_t id = sources.AddString(std::move(name), std::move(text));
  return Parse(sources, id, diags);
}

const ParsedFile& ParseCache::Get(uint32_t fileId) {
  auto it = files_.find(fileId);
  if (it == files_.end()) {
    auto parsed = std::make_unique<ParsedFile>(Parse(sources_, fileId, diags_, options_));
    it = files_.emplace(fileId, std::move(parsed)).first;
  }
  return *it->second;
}

const ParsedFile* ParseCache::GetByPath(const std::string& path, uint32_t fromFile) {
  std::optional<uint32_t> id = sources_.Resolve(path, fromFile);
  if (!id) return nullptr;
  return &Get(*id);
}

}  // namespace bspcsg::front
