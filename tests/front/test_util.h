// tests/front/test_util.h — shared helpers for the front-end tests: parse a text, dump its AST,
// collect diagnostics as "line:col: severity: message" lines.
#pragma once

#include <string>
#include <vector>

#include "front/diagnostics.h"
#include "front/lexer.h"
#include "front/parser.h"

namespace bspcsg::front::testing {

struct ParseResult {
  std::string dump;   // DumpFile()
  std::string diags;  // one "line:col: severity: message" per line
  int errors = 0;     // ParsedFile::errorCount
  size_t statements = 0;
};

// "line:col: severity: message\n" for every diagnostic (no file name).
std::string DiagLines(const Diagnostics& d);

ParseResult ParseText(const std::string& text);
// Dump of the single statement `text` must produce, with no diagnostics expected (the test
// fails on any diagnostic).
std::string Dump1(const std::string& text);
// Dump of the expression in `x = <text>;`.
std::string DumpE(const std::string& text);
// Only the diagnostics of parsing `text`.
std::string Errors(const std::string& text);

// Tokens of `text`, space separated: identifiers `id:x`, numbers `num:1.5`, strings
// `str:"..."` (escaped like the AST dump), use paths `use:<p>`, everything else its spelling;
// lexical errors `ERR`.
std::string Lex(const std::string& text, std::string* diags = nullptr);

}  // namespace bspcsg::front::testing
