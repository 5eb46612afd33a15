// front/lexer.h — the hand-written lexer: turns source text into tokens on demand. It performs
// `include <file>` itself (OpenSCAD's include is textual): the included file's tokens follow
// in place, each token carrying its own file in its SourceLoc. Lexical errors are reported to
// Diagnostics and returned as Tok::kError tokens so the parser can recover without repeating
// them.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "front/diagnostics.h"
#include "front/source.h"
#include "front/symbol.h"

namespace bspcsg::front {

enum class Tok : uint8_t {
  kEof,
  kError,   // a lexical error, already reported
  kNumber,  // Token::number
  kString,  // Token::text (decoded)
  kIdent,   // Token::sym (also $-names)
  kUse,     // `use <path>`: Token::text = path
  // keywords
  kModule,
  kFunction,
  kIf,
  kElse,
  kLet,
  kAssert,
  kEcho,
  kFor,
  kEach,
  kTrue,
  kFalse,
  kUndef,
  // punctuation and operators
  kLParen,
  kRParen,
  kLBracket,
  kRBracket,
  kLBrace,
  kRBrace,
  kComma,
  kSemicolon,
  kColon,
  kQuestion,
  kAssign,
  kDot,
  kPlus,
  kMinus,
  kStar,
  kSlash,
  kPercent,
  kCaret,
  kBang,
  kHash,
  kTilde,
  kLt,
  kLe,
  kGt,
  kGe,
  kEqEq,
  kNe,
  kAndAnd,
  kOrOr,
  kAmp,
  kPipe,
  kShl,
  kShr,
};

const char* TokName(Tok t);  // spelling for messages: "')'", "'module'", "number", ...

struct Token {
  Tok kind = Tok::kEof;
  SourceLoc loc;        // first character
  SourceLoc end;        // just past the last character
  uint32_t offset = 0;  // byte offset of the token in its file's text
  uint32_t length = 0;  // byte length of the spelling
  double number = 0;    // kNumber
  Symbol sym;           // kIdent
  std::string text;     // kString (decoded), kUse (path)
};

class Lexer {
 public:
  // Lexes from byte `start` of the file's first line (columns still count from its start).
  Lexer(SourceManager& sources, uint32_t fileId, Diagnostics& diags, uint32_t start = 0);

  // A missing include file: error (default) or warning.
  void SetMissingIncludeIsError(bool error) { missingIncludeIsError_ = error; }

  // Next token; kEof at the end of the main file (included files end transparently).
  Token Next();

  // Files entered through include <>, in first-inclusion order.
  const std::vector<uint32_t>& Includes() const { return includes_; }
  int ErrorCount() const { return errors_; }
  // The source spelling of a token.
  std::string_view Spelling(const Token& t) const;

 private:
  struct Frame {
    uint32_t file;
    const char* text;
    uint32_t size;
    uint32_t pos;
    uint32_t line;
    uint32_t lineStart;  // offset of the current line's first byte
  };
  char Peek(uint32_t ahead = 0) const;
  SourceLoc Here() const;
  void Error(SourceLoc loc, std::string message);
  bool SkipSpaceAndComments();  // false after an unterminated comment (reported)
  void NewLine();
  Token Make(Tok kind, uint32_t start, SourceLoc loc);
  Token LexNumberOrIdent(uint32_t start, SourceLoc loc);
  Token LexIdentOrKeyword(uint32_t start, SourceLoc loc);
  Token LexString(uint32_t start, SourceLoc loc);
  bool AtNonAsciiWordByte() const;
  Token LexInvalidWord(uint32_t start, uint32_t badPos);
  // After `include`/`use`: optional whitespace then `<path>`; returns false if no '<' follows
  // (then the word is an ordinary identifier).
  bool LexPath(std::string* path, SourceLoc* pathEnd);
  bool EnterInclude(const std::string& path, SourceLoc loc);
  // Symbol::Intern through a lexer-local open-addressing cache (no lock, cheap hash): names
  // repeat a lot in models.
  Symbol InternCached(std::string_view word);

  struct SymbolSlot {
    std::string_view word;  // points into a source text owned by the SourceManager
    uint32_t hash = 0;
    Symbol sym;
  };
  std::vector<SymbolSlot> symbolCache_ = std::vector<SymbolSlot>(1024);
  size_t symbolCount_ = 0;

  SourceManager& sources_;
  Diagnostics& diags_;
  std::vector<Frame> stack_;  // back() is the file being read
  std::vector<uint32_t> includes_;
  int errors_ = 0;
  bool missingIncludeIsError_ = true;
};

}  // namespace bspcsg::front
