// eval/evaluator.h — the public entry of the evaluator: runs a parsed OpenSCAD-language file
// (echo, assert, warnings through the Diagnostics sink) and builds its CSG DAG.
#pragma once
#include <cstdint>
#include <iosfwd>
#include <string>
#include <vector>

#include "csg.h"
#include "front/diagnostics.h"
#include "front/source.h"

namespace bspcsg::eval {

// Named limits; each error message names its limit.
// Nested (non-tail) user function and module calls. OpenSCAD 2021.01 stops with "Recursion
// detected" somewhere between 3,000 and 10,000 nested calls (it measures its C++ stack); this
// keeps bspcsg at least as permissive, and the evaluator runs on a stack of kEvalStackBytes.
inline constexpr int kMaxCallDepth = 10000;
// Tail calls of a function (through ?: let assert echo) loop instead of nesting; OpenSCAD
// 2021.01 allows 1,000,000 such iterations.
inline constexpr int kMaxTailCalls = 1000000;
// A module-level for() over a range of at least this many values warns and does nothing
// (OpenSCAD 2021.01's limit).
inline constexpr uint32_t kMaxModuleForRange = 10000;
// A list-comprehension for() over a range of at least this many values warns and adds nothing
// (OpenSCAD 2021.01's limit).
inline constexpr uint32_t kMaxListForRange = 1000000;
// C-style list-comprehension for(;;) iterations before the evaluator gives up (as OpenSCAD).
inline constexpr int kMaxForCIterations = 1000000;
// Evaluation steps of one run: a user function call or a loop iteration (for, list
// comprehension, each) is one step, a user module call kModuleCallSteps (measured: module calls
// 0.6 M/s, function calls 4.7 M/s, list iterations 24 M/s). OpenSCAD has no such limit
// (exponential recursion runs until killed). The most any sample, MCAD or robust3 model takes
// is 6566 steps (involute_test_gears); at the limit, module fan-out (m(d-1); m(d-1);) stops
// after 17 s, function fan-out after 21 s, four nested loops after 4.5 s (this 2-core machine).
inline constexpr uint64_t kMaxEvalSteps = 100000000;
inline constexpr uint64_t kModuleCallSteps = 10;
// Stack of the evaluation thread: room for kMaxCallDepth calls of deeply nested expressions.
inline constexpr size_t kEvalStackBytes = size_t{1} << 30;

struct EvalOptions {
  std::vector<std::string> defines;  // "-D name=value" payloads, value is an expression
  // The source name of each define's text in diagnostics (by index; missing or empty:
  // "<command line -D N>", N = index + 1).
  std::vector<std::string> defineSources;
  bool preview = false;              // value of $preview
  std::ostream* echo = nullptr;      // ECHO lines; null: std::cerr
  bool quiet = false;                // no ECHO output (diagnostics' own quiet flag is separate)
  // After evaluating, report OpenSCAD's render-time warnings about children of the wrong
  // dimension (render_warnings.h). OpenSCAD prints them only when it renders (mesh export), not
  // for .csg export or a preview: set it with preview = false for mesh outputs.
  bool renderWarnings = false;
  // OpenSCAD's --check-parameters: false drops the "variable x not specified as parameter" and
  // "Too many unnamed arguments supplied" warnings of user module calls (not of functions).
  bool checkParameters = true;
  // OpenSCAD's --check-parameter-ranges: true warns about non-positive sizes of cube, square,
  // sphere, circle and cylinder ("cube(size=-1, ...)").
  bool checkParameterRanges = false;
  // OpenSCAD's -m: a data file (import, surface, DXF) found nowhere is first made by running
  // `makeCommand 'path'` (the path next to the script), as 2021.01 does for its dependencies.
  std::string makeCommand;
};

struct EvalResult {
  Dag dag;                             // dag.Root(): a kRoot node (null if parsing failed)
  bool ok = false;                     // false after any error (syntax or evaluation)
  std::vector<std::string> filesRead;  // scripts, includes, uses, imports (for a depfile)
};

// Parses file `mainFile` (already loaded in `sources`) and evaluates it.
EvalResult Evaluate(front::SourceManager& sources, front::Diagnostics& diags, uint32_t mainFile,
                    const EvalOptions& options = {});

}  // namespace bspcsg::eval
