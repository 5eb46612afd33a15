// cli/model_cmd.cpp — `bspcsg MODEL [-o OUT]... [--dump-csg] [--dump-dag] [-D n=v] [-I dir] [-q]
// [-j N] [-d FILE]`: parse the options, evaluate (echo/warnings to stderr), dump the CSG, hand the
// DAG to WriteOutputs (export.h) and write the depfile.
#include <algorithm>
#include <cstdlib>
#include <cctype>
#include <cstdio>
#include <filesystem>
#include <thread>

#include "commands.h"
#include "eval/evaluator.h"
#include "export.h"
#include "front/diagnostics.h"
#include "front/source.h"
#include "io/atomic_file.h"
#include "model_options.h"
#include "param_set.h"
#include "progress.h"

namespace bspcsg::cli {

namespace {

// Identifies the file `path` names, whatever the spelling (./x, a/../x, a symbolic link): its
// canonical path when it exists, else its folder's canonical path and its name.
std::string FileKey(const std::string& path) {
  std::error_code ec;
  std::filesystem::path p(path);
  auto status = std::filesystem::status(p, ec);
  if (!ec && std::filesystem::exists(status)) {
    auto canonical = std::filesystem::canonical(p, ec);
    if (!ec) return canonical.string();
  }
  std::filesystem::path folder = p.parent_path().empty() ? "." : p.parent_path();
  auto canonical = std::filesystem::weakly_canonical(folder, ec);
  return ((ec ? folder : canonical) / p.filename()).lexically_normal().string();
}

constexpr const char* kUsage =
    "usage: bspcsg MODEL [-o OUT]... [options]\n"
    "  -o FILE        write FILE: .csg (CSG tree), a mesh (.stl .off .obj .ply .3mf .amf .glb "
    ".gltf .drc .png)\n"
    "                 or, for a 2D top-level object, .svg or .dxf;\n"
    "                 repeatable: the model is built once and every FILE written\n"
    "  --dump-csg     print the CSG tree in OpenSCAD's .csg form to stdout\n"
    "  --dump-dag     print each distinct CSG DAG node once, with ids, to stdout\n"
    "  -D name=value  set a top-level variable (value is an expression); repeatable\n"
    "  -p FILE.json -P NAME   use parameter set NAME of a customizer file (OpenSCAD's\n"
    "                 format); its values set the model's parameters, -D still wins\n"
    "  -I dir         add an include/use/import search directory; repeatable (then\n"
    "                 BSPCSG_PATH, OPENSCADPATH, the user and installed libraries)\n"
    "  -d FILE        write a make-style dependency file (every -o is a target)\n"
    "  -q             quiet: only errors\n"
    "  --stats        BSP sizes, LP counters, output size and time per phase on stderr\n"
    "  --export-format FMT   stl off obj ply 3mf amf glb gltf drc png svg dxf csg (default: from -o's extension;\n"
    "                 only with a single -o)\n"
    "  --draco        KHR_draco_mesh_compression in .glb/.gltf; --draco-bits N (default 14)\n"
    "  --camera=...   PNG view, as OpenSCAD (tx,ty,tz,rx,ry,rz,dist or eye,center)\n"
    "  --imgsize=W,H  PNG size (default 800,600); --viewall, --autocenter, --projection=o|p,\n"
    "                 --view=edges, --colorscheme=NAME as OpenSCAD's (--render, --preview,\n"
    "                 --csglimit: no effect)\n"
    "  --hardwarnings any warning is an error: exit 1, nothing written\n"
    "  --check-parameters=BOOL        false: no unknown-argument warnings of module calls\n"
    "  --check-parameter-ranges=BOOL  true: warn about non-positive builtin sizes (cube...)\n"
    "  -m CMD         run CMD 'FILE' for a data file (import, surface) found nowhere\n"
    "  --info         print build information and exit (--debug=WHAT: no debug output)\n"
    "  --animate N    N builds with $t = i/N, each -o named with its frame: out00000.png ...\n"
    "  -j N           fold independent subtrees on N threads (default and 0: all cores); the\n"
    "                 output is the same for every N\n"
    "A progress bar is drawn on stderr when it is a terminal and the build takes over 1 s.\n"
    "Without -o or a dump option the script is run (echo output to stderr).\n"
    "Other commands:\n"
    "  bspcsg build MODEL... --out-dir DIR [--format glb] [options]   batch build\n"
    "  bspcsg boolean union|intersection|difference|xor A B [C...] -o OUT [--stats]\n"
    "  bspcsg diff A B [--tolerance T]   volumes of A, B, A-B, B-A as JSON; exit 3 if different\n"
    "Exit codes: 0 ok, 1 model or input error, 2 usage error, 3 diff outside tolerance.\n";

constexpr const char* kExtensions =
    ".csg, .stl, .off, .obj, .ply, .3mf, .amf, .glb, .gltf, .drc, .png, .svg or .dxf";
constexpr const char* kFormatNames =
    "stl, asciistl, binstl, off, obj, ply, 3mf, amf, glb, gltf, drc, draco, png, svg, dxf or csg";

// -j's value: a decimal count, 0 = all cores.
bool ParseJobs(const std::string& text, int* jobs) {
  // Far above any core count; keeps the value an int.
  constexpr size_t kMaxJobsDigits = 6;
  if (text.empty() || text.size() > kMaxJobsDigits) return false;
  for (char c : text)
    if (!std::isdigit(static_cast<unsigned char>(c))) return false;
  *jobs = std::stoi(text);
  return true;
}

// Make's escaping of a file name in a rule.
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

int FoldJobs(int jobs) {
  if (jobs > 0) return jobs;
  return std::max(1, static_cast<int>(std::thread::hardware_concurrency()));  // 0: unknown
}

bool ParseModelOptions(const std::vector<std::string>& args, ModelOptions* o, std::string* error) {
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
      o->outputs.push_back(v);
    } else if (a == "-s" || a == "-x") {  // OpenSCAD's deprecated STL / DXF output options
      if (!value(a.c_str(), &v)) return false;
      std::fprintf(stderr, "bspcsg: warning: %s is deprecated (as in OpenSCAD); use -o %s\n",
                   a.c_str(), v.c_str());
      o->outputs.push_back(v);
    } else if (a.rfind("-D", 0) == 0) {
      if (!value("-D", &v)) return false;
      o->defines.push_back(v);
    } else if (a.rfind("-p", 0) == 0) {
      if (!value("-p", &v)) return false;
      o->paramFile = v;
    } else if (a.rfind("-P", 0) == 0) {
      if (!value("-P", &v)) return false;
      o->paramSet = v;
    } else if (a.rfind("-I", 0) == 0) {
      if (!value("-I", &v)) return false;
      o->includeDirs.push_back(v);
    } else if (a.rfind("-d", 0) == 0 && a.rfind("--", 0) != 0) {
      if (!value("-d", &v)) return false;
      o->depfile = v;
    } else if (a == "--info") {
      o->info = true;
    } else if (a == "-m" || (a.rfind("-m", 0) == 0 && a.size() > 2)) {
      if (!value("-m", &v)) return false;
      if (v.empty()) return *error = "-m needs a make command", false;
      o->makeCommand = v;
    } else if (a.rfind("--check-parameters", 0) == 0 ||
               a.rfind("--check-parameter-ranges", 0) == 0 || a.rfind("--debug", 0) == 0) {
      // "--flag=value" or "--flag value"; the checks take a boolean as OpenSCAD's option parser
      // (true/false, 1/0, on/off).
      std::string flag = a.substr(0, a.find('='));
      if (flag != "--check-parameters" && flag != "--check-parameter-ranges" && flag != "--debug")
        return *error = "unknown option '" + a + "'", false;
      if (a.find('=') != std::string::npos) {
        v = a.substr(a.find('=') + 1);
      } else if (i + 1 < args.size()) {
        v = args[++i];
      } else {
        return *error = "option " + flag + " needs a value", false;
      }
      if (flag == "--debug") {
        o->debug = v;
      } else {
        bool b;
        if (v == "true" || v == "1" || v == "on") b = true;
        else if (v == "false" || v == "0" || v == "off") b = false;
        else return *error = flag + " takes true or false (1/0, on/off), not '" + v + "'", false;
        (flag == "--check-parameters" ? o->checkParameters : o->checkParameterRanges) = b;
      }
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
    } else if (a == "--hardwarnings") {
      o->hardWarnings = true;
    } else if (a == "--render" || a.rfind("--render=", 0) == 0 || a == "--preview" ||
               a.rfind("--preview=", 0) == 0 || a.rfind("--csglimit=", 0) == 0) {
      // OpenSCAD's PNG modes and preview limit: every output here is the full render.
    } else if (a == "--autocenter") {
      o->autoCenter = true;
    } else if (a == "--viewall") {
      o->viewAll = true;
    } else if (a == "-j" ||
               (a.rfind("-j", 0) == 0 && a.size() > 2 && isdigit((unsigned char)a[2]))) {
      if (!value("-j", &v)) return false;
      if (!ParseJobs(v, &o->jobs)) {
        *error = "-j needs a thread count (0 or more), not '" + v + "'";
        return false;
      }
    } else if (a.rfind("--export-format", 0) == 0 || a.rfind("--draco-bits", 0) == 0 ||
               a.rfind("--camera", 0) == 0 || a.rfind("--imgsize", 0) == 0 ||
               a.rfind("--animate", 0) == 0 || a.rfind("--projection", 0) == 0 ||
               a.rfind("--view", 0) == 0 || a.rfind("--colorscheme", 0) == 0) {
      // "--flag=value" or "--flag value", as OpenSCAD's options parser takes them.
      std::string flag = a.substr(0, a.find('='));
      if (a.find('=') != std::string::npos) {
        v = a.substr(a.find('=') + 1);
      } else if (i + 1 < args.size()) {
        v = args[++i];
      } else {
        *error = "option " + flag + " needs a value";
        return false;
      }
      if (flag == "--export-format")
        o->exportFormat = v;
      else if (flag == "--draco-bits")
        o->dracoBits = std::atoi(v.c_str());
      else if (flag == "--camera")
        o->camera = v;
      else if (flag == "--imgsize")
        o->imgsize = v;
      else if (flag == "--animate") {
        char* end = nullptr;
        long n = std::strtol(v.c_str(), &end, 10);
        if (v.empty() || *end != '\0' || n < 1 || n > kMaxAnimateFrames)
          return *error = "--animate needs a frame count from 1 to " +
                          std::to_string(kMaxAnimateFrames) + ", not '" + v + "'",
                 false;
        o->animate = int(n);
      } else if (flag == "--projection") {
        if (v == "o" || v == "ortho" || v == "orthogonal") o->orthographic = true;
        else if (v == "p" || v == "perspective") o->orthographic = false;
        else return *error = "--projection is o(rtho) or p(erspective), not '" + v + "'", false;
      } else if (flag == "--view") {  // a list of axes, crosshairs, edges, scales, wireframe
        for (size_t at = 0; at <= v.size();) {
          size_t comma = std::min(v.find(',', at), v.size());
          std::string item = v.substr(at, comma - at);
          if (item == "edges") o->edges = true;
          else if (item != "axes" && item != "crosshairs" && item != "scales" &&
                   item != "wireframe" && !item.empty())
            return *error = "--view takes axes, crosshairs, edges, scales, wireframe; not '" +
                            item + "'", false;
          at = comma + 1;
        }
      } else {  // --colorscheme
        backend::RenderOptions probe;
        if (!backend::ApplyColorScheme(v, &probe))
          return *error = "--colorscheme: unknown scheme '" + v + "' (use " +
                          backend::ColorSchemeNames() + ")",
                 false;
        o->colorScheme = v;
      }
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
  if (o->info) return true;  // prints and exits; the rest is not needed
  if (o->input.empty()) {
    *error = "no input file";
    return false;
  }
  if (o->paramFile.empty() != o->paramSet.empty()) {
    *error = o->paramFile.empty() ? "-P NAME needs -p FILE.json (the parameter file)"
                                  : "-p FILE.json needs -P NAME (the parameter set to use)";
    return false;
  }
  if (!o->exportFormat.empty()) {
    if (o->outputs.size() > 1) {
      *error =
          "--export-format applies to a single -o; with several -o each format comes from "
          "its file's extension";
      return false;
    }
    if (!OutputFormat("", o->exportFormat)) {
      *error = "unknown export format '" + o->exportFormat + "' (use " + kFormatNames + ")";
      return false;
    }
  }
  for (const std::string& out : o->outputs) {
    if (!OutputFormat(out, o->exportFormat)) {
      *error =
          "unknown output format for '" + out + "' (use " + kExtensions + ", or --export-format)";
      return false;
    }
  }
  std::string why;
  backend::Camera camera;
  if (!o->camera.empty() && !backend::ParseCamera(o->camera, &camera, &why)) {
    *error = "--camera: " + why;
    return false;
  }
  int width, height;
  if (!o->imgsize.empty() && !backend::ParseImageSize(o->imgsize, &width, &height, &why)) {
    *error = "--imgsize: " + why;
    return false;
  }
  if (!o->depfile.empty() && o->outputs.empty()) {
    *error = "-d needs -o (the dependency file names the output)";
    return false;
  }
  if (o->animate && !o->depfile.empty()) {
    *error = "--animate with -d is not supported (each frame is a separate build)";
    return false;
  }
  // Every file written must be a file of its own and none of those read by name: -d x.stl next
  // to -o x.stl replaced the mesh by the depfile, -o on the script or -p file replaced them.
  std::vector<std::pair<std::string, std::string>> named;  // (file key, what it is)
  named.push_back({FileKey(o->input), "the input model"});
  if (!o->paramFile.empty()) named.push_back({FileKey(o->paramFile), "the -p parameter file"});
  std::vector<std::string> written = o->outputs;
  if (!o->depfile.empty()) written.push_back(o->depfile);
  for (size_t i = 0; i < written.size(); ++i) {
    if (written[i] == "-") continue;  // stdout
    const std::string what = i < o->outputs.size() ? "-o" : "-d";
    const std::string key = FileKey(written[i]);
    for (const auto& [other, name] : named)
      if (other == key) {
        *error = what + " '" + written[i] + "' is " + name;
        return false;
      }
    named.push_back({key, "the same file as an earlier -o or -d"});
  }
  return true;
}

namespace {
int RunParsed(const ModelOptions& options);

// "out.png" -> "out00007.png" (OpenSCAD's frame names: the number before the extension).
std::string FramePath(const std::string& path, int frame) {
  char num[16];
  std::snprintf(num, sizeof num, "%05d", frame);
  size_t slash = path.find_last_of('/'), dot = path.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash) || dot == 0 ||
      (slash != std::string::npos && dot == slash + 1))
    return path + num;
  return path.substr(0, dot) + num + path.substr(dot);
}
}  // namespace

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
  if (options.info) {  // OpenSCAD's --info: what the build is made of, then exit
    std::printf("bspcsg version: %s\n", BSPCSG_VERSION);
#if defined(__clang__)
    std::printf("Compiler: clang %s %zubit\n", __clang_version__, sizeof(void*) * 8);
#elif defined(__GNUC__)
    std::printf("Compiler: GCC \"%s\" %zubit\n", __VERSION__, sizeof(void*) * 8);
#endif
    std::printf("Language: OpenSCAD 2021.01 semantics (grammar/README.md)\n");
    std::printf("Geometry: exact BSP kernel (runtime/), 2D through Clipper 1\n");
    std::printf("Hardware threads: %u\n", std::thread::hardware_concurrency());
    return 0;
  }
  if (options.animate == 0) return RunParsed(options);
  // --animate N: N runs with $t = i/N, each output named with its frame number; the worst exit
  // code wins and every frame is attempted.
  int worst = 0;
  for (int i = 0; i < options.animate; ++i) {
    ModelOptions frame = options;
    char t[40];
    std::snprintf(t, sizeof t, "$t=%.17g", double(i) / options.animate);
    frame.defines.insert(frame.defines.begin(), t);
    for (std::string& out : frame.outputs)
      if (out != "-") out = FramePath(out, i);
    worst = std::max(worst, RunParsed(frame));
  }
  return worst;
}

