// cli/param_set.h — OpenSCAD's customizer parameter sets (`-p FILE.json -P NAME`): the set's
// values become -D assignments of the model's parameters, typed by each parameter's default.
#pragma once
#include <string>
#include <vector>

#include "front/diagnostics.h"
#include "front/source.h"

namespace bspcsg::cli {

// Reads set `name` of the JSON file `path` ({"parameterSets": {NAME: {param: value, ...}}},
// OpenSCAD's format; values are strings as OpenSCAD writes them, or JSON numbers, booleans and
// arrays). A parameter is a top-level assignment of a literal (number, string, boolean, vector
// of literals) in the main file `mainFile`; a string value of a string parameter is the string
// itself, any other string is parsed as an expression (as OpenSCAD converts by the default's
// type). Names that are not parameters are skipped with a warning on stderr, as OpenSCAD's
// customizer ignores them. On success appends "name=expression" payloads to *defines.
bool ParameterSetDefines(const std::string& path, const std::string& name,
                         front::SourceManager& sources, uint32_t mainFile,
                         std::vector<std::string>* defines, std::string* error);

}  // namespace bspcsg::cli
