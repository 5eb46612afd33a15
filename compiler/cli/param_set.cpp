// cli/param_set.cpp — `-p FILE.json -P NAME`: an OpenSCAD customizer parameter set as -D
// assignments (see param_set.h). The model is parsed once more, quietly, to learn which
// top-level assignments are parameters and of what type; its own errors are the evaluation's.
#include "param_set.h"

#include <cmath>
#include <cstdio>
#include <map>
#include <nlohmann/json.hpp>

#include "front/ast_dump.h"
#include "front/parser.h"

namespace bspcsg::cli {
namespace {

enum class ParamType { kNumber, kString, kBool, kVector };

// A literal default (what OpenSCAD's customizer shows): its type, or false.
bool LiteralType(const front::Expr& e, ParamType* type) {
  using front::ExprKind;
  switch (e.kind) {
    case ExprKind::kNumber:
      *type = ParamType::kNumber;
      return true;
    case ExprKind::kString:
      *type = ParamType::kString;
      return true;
    case ExprKind::kBool:
      *type = ParamType::kBool;
      return true;
    case ExprKind::kUnary: {  // -5
      const auto& u = static_cast<const front::UnaryExpr&>(e);
      ParamType t;
      if ((u.op == front::UnaryOp::kNeg || u.op == front::UnaryOp::kPlus) &&
          LiteralType(*u.operand, &t) && t == ParamType::kNumber)
        return *type = t, true;
      return false;
    }
    case ExprKind::kVector: {
      ParamType t;
      for (const auto& x : static_cast<const front::VectorExpr&>(e).elements)
        if (!LiteralType(*x, &t)) return false;
      *type = ParamType::kVector;
      return true;
    }
    default:
      return false;
  }
}

// The expression text of a JSON value; strings quoted when `asString`, else taken as text.
// Appends the expression text of a JSON value to *out (one string for the whole value: nested
// arrays are not copied level by level). Arrays deeper than kMaxValueNesting are refused (the
// language's own nesting limit is lower still).
constexpr int kMaxValueNesting = 1000;
bool ExprText(const nlohmann::json& v, bool asString, std::string* out, int depth = 0) {
  if (v.is_string()) {
    *out += asString ? front::QuoteString(v.get<std::string>()) : v.get<std::string>();
    return true;
  }
  if (v.is_boolean()) {
    *out += v.get<bool>() ? "true" : "false";
    return true;
  }
  if (v.is_number()) {
    double d = v.get<double>();
    if (!std::isfinite(d)) return false;
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.17g", d);
    *out += buf;
    return true;
  }
  if (v.is_array()) {
    if (depth >= kMaxValueNesting) return false;
    *out += '[';
    for (size_t i = 0; i < v.size(); ++i) {
      if (i) *out += ", ";
      if (!ExprText(v[i], v[i].is_string(), out, depth + 1)) return false;
    }
    *out += ']';
    return true;
  }
  return false;  // null, objects
}

}  // namespace

bool ParameterSetDefines(const std::string& path, const std::string& name,
                         front::SourceManager& sources, uint32_t mainFile,
                         std::vector<std::string>* defines, std::string* error) {
  std::string why;
  std::optional<uint32_t> id = sources.LoadFile(path, &why);
  if (!id) {
    *error = "bspcsg: error: cannot open parameter file '" + path + "': " + why;
    return false;
  }
  nlohmann::json doc = nlohmann::json::parse(sources.Text(*id), nullptr, false);
  if (doc.is_discarded()) {
    *error = path + ": error: not a valid JSON file";
    return false;
  }
  const nlohmann::json* sets =
      doc.is_object() && doc.contains("parameterSets") ? &doc["parameterSets"] : nullptr;
  if (!sets || !sets->is_object() || !sets->contains(name) || !(*sets)[name].is_object()) {
    std::string names;
    if (sets && sets->is_object())
      for (auto it = sets->begin(); it != sets->end(); ++it)
        names += (names.empty() ? "" : ", ") + std::string("'") + it.key() + "'";
    *error = path + ": error: no parameter set '" + name + "'" +
             (names.empty() ? std::string(" (the file has no \"parameterSets\")")
                            : " (it has " + names + ")");
    return false;
  }
  // The model's parameters: its own top-level literal assignments (the last one of a name).
  front::Diagnostics quiet(&sources);
  quiet.SetQuiet(true);
  front::ParsedFile file = front::Parse(sources, mainFile, quiet);
  std::map<std::string, ParamType> params;
  for (const auto& s : file.statements) {
    if (s->kind != front::StmtKind::kAssignment || s->loc.file != mainFile) continue;
    const auto& a = s->As<front::AssignmentStmt>();
    ParamType t;
    if (a.value && LiteralType(*a.value, &t)) params[std::string(a.name.View())] = t;
  }
  const nlohmann::json& set = (*sets)[name];
  for (auto it = set.begin(); it != set.end(); ++it) {
    auto p = params.find(it.key());
    if (p == params.end()) {
      std::fprintf(stderr,
                   "%s: warning: parameter set '%s': '%s' is not a parameter of the model (a "
                   "top-level assignment of a literal); ignored\n",
                   path.c_str(), name.c_str(), it.key().c_str());
      continue;
    }
    std::string text;
    if (!ExprText(it.value(), p->second == ParamType::kString, &text)) {
      *error = path + ": error: parameter set '" + name + "': the value of '" + it.key() +
               "' is not a string, number, boolean or array (nested at most " +
               std::to_string(kMaxValueNesting) + " deep)";
      return false;
    }
    defines->push_back(it.key() + "=" + text);
  }
  return true;
}

}  // namespace bspcsg::cli
