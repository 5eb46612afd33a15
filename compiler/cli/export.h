// cli/export.h — the seam between evaluation and mesh export: RunModel calls ExportGeometry
// once the script has been evaluated into a CSG DAG and -o names a mesh format.
#pragma once
#include "eval/csg.h"
#include "front/diagnostics.h"
#include "model_options.h"

namespace bspcsg::cli {

// Folds the DAG (dag.Root()) into one solid and writes options.output. Returns the exit code
// (0 ok, 1 model/geometry error after reporting it to diags). Must never leave a half-written
// output file behind.
int ExportGeometry(const eval::Dag& dag, const ModelOptions& options, front::Diagnostics& diags);

}  // namespace bspcsg::cli
