// cli/model_options.h — the options of `bspcsg MODEL ...` and their parsing.
#pragma once
#include <string>
#include <vector>

namespace bspcsg::cli {

// Largest --animate frame count (each frame is a whole build).
inline constexpr int kMaxAnimateFrames = 100000;

struct ModelOptions {
  std::string input;                     // the script (.scad / .bspcsg)
  std::vector<std::string> outputs;      // -o FILE, repeatable (none: only run the script)
  std::string depfile;                   // -d FILE: make-style dependency list of `outputs`
  std::vector<std::string> defines;      // -D name=value (repeatable; value is an expression)
  std::vector<std::string> includeDirs;  // -I dir (repeatable)
  std::string paramFile, paramSet;       // -p FILE.json -P NAME: a customizer parameter set
  bool dumpCsg = false;                  // --dump-csg: the CSG tree (OpenSCAD .csg) to stdout
  bool dumpDag = false;                  // --dump-dag: each distinct DAG node once, to stdout
  bool quiet = false;                    // -q: no ECHO/warnings, errors only
  bool stats = false;                    // --stats: BSP sizes, LP counters, times to stderr
  int jobs = 0;                          // -j N (0: all cores), see FoldJobs
  std::string exportFormat;              // --export-format FMT (one -o only; else extensions)
  bool draco = false;                    // --draco: KHR_draco_mesh_compression in .glb/.gltf
  int dracoBits = 14;                    // --draco-bits N: position quantization
  std::string camera;                    // --camera=... (PNG)
  std::string imgsize;                   // --imgsize=W,H (PNG)
  bool viewAll = false, autoCenter = false;  // --viewall, --autocenter (PNG)
  bool orthographic = false;             // --projection=o (PNG)
  bool edges = false;                    // --view=edges (PNG)
  std::string colorScheme;               // --colorscheme=NAME (checked; empty: Cornfield)
  bool hardWarnings = false;             // --hardwarnings: a warning fails the build
  int animate = 0;                       // --animate N: N frames with $t = i/N (0: off)
  bool info = false;                     // --info: print build information and exit
  std::string makeCommand;               // -m CMD: make missing data files (OpenSCAD's -m)
  bool checkParameters = true;           // --check-parameters=BOOL (user module calls)
  bool checkParameterRanges = false;     // --check-parameter-ranges=BOOL (builtin sizes)
  std::string debug;                     // --debug=WHAT: taken, no debug output
};

// Parses the arguments of RunModel. On a usage error returns false with *error set.
bool ParseModelOptions(const std::vector<std::string>& args, ModelOptions* options,
                       std::string* error);

// The thread count for FoldOptions::jobs: `jobs`, or all cores for 0; at least 1.
int FoldJobs(int jobs);

}  // namespace bspcsg::cli
