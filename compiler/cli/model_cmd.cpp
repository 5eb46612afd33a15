// cli/model_cmd.cpp — `bspcsg MODEL [-o OUT] [--dump-csg] [--dump-dag] [-D n=v] [-I dir] [-q]`:
// parse, evaluate (echo/warnings to stderr), then dump the CSG or hand the DAG to the exporter.
#include <cstdlib>
#include <cctype>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include <unistd.h>

#include "commands.h"
#include "eval/evaluator.h"
#include "export.h"
#include "front/diagnostics.h"
#include "front/source.h"
#include "model_options.h"

namespace bspcsg::cli {

namespace {

constexpr const char* kUsage =
    "usage: bspcsg MODEL [-o OUT] [options]\n"
    "  -o FILE        write FILE: .csg (CSG tree) or a mesh (.stl .off .obj .ply .glb .gltf .drc "
    ".png)\n"
    "  --dump-csg     print the CSG tree in OpenSCAD's .csg form to stdout\n"
    "  --dump-dag     print each distinct CSG DAG node once, with ids, to stdout\n"
    "  -D name=value  set a top-level variable (value is an expression); repeatable\n"
    "  -I dir         add an include/use search directory; repeatable (also BSPCSG_PATH)\n"
    "  -d FILE        write a make-style dependency file for -o\n"
    "  -q             quiet: only errors\n"
    "  --stats        BSP sizes, LP counters, output size and time per phase on stderr\n"
    "  --export-format FMT   stl off obj ply glb gltf drc png (default: from -o's extension)\n"
    "  --draco        KHR_draco_mesh_compression in .glb/.gltf; --draco-bits N (default 14)\n"
    "  --camera=...   PNG view, as OpenSCAD (tx,ty,tz,rx,ry,rz,dist or eye,center)\n"
    "  --imgsize=W,H  PNG size (default 800,600)\n"
    "  -j N           accepted for OpenSCAD/CI habits; folding is single-threaded\n"
    "Without -o or a dump option the script is run (echo output to stderr).\n"
    "Other commands:\n"
    "  bspcsg build MODEL... --out-dir DIR [--format glb] [options]   batch build\n"
    "  bspcsg boolean union|intersection|difference|xor A B [C...] -o OUT [--stats]\n"
    "  bspcsg diff A B [--tolerance T]   volumes of A, B, A-B, B-A as JSON; exit 3 if different\n"
    "Exit codes: 0 ok, 1 model or input error, 2 usage error, 3 diff outside tolerance.\n";

// Writes `text` to `path` through a temporary file and a rename: never half-written.
bool WriteFileAtomic(const std::string& path, const std::string& text, std::string* error) {
  std::string tmp = path + ".tmp" + std::to_string(::getpid());
  {
    std::ofstream out(tmp, std::ios::binary);
    if (!out) {
      *error = "cannot write '" + path + "'";
      return false;
    }
    out << text;
    out.close();
    if (!out) {
      std::remove(tmp.c_str());
      *error = "cannot write '" + path + "'";
      return false;
    }
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::remove(tmp.c_str());
    *error = "cannot write '" + path + "': " + ec.message();
    return false;
  }
  return true;
}

std::string EscapeDep(const std::string& p) {
  std::string out;
  for (char c : p) {
    if (c == ' ' || c == '#') out += '\\';
    if (c == '$') out += '$';
    out += c;
  }
  return out;
}

}  // namespace

std::string OutputExtension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

bool IsMeshFormat(const std::string& e) {
  return e == ".stl" || e == ".off" || e == ".obj" || e == ".ply" || e == ".glb" ||
         e == ".gltf" || e == ".drc" || e == ".png";
}

bool ParseModelOptions(const std::vector<std::string>& args, ModelOptions* o,
                       std::string* error) {
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto value = [&](const char* flag, std::string* out) {
      if (a.size() > 2 && a[0] == '-' && a[1] != '-' && a.rfind(flag, 0) == 0) {
        *out = a.substr(std::string(flag).size());  // -Dx=1 / -Idir / -oout
        return true;
      }
      if (i + 1 >= args.size()) {
        *error = std::string("option ") + flag + " needs a value";
        return false;
      }
      *out = args[++i];
      return true;
    };
    std::string v;
    if (a == "-h" || a == "--help") {
      *error = "";
      return false;
    } else if (a.rfind("-o", 0) == 0) {
      if (!value("-o", &v)) return false;
      o->output = v;
    } else if (a.rfind("-D", 0) == 0) {
      if (!value("-D", &v)) return false;
      o->defines.push_back(v);
    } else if (a.rfind("-I", 0) == 0) {
      if (!value("-I", &v)) return false;
      o->includeDirs.push_back(v);
    } else if (a.rfind("-d", 0) == 0 && a.rfind("--", 0) != 0) {
      if (!value("-d", &v)) return false;
      o->depfile = v;
    } else if (a == "-q" || a == "--quiet") {
      o->quiet = true;
    } else if (a == "--dump-csg") {
      o->dumpCsg = true;
    } else if (a == "--dump-dag") {
      o->dumpDag = true;
    } else if (a == "--stats") {
      o->stats = true;
    } else if (a == "--draco") {
      o->draco = true;
    } else if (a == "-j" || (a.rfind("-j", 0) == 0 && a.size() > 2 && isdigit((unsigned char)a[2]))) {
      if (!value("-j", &v)) return false;
      o->jobs = std::atoi(v.c_str());
    } else if (a.rfind("--export-format", 0) == 0 || a.rfind("--draco-bits", 0) == 0 ||
               a.rfind("--camera", 0) == 0 || a.rfind("--imgsize", 0) == 0) {
      std::string flag = a.substr(0, a.find('='));
      if (a.find('=') != std::string::npos) {
        v = a.substr(a.find('=') + 1);
      } else if (i + 1 < args.size()) {
        v = args[++i];
      } else {
        *error = "option " + flag + " needs a value";
        return false;
      }
      if (flag == "--export-format") o->exportFormat = v;
      else if (flag == "--draco-bits") o->dracoBits = std::atoi(v.c_str());
      else if (flag == "--camera") o->camera = v;
      else o->imgsize = v;
    } else if (!a.empty() && a[0] == '-' && a != "-") {
      *error = "unknown option '" + a + "'";
      return false;
    } else if (o->input.empty()) {
      o->input = a;
    } else {
      *error = "more than one input file ('" + o->input + "' and '" + a + "')";
      return false;
    }
  }
  if (o->input.empty()) {
    *error = "no input file";
    return false;
  }
  if (!o->output.empty()) {
    std::string ext = OutputExtension(o->output);
    if (ext != ".csg" && !IsMeshFormat(ext)) {
      *error = "unknown output format '" + ext + "' (use .csg, .stl, .off, .obj, .ply, .glb, " +
               ".gltf, .drc or .png)";
      return false;
    }
  }
  if (!o->depfile.empty() && o->output.empty()) {
    *error = "-d needs -o (the dependency file names the output)";
    return false;
  }
  return true;
}

