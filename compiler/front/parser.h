// front/parser.h — entry points of the front end: parse a file (include <> spliced, use <>
// recorded) or a single expression into the AST of front/ast.h. Syntax errors go to the
// Diagnostics sink; the parser recovers (panic mode, resynchronising at ';' and '}') so one run
// reports several errors, and still returns whatever statements it could build.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "front/ast.h"
#include "front/diagnostics.h"
#include "front/source.h"

namespace bspcsg::front {

// Named limits (each message names its limit).
// Max depth of nested expressions/statements (parentheses, brackets, operator chains, child
// statements...). Keeps hostile input from overflowing the parser's stack — and the evaluator's,
// which walks the tree recursively.
inline constexpr int kMaxNesting = 1000;
// Max depth of nested include <> files (cycles are detected separately).
inline constexpr int kMaxIncludeDepth = 100;
// Syntax errors reported per file before the parser gives up (a garbage file would otherwise
// print thousands of cascading errors).
inline constexpr int kMaxSyntaxErrors = 50;

// Parser options (defaults are bspcsg's behaviour).
struct ParseOptions {
  // OpenSCAD 2021.01 only warns about a missing include file and goes on; bspcsg makes it an
  // error by default so that a build with a missing file fails visibly.
  bool missingIncludeIsError = true;
  uint32_t start = 0;  // byte where lexing starts (on the first line); see ParseExpression
};

// One `use <path>` of a file.
struct UseDecl {
  std::string path;           // as written between < >
  uint32_t fileId = kNoFile;  // resolved file, kNoFile if not found (parser warned)
  SourceLoc loc;              // of the `use` keyword
};

struct ParsedFile {
  uint32_t fileId = kNoFile;
  StmtList statements;             // top-level statements, includes spliced, blocks flattened
  std::vector<UseDecl> uses;       // in source order (including uses inside included files)
  std::vector<uint32_t> includes;  // every file included (transitively), first-inclusion order
  int errorCount = 0;              // syntax errors found while parsing this file
  bool Ok() const { return errorCount == 0; }
};

// Parses file `fileId` (already loaded into `sources`). Never throws on bad input.
ParsedFile Parse(SourceManager& sources, uint32_t fileId, Diagnostics& diags);
ParsedFile Parse(SourceManager& sources, uint32_t fileId, Diagnostics& diags,
                 const ParseOptions& options);

// Parses the text of `fileId` from byte `start` (on its first line) to the end as one
// expression (for `-D name=value`: AddString the whole text, parse from after the '=', so that
// messages point into the -D text). Returns null (after reporting) on a syntax error or
// trailing tokens.
ExprPtr ParseExpression(SourceManager& sources, uint32_t fileId, Diagnostics& diags,
                        uint32_t start = 0);

// Convenience for tests/tools: parse an in-memory text under a display name.
ParsedFile ParseString(SourceManager& sources, std::string name, std::string text,
                       Diagnostics& diags);

// Parses `use <>` files once each and keeps them (a used file may be used from many places; the
// evaluator loads its functions and modules). Resolution of the path was done by the parser
// (UseDecl::fileId).
class ParseCache {
 public:
  ParseCache(SourceManager& sources, Diagnostics& diags) : sources_(sources), diags_(diags) {}
  // Options for files parsed from now on.
  void SetOptions(const ParseOptions& options) { options_ = options; }
  // Parsed file `fileId` (parsed on first request).
  const ParsedFile& Get(uint32_t fileId);
  // Resolves `path` as written in `fromFile` and parses it; null if the file is not found
  // (no diagnostic: the caller decides).
  const ParsedFile* GetByPath(const std::string& path, uint32_t fromFile);

 private:
  SourceManager& sources_;
  Diagnostics& diags_;
  ParseOptions options_;
  std::map<uint32_t, std::unique_ptr<ParsedFile>> files_;
};

}  // namespace bspcsg::front
