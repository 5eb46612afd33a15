// cli/export.h — the outputs of `bspcsg MODEL`: each -o's format, and writing all of them from
// one evaluated model (RunModel calls WriteOutputs once the script has been evaluated).
#pragma once
#include <optional>
#include <string>

#include "backend/backend.h"
#include "eval/csg.h"
#include "front/diagnostics.h"
#include "model_options.h"
#include "progress.h"

namespace bspcsg::cli {

// The format written to `path`: `exportFormat` when non-empty (--export-format), else the
// path's extension. nullopt for an unknown one (and for "echo", which is not written).
std::optional<backend::Format> OutputFormat(const std::string& path,
                                            const std::string& exportFormat);

// Writes every file of options.outputs. `.csg` outputs print csgRoot (the $preview = true
// evaluation), the mesh outputs share ONE fold of meshRoot (the $preview = false one; with
// options.jobs threads, reporting to `progress` when non-null). Either root may be null when no
// output needs it. Nothing is written unless the model builds. Then each output is written
// atomically (temporary file + rename); like `make -k`, a failed output is reported and the
// others are still written: no run ever leaves a partial file or overwrites a good one with a
// bad one. Returns 0, or 1 after reporting every model or write error to diags/stderr.
int WriteOutputs(const eval::Node* csgRoot, const eval::Node* meshRoot, const ModelOptions& options,
                 front::Diagnostics& diags, ProgressBar* progress);

}  // namespace bspcsg::cli
