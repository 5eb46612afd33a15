// tests/eval/eval_harness.h — runs a script held in memory through the evaluator and captures
// its ECHO output and diagnostics.
#pragma once
#include <sstream>
#include <string>
#include <vector>

#include "eval/evaluator.h"
#include "front/diagnostics.h"
#include "front/source.h"

namespace bspcsg::eval::testing {

struct Run {
  std::string echo;         // ECHO lines
  std::string diagnostics;  // "name:line:col: warning: ..." headers, one per line
  bool ok = false;
  EvalResult result;
};

inline Run RunScript(const std::string& text, std::vector<std::string> defines = {}) {
  Run r;
  front::SourceManager sources;
  front::Diagnostics diags(&sources);
  std::ostringstream diagOut;
  diags.SetStream(&diagOut);
  uint32_t id = sources.AddString("t.scad", text);
  std::ostringstream echo;
  EvalOptions opts;
  opts.echo = &echo;
  opts.defines = std::move(defines);
  r.result = Evaluate(sources, diags, id, opts);
  r.ok = r.result.ok;
  r.echo = echo.str();
  for (const auto& d : diags.All()) r.diagnostics += diags.FormatHeader(d) + "\n";
  return r;
}

// Runs a script file from disk (so include/use resolve next to it).
inline Run RunFile(const std::string& path) {
  Run r;
  front::SourceManager sources;
  front::Diagnostics diags(&sources);
  std::ostringstream diagOut;
  diags.SetStream(&diagOut);
  std::ostringstream echo;
  EvalOptions opts;
  opts.echo = &echo;
  opts.preview = true;
  auto id = sources.LoadFile(path);
  if (!id) return r;
  r.result = Evaluate(sources, diags, *id, opts);
  r.ok = r.result.ok;
  r.echo = echo.str();
  for (const auto& d : diags.All()) r.diagnostics += diags.FormatHeader(d) + "\n";
  return r;
}

}  // namespace bspcsg::eval::testing
