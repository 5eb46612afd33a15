// cli/build_cmd.cpp — `bspcsg build A.bspcsg B.scad ... --out-dir DIR [--format glb] [options]`:
// batch mode for CI. Each model is compiled as `bspcsg MODEL -o DIR/NAME.FORMAT [options]`;
// every model is attempted, the exit code is the worst one (0 ok, 1 a model failed, 2 usage).
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "commands.h"

namespace bspcsg::cli {

int RunBuild(const std::vector<std::string>& args) {
  std::vector<std::string> models, passthrough;
  std::string outDir, format = "glb";
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto value = [&](std::string* out) {
      size_t eq = a.find('=');
      if (eq != std::string::npos) {
        *out = a.substr(eq + 1);
        return true;
      }
      if (i + 1 >= args.size()) return false;
      *out = args[++i];
      return true;
    };
    if (a.rfind("--out-dir", 0) == 0) {
      if (!value(&outDir))
        return std::fprintf(stderr, "bspcsg build: --out-dir needs a value\n"), 2;
    } else if (a.rfind("--format", 0) == 0) {
      if (!value(&format)) return std::fprintf(stderr, "bspcsg build: --format needs a value\n"), 2;
    } else if (a.rfind("-o", 0) == 0) {
      std::fprintf(stderr,
                   "bspcsg build: error: no -o here: each model is written to "
                   "DIR/NAME.FORMAT (--out-dir, --format)\n");
      return 2;
    } else if (a.rfind("-d", 0) == 0 && a.rfind("--", 0) != 0) {
      std::fprintf(stderr,
                   "bspcsg build: error: no -d here: one depfile would be overwritten by every "
                   "model (build each with `bspcsg MODEL -o OUT -d OUT.d`)\n");
      return 2;
    } else if (a == "-D" || a == "-I" || a == "-j" || a == "-p" || a == "-P" ||
               a == "--draco-bits" || a == "--camera" || a == "--imgsize" || a == "--animate" ||
               a == "--projection" || a == "--view" || a == "--colorscheme") {
      if (i + 1 >= args.size())
        return std::fprintf(stderr, "bspcsg build: %s needs a value\n", a.c_str()), 2;
      passthrough.push_back(a);
      passthrough.push_back(args[++i]);
    } else if (!a.empty() && a[0] == '-') {
      passthrough.push_back(a);
    } else {
      models.push_back(a);
    }
  }
  if (models.empty() || outDir.empty()) {
    std::fprintf(
        stderr,
        "usage: bspcsg build MODEL... --out-dir DIR [--format glb|gltf|stl|off|obj|ply|3mf|amf|drc|png|svg|dxf]"
        " [model options]\n");
    return 2;
  }
  std::error_code ec;
  std::filesystem::create_directories(outDir, ec);
  if (ec) {
    std::fprintf(stderr, "bspcsg build: error: cannot create '%s': %s\n", outDir.c_str(),
                 ec.message().c_str());
    return 1;
  }
  int worst = 0, failed = 0;
  for (const std::string& m : models) {
    std::string out =
        (std::filesystem::path(outDir) / (std::filesystem::path(m).stem().string() + "." + format))
            .string();
    std::vector<std::string> a = {m, "-o", out};
    a.insert(a.end(), passthrough.begin(), passthrough.end());
    int rc = RunModel(a);
    if (rc != 0) ++failed;
    worst = std::max(worst, rc);
  }
  std::fprintf(stderr, "bspcsg build: %zu built, %d failed\n", models.size() - failed, failed);
  return worst;
}

}  // namespace bspcsg::cli