namespace {
int RunParsed(const ModelOptions& options) {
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
  // The bar counts from here: parsing and evaluation are part of the wait.
  ProgressBar progress = ProgressBar::OnStream(stderr, options.quiet);
  bool anyCsg = false, anyMesh = false;
  for (const std::string& out : options.outputs) {
    bool csg = OutputFormat(out, options.exportFormat) == backend::Format::kCsg;
    anyCsg |= csg;
    anyMesh |= !csg;
  }
  eval::EvalOptions eo;
  std::string paramFileRead;
  if (!options.paramFile.empty()) {  // first, so that -D overrides a set's value
    std::string error;
    if (!ParameterSetDefines(options.paramFile, options.paramSet, sources, *file, &eo.defines,
                             &error)) {
      std::fprintf(stderr, "%s\n", error.c_str());
      return 1;
    }
    std::error_code ec;
    paramFileRead = std::filesystem::weakly_canonical(options.paramFile, ec).string();
    if (ec) paramFileRead = options.paramFile;
  }
  // Diagnostics name each define's text: the parameter set's entries, --animate's $t, then
  // the -D options counted from 1 as given.
  eo.defineSources.assign(eo.defines.size(), "<parameter set '" + options.paramSet + "'>");
  for (size_t i = 0, k = 0; i < options.defines.size(); ++i)
    eo.defineSources.push_back(options.animate > 0 && i == 0
                                   ? std::string("<--animate $t>")
                                   : "<command line -D " + std::to_string(++k) + ">");
  eo.defines.insert(eo.defines.end(), options.defines.begin(), options.defines.end());
  eo.quiet = options.quiet;
  // OpenSCAD sets $preview only for previews; exports (mesh) render with $preview = false.
  // Its .csg export and plain runs evaluate as a preview.
  eo.preview = !anyMesh;
  // OpenSCAD's render-time warnings (2D/3D mixing) come with mesh exports, as from its render.
  eo.renderWarnings = anyMesh;
  eo.checkParameters = options.checkParameters;
  eo.checkParameterRanges = options.checkParameterRanges;
  eo.makeCommand = options.makeCommand;
  eval::EvalResult result = eval::Evaluate(sources, diags, *file, eo);
  if (!result.ok) return 1;
  if (options.hardWarnings && diags.WarningCount() > 0) {
    std::fprintf(stderr, "%s: error: --hardwarnings: a warning is an error; nothing written\n",
                 options.input.c_str());
    return 1;
  }
  const eval::Node* root = result.dag.Root();
  // .csg next to mesh outputs: the .csg is the preview's tree, as in a run with that -o alone.
  // The second evaluation is silent (its ECHOs and warnings repeat the first one's); its
  // errors ($preview-dependent ones) are reported.
  eval::EvalResult preview;
  const eval::Node* csgRoot = anyMesh ? nullptr : root;
  if (anyCsg && anyMesh) {
    front::Diagnostics previewDiags(&sources);
    previewDiags.SetQuiet(true);
    eval::EvalOptions po = eo;
    po.preview = true;
    po.quiet = true;
    preview = eval::Evaluate(sources, previewDiags, *file, po);
    if (!preview.ok) {
      for (const auto& d : previewDiags.All())
        if (d.severity == front::Severity::kError)
          std::fputs(previewDiags.Format(d).c_str(), stderr);
      return 1;
    }
    csgRoot = preview.dag.Root();
  }
  if (options.dumpCsg) std::fputs(eval::DumpCsg(*root).c_str(), stdout);
  if (options.dumpDag) std::fputs(eval::DumpDag(*root).c_str(), stdout);
  if (options.outputs.empty()) return 0;
  int rc = WriteOutputs(csgRoot, anyMesh ? root : nullptr, options, diags, &progress);
  if (rc != 0 || options.depfile.empty()) return rc;
  // One rule for every output (make treats them as built together), each file read once.
  std::vector<std::string> deps = result.filesRead;
  if (!paramFileRead.empty()) deps.push_back(paramFileRead);
  for (const std::string& f : preview.filesRead)
    if (std::find(deps.begin(), deps.end(), f) == deps.end()) deps.push_back(f);
  std::string dep;
  for (const std::string& out : options.outputs) dep += (dep.empty() ? "" : " ") + EscapeDep(out);
  dep += ":";
  for (const std::string& f : deps) dep += " \\\n  " + EscapeDep(f);
  dep += "\n";
  std::string problem;
  if (!io::WriteFileAtomically(options.depfile, dep, &problem)) {
    std::fprintf(stderr, "%s: error: %s\n", options.depfile.c_str(), problem.c_str());
    return 1;
  }
  return 0;
}

}  // namespace

}  // namespace bspcsg::cli
