// front/ast_dump.h — compact S-expression dump of the AST (tests, `--dump-ast` style debugging).
// Format, one line per top-level statement:
//   numbers: shortest round-trip text (1, 0.5, 1e+20, inf, nan); strings: "..." with \" \\ \n \t
//   escaped; true false undef; identifiers bare.
//   (vec e...) (range b e) (range b s e) (neg x) (pos x) (not x) (bitnot x) (+ a b) ... (^ a b)
//   (? c a b) (index a i) (member a x) (call f args...) (function (params...) body)
//   (let (args...) body) (assert (args...) [body]) (echo (args...) [body])
//   (lc-for (args...) body) (lc-forc (init...) cond (update...) body) (lc-if c a [b])
//   (lc-each x) (lc-let (args...) body)
//   argument: value | (= name value); parameter: name | (= name default)
//   statements: (= name value)  (inst [mods] name (args...) [children...])  where mods is "!#%"
//   subset written like "mods:!#"; (if [mods] cond (then...) [(else...)])
//   (function name (params...) body) (module name (params...) body...)
//   (use "path") lines first for ParsedFile.
#pragma once

#include <string>

#include "front/ast.h"
#include "front/parser.h"

namespace bspcsg::front {

// s in double quotes with \" \\ \n \t \r escaped (OpenSCAD's string literal form).
std::string QuoteString(const std::string& s);

std::string DumpExpr(const Expr& e);
std::string DumpStmt(const Stmt& s);
// One statement per line (each ending in '\n'), `(use "path")` lines first.
std::string DumpFile(const ParsedFile& f);

}  // namespace bspcsg::front