int RunModel(const std::vector<std::string>& args) {
  ModelOptions options;
  std::string error;
  if (!ParseModelOptions(args, &options, &error)) {
    if (error.empty()) {
      std::fputs(kUsage, stdout);
      return 0;
    }
    std::fprintf(stderr, "bspcsg: error: %s\n%s", error.c_str(), kUsage);
    return 2;
  }
  front::SourceManager sources;
  for (const std::string& d : options.includeDirs) sources.AddIncludeDir(d);
  front::Diagnostics diags(&sources);
  // -q: only errors. The sink collects quietly; errors are printed when the run ends.
  diags.SetQuiet(options.quiet);
  struct PrintErrors {
    front::Diagnostics& d;
    ~PrintErrors() {
      if (!d.Quiet()) return;
      for (const auto& x : d.All())
        if (x.severity == front::Severity::kError) std::fputs(d.Format(x).c_str(), stderr);
    }
  } printErrors{diags};
  std::string loadError;
  auto file = sources.LoadFile(options.input, &loadError);
  if (!file) {
    std::fprintf(stderr, "bspcsg: error: cannot open '%s': %s\n", options.input.c_str(),
                 loadError.c_str());
    return 1;
  }
  eval::EvalOptions eo;
  eo.defines = options.defines;
  eo.quiet = options.quiet;
  std::string ext = OutputExtension(options.output);
  // OpenSCAD sets $preview only for previews; exports (mesh) render with $preview = false.
  // Its .csg export and plain runs evaluate as a preview.
  eo.preview = options.output.empty() || ext == ".csg";
  eval::EvalResult result = eval::Evaluate(sources, diags, *file, eo);
  if (!result.ok) return 1;
  const eval::Node* root = result.dag.Root();
  if (options.dumpCsg) std::fputs(eval::DumpCsg(*root).c_str(), stdout);
  if (options.dumpDag) std::fputs(eval::DumpDag(*root).c_str(), stdout);
  int rc = 0;
  if (!options.output.empty()) {
    if (ext == ".csg") {
      if (!WriteFileAtomic(options.output, eval::DumpCsg(*root), &error)) {
        diags.Error(front::SourceLoc{}, error);
        return 1;
      }
    } else {
      rc = ExportGeometry(result.dag, options, diags);
    }
  }
  if (rc == 0 && !options.depfile.empty()) {
    std::string dep = EscapeDep(options.output) + ":";
    for (const std::string& f : result.filesRead) dep += " \\\n  " + EscapeDep(f);
    dep += "\n";
    if (!WriteFileAtomic(options.depfile, dep, &error)) {
      diags.Error(front::SourceLoc{}, error);
      return 1;
    }
  }
  return rc;
}

}  // namespace bspcsg::cli
