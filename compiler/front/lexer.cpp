// front/lexer.cpp — the hand-written lexer (see lexer.h and grammar/bspcsg.ebnf, "Lexical").
#include "front/lexer.h"

#include <locale.h>

#include <algorithm>
#include <charconv>
#include <clocale>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "front/parser.h"  // kMaxIncludeDepth

namespace bspcsg::front {
namespace {

// Source text quoted in a message is cut to this many bytes (at a UTF-8 boundary) plus "...":
// a literal of megabytes of digits must not become a megabyte message.
constexpr size_t kMaxQuotedBytes = 40;
std::string Clip(std::string_view text) {
  if (text.size() <= kMaxQuotedBytes) return std::string(text);
  size_t n = kMaxQuotedBytes;
  while (n > 0 && (static_cast<unsigned char>(text[n]) & 0xC0) == 0x80) --n;
  return std::string(text.substr(0, n)) + "...";
}

bool IsDigit(char c) { return c >= '0' && c <= '9'; }
bool IsIdentChar(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || IsDigit(c) || c == '_';
}
int HexValue(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

void AppendUtf8(std::string* out, uint32_t cp) {
  if (cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF)) cp = 0xFFFD;  // not a code point
  if (cp < 0x80) {
    *out += static_cast<char>(cp);
  } else if (cp < 0x800) {
    *out += static_cast<char>(0xC0 | (cp >> 6));
    *out += static_cast<char>(0x80 | (cp & 0x3F));
  } else if (cp < 0x10000) {
    *out += static_cast<char>(0xE0 | (cp >> 12));
    *out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
    *out += static_cast<char>(0x80 | (cp & 0x3F));
  } else {
    *out += static_cast<char>(0xF0 | (cp >> 18));
    *out += static_cast<char>(0x80 | ((cp >> 12) & 0x3F));
    *out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
    *out += static_cast<char>(0x80 | (cp & 0x3F));
  }
}

// Decodes the UTF-8 sequence at p (n bytes available); returns its length (1 for a bad byte)
// and the code point (or the byte itself, with *valid = false).
int DecodeUtf8(const unsigned char* p, uint32_t n, uint32_t* cp, bool* valid) {
  unsigned char c = p[0];
  int len = c < 0x80 ? 1 : (c >> 5) == 6 ? 2 : (c >> 4) == 14 ? 3 : (c >> 3) == 30 ? 4 : 0;
  *valid = len > 0 && static_cast<uint32_t>(len) <= n;
  if (!*valid) {
    *cp = c;
    return 1;
  }
  uint32_t v = len == 1 ? c : c & (0x7F >> len);
  for (int i = 1; i < len; ++i) {
    if ((p[i] & 0xC0) != 0x80) {
      *valid = false;
      *cp = c;
      return 1;
    }
    v = (v << 6) | (p[i] & 0x3F);
  }
  *cp = v;
  return len;
}

int DecodeUtf8Length(const char* p, uint32_t n) {
  uint32_t cp;
  bool valid;
  return DecodeUtf8(reinterpret_cast<const unsigned char*>(p), n, &cp, &valid);
}

double ParseDouble(const char* begin, const char* end) {
  double v = 0;
  auto r = std::from_chars(begin, end, v);
  if (r.ec == std::errc::result_out_of_range) {
    // Overflow (inf) or underflow (denormal/0): ask the C library, in the C locale.
    static locale_t cLocale = newlocale(LC_ALL_MASK, "C", nullptr);
    std::string s(begin, end);
    v = strtod_l(s.c_str(), nullptr, cLocale);
  }
  return v;
}

struct Keyword {
  const char* text;
  Tok tok;
};
constexpr Keyword kKeywords[] = {
    {"module", Tok::kModule}, {"function", Tok::kFunction}, {"if", Tok::kIf},
    {"else", Tok::kElse},     {"let", Tok::kLet},           {"assert", Tok::kAssert},
    {"echo", Tok::kEcho},     {"for", Tok::kFor},           {"each", Tok::kEach},
    {"true", Tok::kTrue},     {"false", Tok::kFalse},       {"undef", Tok::kUndef},
};

}  // namespace

const char* TokName(Tok t) {
  switch (t) {
    case Tok::kEof:
      return "end of file";
    case Tok::kError:
      return "invalid token";
    case Tok::kNumber:
      return "number";
    case Tok::kString:
      return "string";
    case Tok::kIdent:
      return "identifier";
    case Tok::kUse:
      return "'use'";
    case Tok::kModule:
      return "'module'";
    case Tok::kFunction:
      return "'function'";
    case Tok::kIf:
      return "'if'";
    case Tok::kElse:
      return "'else'";
    case Tok::kLet:
      return "'let'";
    case Tok::kAssert:
      return "'assert'";
    case Tok::kEcho:
      return "'echo'";
    case Tok::kFor:
      return "'for'";
    case Tok::kEach:
      return "'each'";
    case Tok::kTrue:
      return "'true'";
    case Tok::kFalse:
      return "'false'";
    case Tok::kUndef:
      return "'undef'";
    case Tok::kLParen:
      return "'('";
    case Tok::kRParen:
      return "')'";
    case Tok::kLBracket:
      return "'['";
    case Tok::kRBracket:
      return "']'";
    case Tok::kLBrace:
      return "'{'";
    case Tok::kRBrace:
      return "'}'";
    case Tok::kComma:
      return "','";
    case Tok::kSemicolon:
      return "';'";
    case Tok::kColon:
      return "':'";
    case Tok::kQuestion:
      return "'?'";
    case Tok::kAssign:
      return "'='";
    case Tok::kDot:
      return "'.'";
    case Tok::kPlus:
      return "'+'";
    case Tok::kMinus:
      return "'-'";
    case Tok::kStar:
      return "'*'";
    case Tok::kSlash:
      return "'/'";
    case Tok::kPercent:
      return "'%'";
    case Tok::kCaret:
      return "'^'";
    case Tok::kBang:
      return "'!'";
    case Tok::kHash:
      return "'#'";
    case Tok::kTilde:
      return "'~'";
    case Tok::kLt:
      return "'<'";
    case Tok::kLe:
      return "'<='";
    case Tok::kGt:
      return "'>'";
    case Tok::kGe:
      return "'>='";
    case Tok::kEqEq:
      return "'=='";
    case Tok::kNe:
      return "'!='";
    case Tok::kAndAnd:
      return "'&&'";
    case Tok::kOrOr:
      return "'||'";
    case Tok::kAmp:
      return "'&'";
    case Tok::kPipe:
      return "'|'";
    case Tok::kShl:
      return "'<<'";
    case Tok::kShr:
      return "'>>'";
  }
  return "token";
}

Lexer::Lexer(SourceManager& sources, uint32_t fileId, Diagnostics& diags, uint32_t start)
    : sources_(sources), diags_(diags) {
  std::string_view text = sources.Text(fileId);
  uint32_t size = static_cast<uint32_t>(text.size());
  stack_.push_back(Frame{fileId, text.data(), size, std::min(start, size), 1, 0});
}

std::string_view Lexer::Spelling(const Token& t) const {
  if (t.loc.file == kNoFile) return {};
  return sources_.Text(t.loc.file).substr(t.offset, t.length);
}

char Lexer::Peek(uint32_t ahead) const {
  const Frame& f = stack_.back();
  uint32_t p = f.pos + ahead;
  return p < f.size ? f.text[p] : '\0';
}

SourceLoc Lexer::Here() const {
  const Frame& f = stack_.back();
  return SourceLoc{f.file, f.line, f.pos - f.lineStart + 1};
}

void Lexer::Error(SourceLoc loc, std::string message) {
  // Beyond kMaxSyntaxErrors the parser gives up; the lookahead may lex a little further.
  if (errors_ >= kMaxSyntaxErrors) return;
  ++errors_;
  diags_.Error(loc, std::move(message));
}

void Lexer::NewLine() {
  Frame& f = stack_.back();
  ++f.line;
  f.lineStart = f.pos;
}

// whitespace = " " | "\t" | "\r" | "\n" | U+00A0 | U+FEFF ;
// comment    = "//" { any - "\n" } | "/*" { any } "*/" ;
bool Lexer::SkipSpaceAndComments() {
  Frame& f = stack_.back();
  const char* t = f.text;
  while (f.pos < f.size) {
    unsigned char c = static_cast<unsigned char>(t[f.pos]);
    if (c == ' ' || c == '\t' || c == '\r') {
      ++f.pos;
    } else if (c == '\n') {
      ++f.pos;
      NewLine();
    } else if (c == '/' && f.pos + 1 < f.size && t[f.pos + 1] == '/') {
      const void* nl = std::memchr(t + f.pos, '\n', f.size - f.pos);
      f.pos = nl ? static_cast<uint32_t>(static_cast<const char*>(nl) - t) : f.size;
    } else if (c == '/' && f.pos + 1 < f.size && t[f.pos + 1] == '*') {
      SourceLoc start = Here();
      f.pos += 2;
      for (;;) {
        if (f.pos >= f.size) {
          Error(start, "unterminated comment");
          return false;
        }
        char d = t[f.pos++];
        if (d == '\n') {
          NewLine();
        } else if (d == '*' && f.pos < f.size && t[f.pos] == '/') {
          ++f.pos;
          break;
        }
      }
    } else if (c == 0xC2 && f.pos + 1 < f.size &&
               static_cast<unsigned char>(t[f.pos + 1]) == 0xA0) {
      f.pos += 2;  // U+00A0 no-break space
    } else if (c == 0xEF && f.pos + 2 < f.size &&
               static_cast<unsigned char>(t[f.pos + 1]) == 0xBB &&
               static_cast<unsigned char>(t[f.pos + 2]) == 0xBF) {
      f.pos += 3;  // U+FEFF byte order mark
    } else if (c == 0xA0) {
      ++f.pos;  // a bare Latin-1 no-break space byte (accepted like OpenSCAD dev)
    } else {
      break;
    }
  }
  return true;
}

Token Lexer::Make(Tok kind, uint32_t start, SourceLoc loc) {
  Token t;
  t.kind = kind;
  t.loc = loc;
  t.end = Here();
  t.offset = start;
  t.length = stack_.back().pos - start;
  return t;
}

Token Lexer::Next() {
  for (;;) {
    if (!SkipSpaceAndComments()) {
      Token t = Make(Tok::kError, stack_.back().pos, Here());
      stack_.back().pos = stack_.back().size;  // the rest of the file is comment
      return t;
    }
    Frame& f = stack_.back();
    if (f.pos >= f.size) {
      if (stack_.size() > 1) {
        stack_.pop_back();  // end of an included file: continue in the includer
        continue;
      }
      return Make(Tok::kEof, f.pos, Here());
    }
    uint32_t start = f.pos;
    SourceLoc loc = Here();
    char c = f.text[f.pos];
    if (IsDigit(c) || (c == '.' && IsDigit(Peek(1)))) return LexNumberOrIdent(start, loc);
    if (IsIdentChar(c) || (c == '$' && IsIdentChar(Peek(1)))) {
      Token t = LexIdentOrKeyword(start, loc);
      if (t.kind != Tok::kIdent) return t;
      std::string_view word = t.sym.View();
      if (word != "include" && word != "use") return t;
      std::string path;
      SourceLoc pathEnd;
      if (!LexPath(&path, &pathEnd)) return t;  // plain identifier named include/use
      if (pathEnd.line == 0) return Make(Tok::kError, start, loc);  // unterminated, reported
      if (word == "use") {
        Token u = Make(Tok::kUse, start, loc);
        u.text = std::move(path);
        return u;
      }
      EnterInclude(path, loc);
      continue;
    }
    ++f.pos;
    auto two = [&](char next, Tok yes, Tok no) {
      if (Peek() == next) {
        ++stack_.back().pos;
        return Make(yes, start, loc);
      }
      return Make(no, start, loc);
    };
    switch (c) {
      case '(':
        return Make(Tok::kLParen, start, loc);
      case ')':
        return Make(Tok::kRParen, start, loc);
      case '[':
        return Make(Tok::kLBracket, start, loc);
      case ']':
        return Make(Tok::kRBracket, start, loc);
      case '{':
        return Make(Tok::kLBrace, start, loc);
      case '}':
        return Make(Tok::kRBrace, start, loc);
      case ',':
        return Make(Tok::kComma, start, loc);
      case ';':
        return Make(Tok::kSemicolon, start, loc);
      case ':':
        return Make(Tok::kColon, start, loc);
      case '?':
        return Make(Tok::kQuestion, start, loc);
      case '.':
        return Make(Tok::kDot, start, loc);
      case '+':
        return Make(Tok::kPlus, start, loc);
      case '-':
        return Make(Tok::kMinus, start, loc);
      case '*':
        return Make(Tok::kStar, start, loc);
      case '/':
        return Make(Tok::kSlash, start, loc);
      case '%':
        return Make(Tok::kPercent, start, loc);
      case '^':
        return Make(Tok::kCaret, start, loc);
      case '#':
        return Make(Tok::kHash, start, loc);
      case '~':
        return Make(Tok::kTilde, start, loc);
      case '=':
        return two('=', Tok::kEqEq, Tok::kAssign);
      case '!':
        return two('=', Tok::kNe, Tok::kBang);
      case '&':
        return two('&', Tok::kAndAnd, Tok::kAmp);
      case '|':
        return two('|', Tok::kOrOr, Tok::kPipe);
      case '<':
        if (Peek() == '<') return two('<', Tok::kShl, Tok::kShl);
        return two('=', Tok::kLe, Tok::kLt);
      case '>':
        if (Peek() == '>') return two('>', Tok::kShr, Tok::kShr);
        return two('=', Tok::kGe, Tok::kGt);
      case '"':
        return LexString(start, loc);
      default:
        break;
    }
    // Not a token: report and skip the character (a non-ASCII one with the rest of its word).
    --f.pos;
    if (static_cast<unsigned char>(c) >= 0x80) return LexInvalidWord(start, f.pos);
    char buf[64];
    if (c >= 0x21 && c < 0x7F) {
      std::snprintf(buf, sizeof buf, "invalid character '%c'", c);
    } else {
      std::snprintf(buf, sizeof buf, "invalid character U+%04X", static_cast<unsigned>(c));
    }
    ++f.pos;
    Error(loc, buf);
    return Make(Tok::kError, start, loc);
  }
}

bool Lexer::AtNonAsciiWordByte() const {
  const Frame& f = stack_.back();
  if (f.pos >= f.size) return false;
  auto b = [&](uint32_t i) {
    return f.pos + i < f.size ? static_cast<unsigned char>(f.text[f.pos + i]) : 0u;
  };
  if (b(0) < 0x80) return false;
  // Non-ASCII whitespace ends a word.
  if (b(0) == 0xA0 || (b(0) == 0xC2 && b(1) == 0xA0) ||
      (b(0) == 0xEF && b(1) == 0xBB && b(2) == 0xBF)) {
    return false;
  }
  return true;
}

// A word made of identifier characters and at least one non-ASCII character (`größe`): one
// error, at the first invalid character, for the whole word.
Token Lexer::LexInvalidWord(uint32_t start, uint32_t badPos) {
  Frame& f = stack_.back();
  SourceLoc startLoc{f.file, f.line, start - f.lineStart + 1};
  SourceLoc badLoc{f.file, f.line, badPos - f.lineStart + 1};
  uint32_t cp = 0;
  bool valid = true;
  DecodeUtf8(reinterpret_cast<const unsigned char*>(f.text + badPos), f.size - badPos, &cp, &valid);
  f.pos = start;
  while (f.pos < f.size) {
    if (IsIdentChar(f.text[f.pos]) || f.text[f.pos] == '$') {
      ++f.pos;
    } else if (AtNonAsciiWordByte()) {
      uint32_t c2;
      bool v2;
      f.pos += DecodeUtf8(reinterpret_cast<const unsigned char*>(f.text + f.pos), f.size - f.pos,
                          &c2, &v2);
    } else {
      break;
    }
  }
  char buf[64];
  if (!valid) {
    std::snprintf(buf, sizeof buf, "invalid byte 0x%02X (not UTF-8)", cp);
  } else {
    std::snprintf(buf, sizeof buf, "invalid character U+%04X", cp);
  }
  std::string message = buf;
  std::string_view word(f.text + start, f.pos - start);
  if (word.size() > static_cast<size_t>(DecodeUtf8Length(f.text + badPos, f.size - badPos)) &&
      valid) {
    message += " in identifier '" + Clip(word) + "'";
  }
  Error(badLoc, message);
  return Make(Tok::kError, start, startLoc);
}

// number = digits [ "." { digit } ] [ exponent ] | "." digits [ exponent ] ;
// exponent = ( "e" | "E" ) [ "+" | "-" ] digits ;
// A digit-led run of identifier characters longer than the number is an identifier (2x, 1e3x).
Token Lexer::LexNumberOrIdent(uint32_t start, SourceLoc loc) {
  Frame& f = stack_.back();
  const char* t = f.text;
  uint32_t p = start;
  while (p < f.size && IsDigit(t[p])) ++p;
  bool leadingDigits = p > start;
  if (p < f.size && t[p] == '.') {
    uint32_t q = p + 1;
    while (q < f.size && IsDigit(t[q])) ++q;
    if (leadingDigits || q > p + 1) p = q;
  }
  if (p < f.size && (t[p] == 'e' || t[p] == 'E')) {
    uint32_t q = p + 1;
    if (q < f.size && (t[q] == '+' || t[q] == '-')) ++q;
    uint32_t digitsStart = q;
    while (q < f.size && IsDigit(t[q])) ++q;
    if (q > digitsStart) p = q;
  }
  if (leadingDigits) {
    uint32_t q = start;
    while (q < f.size && IsIdentChar(t[q])) ++q;
    if (q > p) return LexIdentOrKeyword(start, loc);
  }
  f.pos = p;
  Token tok = Make(Tok::kNumber, start, loc);
  tok.number = ParseDouble(t + start, t + p);
  if (std::isinf(tok.number)) {  // OpenSCAD rejects literals beyond the double range
    Error(loc, "number '" + Clip(std::string_view(t + start, p - start)) + "' is out of range");
    tok.kind = Tok::kError;
  }
  return tok;
}

// identifier = [ "$" ] identchar { identchar } ; identchar = letter | digit | "_" ;
Token Lexer::LexIdentOrKeyword(uint32_t start, SourceLoc loc) {
  Frame& f = stack_.back();
  uint32_t p = start;
  if (f.text[p] == '$') ++p;
  while (p < f.size && IsIdentChar(f.text[p])) ++p;
  f.pos = p;
  if (AtNonAsciiWordByte()) return LexInvalidWord(start, p);
  std::string_view word(f.text + start, p - start);
  if (word.size() >= 2 && word.size() <= 8 && word[0] != '$') {
    for (const Keyword& k : kKeywords) {
      if (word == k.text) return Make(k.tok, start, loc);
    }
  }
  Token tok = Make(Tok::kIdent, start, loc);
  tok.sym = InternCached(word);
  return tok;
}

Symbol Lexer::InternCached(std::string_view word) {
  uint32_t h = 2166136261u;  // FNV-1a
  for (char c : word) h = (h ^ static_cast<unsigned char>(c)) * 16777619u;
  size_t mask = symbolCache_.size() - 1;
  for (size_t i = h & mask;; i = (i + 1) & mask) {
    SymbolSlot& slot = symbolCache_[i];
    if (slot.word.data() == nullptr) {
      slot.word = word;
      slot.hash = h;
      slot.sym = Symbol::Intern(word);
      Symbol sym = slot.sym;
      if (++symbolCount_ * 2 > symbolCache_.size()) {  // keep the load factor below 1/2
        std::vector<SymbolSlot> old(symbolCache_.size() * 2);
        old.swap(symbolCache_);
        size_t newMask = symbolCache_.size() - 1;
        for (const SymbolSlot& s : old) {
          if (s.word.data() == nullptr) continue;
          size_t j = s.hash & newMask;
          while (symbolCache_[j].word.data() != nullptr) j = (j + 1) & newMask;
          symbolCache_[j] = s;
        }
      }
      return sym;
    }
    if (slot.hash == h && slot.word == word) return slot.sym;
  }
}

// string = '"' { char | escape } '"' ;
// escape = "\n" | "\t" | "\r" | "\\" | '\"' | "\x" oct hex | "\u" hex*4 | "\U" hex*6 ;
// Any other backslash is dropped; raw line breaks inside a string are dropped.
Token Lexer::LexString(uint32_t start, SourceLoc loc) {
  Frame& f = stack_.back();
  const char* t = f.text;
  std::string value;
  for (;;) {
    uint32_t run = f.pos;
    while (f.pos < f.size && t[f.pos] != '"' && t[f.pos] != '\\' && t[f.pos] != '\n' &&
           t[f.pos] != '\r') {
      ++f.pos;
    }
    value.append(t + run, f.pos - run);
    if (f.pos >= f.size) {
      Error(loc, "unterminated string");
      return Make(Tok::kError, start, loc);
    }
    char c = t[f.pos++];
    if (c == '"') break;
    if (c == '\n') {
      NewLine();
      continue;
    }
    if (c == '\r') continue;
    // backslash
    if (f.pos >= f.size) continue;  // reported as unterminated on the next round
    char e = t[f.pos];
    switch (e) {
      case 'n':
        value += '\n';
        ++f.pos;
        continue;
      case 't':
        value += '\t';
        ++f.pos;
        continue;
      case 'r':
        value += '\r';
        ++f.pos;
        continue;
      case '\\':
        value += '\\';
        ++f.pos;
        continue;
      case '"':
        value += '"';
        ++f.pos;
        continue;
      default:
        break;
    }
    if (e == 'x' && Peek(1) >= '0' && Peek(1) <= '7' && HexValue(Peek(2)) >= 0) {
      int v = (Peek(1) - '0') * 16 + HexValue(Peek(2));
      value += v == 0 ? ' ' : static_cast<char>(v);
      f.pos += 3;
      continue;
    }
    int digits = e == 'u' ? 4 : e == 'U' ? 6 : 0;
    if (digits > 0) {
      uint32_t cp = 0;
      bool ok = true;
      for (int i = 1; i <= digits && ok; ++i) {
        int h = HexValue(Peek(i));
        ok = h >= 0;
        cp = cp * 16 + static_cast<uint32_t>(h);
      }
      if (ok) {
        AppendUtf8(&value, cp == 0 ? ' ' : cp);
        f.pos += 1 + digits;
        continue;
      }
    }
    // unknown escape: the backslash is dropped, the character is read normally
  }
  Token tok = Make(Tok::kString, start, loc);
  tok.text = std::move(value);
  return tok;
}

// path = "<" { any - ( ">" | "\t" | "\r" | "\n" ) } ">" ;   (after include / use)
bool Lexer::LexPath(std::string* path, SourceLoc* pathEnd) {
  Frame& f = stack_.back();
  uint32_t p = f.pos;
  uint32_t line = f.line;
  uint32_t lineStart = f.lineStart;
  while (p < f.size &&
         (f.text[p] == ' ' || f.text[p] == '\t' || f.text[p] == '\r' || f.text[p] == '\n')) {
    if (f.text[p] == '\n') {
      ++line;
      lineStart = p + 1;
    }
    ++p;
  }
  if (p >= f.size || f.text[p] != '<') return false;
  f.pos = p;
  f.line = line;
  f.lineStart = lineStart;
  SourceLoc open = Here();
  ++f.pos;
  uint32_t begin = f.pos;
  while (f.pos < f.size && f.text[f.pos] != '>' && f.text[f.pos] != '\n' && f.text[f.pos] != '\r' &&
         f.text[f.pos] != '\t') {
    ++f.pos;
  }
  if (f.pos >= f.size || f.text[f.pos] != '>') {
    Error(open, "unterminated path: expected '>'");
    path->clear();
    *pathEnd = SourceLoc{};
    return true;
  }
  path->assign(f.text + begin, f.pos - begin);
  ++f.pos;
  *pathEnd = Here();
  return true;
}

bool Lexer::EnterInclude(const std::string& path, SourceLoc loc) {
  uint32_t from = stack_.back().file;
  std::optional<uint32_t> id = sources_.Resolve(path, from);
  if (!id) {
    if (missingIncludeIsError_) {
      Error(loc, "can't open include file '" + path + "'");
    } else {
      diags_.Warning(loc, "Can't open include file '" + path + "'.");  // OpenSCAD's text
    }
    return false;
  }
  for (const Frame& fr : stack_) {
    if (fr.file == *id) {
      std::string chain;
      bool on = false;
      for (const Frame& g : stack_) {
        if (g.file == *id) on = true;
        if (on) chain += sources_.Name(g.file) + " -> ";
      }
      chain += sources_.Name(*id);
      Error(loc, "include cycle: " + chain);
      return false;
    }
  }
  if (static_cast<int>(stack_.size()) > kMaxIncludeDepth) {
    Error(loc, "include files nested too deeply (limit kMaxIncludeDepth = " +
                   std::to_string(kMaxIncludeDepth) + ")");
    return false;
  }
  bool seen = false;
  for (uint32_t i : includes_) seen = seen || i == *id;
  if (!seen) includes_.push_back(*id);
  std::string_view text = sources_.Text(*id);
  stack_.push_back(Frame{*id, text.data(), static_cast<uint32_t>(text.size()), 0, 1, 0});
  return true;
}

}  // namespace bspcsg::front
