// tests/front/test_util.cpp — helpers shared by the front-end tests.
#include "test_util.h"

#include <gtest/gtest.h>

#include <charconv>

#include "front/ast_dump.h"

namespace bspcsg::front::testing {

std::string DiagLines(const Diagnostics& d) {
  std::string s;
  for (const Diagnostic& x : d.All()) {
    if (x.loc.line != 0) s += std::to_string(x.loc.line) + ":" + std::to_string(x.loc.col) + ": ";
    s += std::string(SeverityName(x.severity)) + ": " + x.message + "\n";
  }
  return s;
}

ParseResult ParseText(const std::string& text) {
  SourceManager sm;
  Diagnostics d(&sm);
  d.SetQuiet(true);
  ParsedFile f = ParseString(sm, "t.scad", text, d);
  ParseResult r;
  r.dump = DumpFile(f);
  r.diags = DiagLines(d);
  r.errors = f.errorCount;
  r.statements = f.statements.size();
  return r;
}

std::string Dump1(const std::string& text) {
  ParseResult r = ParseText(text);
  EXPECT_EQ(r.diags, "") << "for: " << text;
  if (!r.dump.empty() && r.dump.back() == '\n') r.dump.pop_back();
  return r.dump;
}

std::string DumpE(const std::string& text) {
  std::string d = Dump1("x = " + text + ";");
  const std::string prefix = "(= x ";
  if (d.rfind(prefix, 0) != 0 || d.back() != ')') return "BAD: " + d;
  return d.substr(prefix.size(), d.size() - prefix.size() - 1);
}

std::string Errors(const std::string& text) { return ParseText(text).diags; }

std::string Lex(const std::string& text, std::string* diags) {
  SourceManager sm;
  Diagnostics d(&sm);
  d.SetQuiet(true);
  uint32_t id = sm.AddString("t.scad", text);
  Lexer lex(sm, id, d);
  std::string out;
  for (;;) {
    Token t = lex.Next();
    if (t.kind == Tok::kEof) break;
    if (!out.empty()) out += ' ';
    switch (t.kind) {
      case Tok::kIdent:
        out += "id:" + t.sym.Str();
        break;
      case Tok::kNumber: {
        char buf[32];
        auto r = std::to_chars(buf, buf + sizeof buf, t.number);
        out += "num:" + std::string(buf, r.ptr);
        break;
      }
      case Tok::kString: {
        out += "str:\"";
        for (char c : t.text) {
          if (c == '\n')
            out += "\\n";
          else if (c == '\t')
            out += "\\t";
          else if (c == '\r')
            out += "\\r";
          else if (c == '"')
            out += "\\\"";
          else if (c == '\\')
            out += "\\\\";
          else
            out += c;
        }
        out += '"';
        break;
      }
      case Tok::kUse:
        out += "use:<" + t.text + ">";
        break;
      case Tok::kError:
        out += "ERR";
        break;
      default:
        out += std::string(lex.Spelling(t));
    }
  }
  if (diags) *diags = DiagLines(d);
  return out;
}

}  // namespace bspcsg::front::testing
