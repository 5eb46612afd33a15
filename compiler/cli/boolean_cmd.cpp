// cli/boolean_cmd.cpp — `bspcsg boolean OP A B [C ...] -o OUT` (a boolean of mesh files through
// the exact kernel) and `bspcsg diff A B` (volumes of A−B and B−A as one JSON object).
//
// Exit codes (commands.h): 0 ok, 1 input error (one line naming the file), 2 usage error (with
// a usage line), 3 diff outside tolerance. The output file is written atomically: a failed run
// never leaves it behind (nor half written).
#include <chrono>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <string>
#include <vector>

#include "backend.h"
#include "bspcsg/kernel.h"
#include "commands.h"
#include "mesh_check.h"
#include "mesh_io.h"

namespace bspcsg::cli {
namespace {

constexpr const char* kBooleanUsage =
    "usage: bspcsg boolean union|intersection|difference|xor A B [C ...] -o OUT [--stats] "
    "[--heuristic fewest|balanced|axis] [--ascii-stl] [--ascii-ply]";
constexpr const char* kDiffUsage =
    "usage: bspcsg diff A B [--tolerance T] [--heuristic fewest|balanced|axis]";

// The default of `bspcsg diff --tolerance`: the relative symmetric difference that still counts
// as "the same solid" (the kernel is exact; only the final rounding to doubles differs).
constexpr double kDefaultTolerance = 1e-6;

int Usage(const char* usage, const std::string& message) {
  std::fprintf(stderr, "bspcsg: error: %s\n%s\n", message.c_str(), usage);
  return 2;
}

int InputError(const std::string& line) {
  std::fprintf(stderr, "%s\n", line.c_str());
  return 1;
}

double Seconds(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

bool ParseHeuristic(const std::string& s, Heuristic* h) {
  if (s == "fewest")
    *h = Heuristic::kFewestSplits;
  else if (s == "balanced")
    *h = Heuristic::kBalanced;
  else if (s == "axis")
    *h = Heuristic::kAxisBalanced;
  else
    return false;
  return true;
}

// Takes the value of an option given as "--name VALUE" or "--name=VALUE".
bool OptionValue(const std::vector<std::string>& args, size_t* i, const std::string& name,
                 std::string* value, bool* missing) {
  const std::string& a = args[*i];
  *missing = false;
  if (a == name) {
    if (*i + 1 >= args.size()) {
      *missing = true;
      return true;
    }
    *value = args[++*i];
    return true;
  }
  if (a.size() > name.size() && a.compare(0, name.size() + 1, name + "=") == 0) {
    *value = a.substr(name.size() + 1);
    return true;
  }
  return false;
}

struct Input {
  std::string path;
  PolyMesh mesh;
};

// Reads and validates every input; prints warnings; false after printing the error line.
bool ReadInputs(const std::vector<std::string>& paths, std::vector<Input>* inputs) {
  for (const std::string& path : paths) {
    Input in{path, {}};
    std::string error, warning;
    if (!io::ReadClosedMesh(path, &in.mesh, &error, &warning)) {
      InputError(error);
      return false;
    }
    if (!warning.empty()) std::fprintf(stderr, "%s\n", warning.c_str());
    inputs->push_back(std::move(in));
  }
  return true;
}

// Bounding box of the vertices the faces use (unreferenced vertices don't count).
Box BoundsOf(const std::vector<Input>& inputs) {
  Box box;
  for (const Input& in : inputs)
    for (const auto& f : in.mesh.faces)
      for (uint32_t v : f) box.Extend(in.mesh.vertices[v]);
  return box;
}

// Shortest round-trip decimal; JSON has no inf/nan, so those become null.
std::string JsonNumber(double v) {
  if (!std::isfinite(v)) return "null";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  // Prefer the shortest representation that reads back exactly.
  for (int digits = 1; digits <= 17; ++digits) {
    char shorter[32];
    std::snprintf(shorter, sizeof shorter, "%.*g", digits, v);
    if (std::strtod(shorter, nullptr) == v) return shorter;
  }
  return buf;
}

// Builds every input in one kernel; false after printing the error line.
bool BuildSolids(Kernel& kernel, const std::vector<Input>& inputs, std::vector<Solid>* solids) {
  for (size_t i = 0; i < inputs.size(); ++i) {
    Solid s;
    std::string message;
    Status st = kernel.FromMesh(inputs[i].mesh, uint32_t(i), &s, &message);
    if (st != Status::kOk) {
      InputError(inputs[i].path + ": error: " + (message.empty() ? ToString(st) : message));
      return false;
    }
    solids->push_back(s);
  }
  return true;
}

void PrintSizes(Kernel& kernel, const std::string& what, const Solid& s) {
  SolidSizes z = kernel.Sizes(s);
  double reduced = z.treeSize ? 100.0 * (1.0 - double(z.collapsedSize) / double(z.treeSize)) : 0;
  std::fprintf(stderr,
               "bspcsg: stats: %s: BSP %llu nodes uncollapsed, %llu collapsed (%.1f%% reduced), "
               "height %u\n",
               what.c_str(), static_cast<unsigned long long>(z.treeSize),
               static_cast<unsigned long long>(z.collapsedSize), reduced, z.height);
}

}  // namespace

int RunBoolean(const std::vector<std::string>& args) {
  std::string opName, outPath;
  std::vector<std::string> inputPaths;
  bool stats = false;
  KernelOptions kernelOptions;
  io::WriteOptions writeOptions;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    std::string value;
    bool missing = false;
    if (a == "-h" || a == "--help") {
      std::printf("%s\n", kBooleanUsage);
      return 0;
    } else if (OptionValue(args, &i, "-o", &value, &missing) ||
               OptionValue(args, &i, "--output", &value, &missing)) {
      if (missing) return Usage(kBooleanUsage, "option '" + a + "' needs a file name");
      if (!outPath.empty()) return Usage(kBooleanUsage, "more than one output file");
      outPath = value;
    } else if (OptionValue(args, &i, "--heuristic", &value, &missing)) {
      if (missing || !ParseHeuristic(value, &kernelOptions.heuristic))
        return Usage(kBooleanUsage, "--heuristic expects fewest, balanced or axis");
    } else if (a == "--stats") {
      stats = true;
    } else if (a == "--ascii-stl") {
      writeOptions.asciiStl = true;
    } else if (a == "--ascii-ply") {
      writeOptions.asciiPly = true;
    } else if (a.size() > 1 && a[0] == '-') {
      return Usage(kBooleanUsage, "unknown option '" + a + "'");
    } else if (opName.empty()) {
      opName = a;
    } else {
      inputPaths.push_back(a);
    }
  }
  Op op;
  if (opName.empty()) return Usage(kBooleanUsage, "missing operation");
  if (opName == "union")
    op = Op::kUnion;
  else if (opName == "intersection")
    op = Op::kIntersection;
  else if (opName == "difference")
    op = Op::kDifference;
  else if (opName == "xor")
    op = Op::kXor;
  else
    return Usage(kBooleanUsage, "unknown operation '" + opName +
                                    "' (expected union, intersection, difference or xor)");
  if (inputPaths.size() < 2)
    return Usage(kBooleanUsage, "'" + opName + "' needs at least two input files");
  if (outPath.empty()) return Usage(kBooleanUsage, "missing output file (-o OUT)");
  std::string error;
  // .3mf and .amf are the back end's writers; the other formats are io's.
  const std::optional<backend::Format> outFormat = backend::FormatFromPath(outPath);
  const bool viaBackend =
      outFormat == backend::Format::k3mf || outFormat == backend::Format::kAmf;
  if (!viaBackend && !io::CheckMeshExtension(outPath, &error)) {
    std::fprintf(stderr, "%s\n%s\n", error.c_str(), kBooleanUsage);
    return 2;
  }

  auto start = std::chrono::steady_clock::now();
  std::vector<Input> inputs;
  if (!ReadInputs(inputPaths, &inputs)) return 1;
  double tRead = Seconds(start);

  auto t0 = std::chrono::steady_clock::now();
  Kernel kernel(BoundsOf(inputs), kernelOptions);
  std::vector<Solid> solids;
  if (!BuildSolids(kernel, inputs, &solids)) return 1;

  t0 = std::chrono::steady_clock::now();
  // Union, intersection and xor: Kernel::BooleanN (balanced pairs where it cannot clip every
  // operand in turn). Difference is A − (B ∪ C ∪ …), the union in balanced pairwise rounds
  // (operands of each merge about the same size). The result is only meshed: its tree is
  // merged only for --stats' sizes (after the output is written, so --stats does not change
  // it) or ToMesh's fallback.
  auto unionOf = [&](std::vector<Solid> v) {
    while (v.size() > 1) {
      std::vector<Solid> next;
      for (size_t i = 0; i + 1 < v.size(); i += 2)
        next.push_back(kernel.Boolean(Op::kUnion, v[i], v[i + 1], ResultTree::kMerged));
      if (v.size() % 2) next.push_back(v.back());
      v.swap(next);
    }
    return v[0];
  };
  Solid result =
      op == Op::kDifference
          ? (solids.size() == 1
                 ? solids[0]
                 : kernel.Boolean(op, solids[0],
                                  unionOf(std::vector<Solid>(solids.begin() + 1, solids.end())),
                                  ResultTree::kOnDemand))
          : kernel.BooleanN(op, solids);

  t0 = std::chrono::steady_clock::now();
  TriMesh mesh = kernel.ToMesh(result);
  double tMesh = Seconds(t0);
  // The kernel promises a closed, consistently oriented 2-manifold; say so when it isn't
  // (the file is still written: it is the best result there is, and the counts help a report).
  EdgeReport edges = CheckEdges(mesh);
  if (!edges.ClosedManifold())
    std::fprintf(stderr,
                 "bspcsg: warning: internal: the result is not a closed 2-manifold (%zu boundary, "
                 "%zu non-manifold, %zu misoriented edges, %zu degenerate triangles)\n",
                 edges.boundaryEdges, edges.nonManifoldEdges, edges.misorientedEdges,
                 edges.degenerateTriangles);
  if (mesh.triangles.empty())
    std::fprintf(stderr, "bspcsg: warning: the result of '%s' is empty; %s has no triangles\n",
                 opName.c_str(), outPath.c_str());

  t0 = std::chrono::steady_clock::now();
  const bool written =
      viaBackend
          ? backend::WriteBackendFormat(mesh, *outFormat, backend::ExportOptions{}, outPath, &error)
          : io::WriteMesh(outPath, mesh, &error, writeOptions);
  if (!written) return InputError(error);
  double tWrite = Seconds(t0);

  if (stats) {
    for (size_t i = 0; i < inputs.size(); ++i)
      PrintSizes(kernel, "input " + inputs[i].path, solids[i]);
    PrintSizes(kernel, "result", result);
    const KernelStats& k = kernel.Stats();
    std::fprintf(
        stderr,
        "bspcsg: stats: kernel: %llu merge calls, %llu LP calls (%llu witness hits, "
        "%llu solves), %llu pruned regions, %llu uncertified, %llu exact fallbacks, "
        "%llu fragments, %llu trees built on demand, %zu distinct nodes, "
        "%zu planes, grid step 2^%d\n",
        static_cast<unsigned long long>(k.mergeCalls), static_cast<unsigned long long>(k.lpCalls),
        static_cast<unsigned long long>(k.lpWitnessHits),
        static_cast<unsigned long long>(k.lpSolves),
        static_cast<unsigned long long>(k.prunedRegions),
        static_cast<unsigned long long>(k.uncertified),
        static_cast<unsigned long long>(k.exactFallbacks),
        static_cast<unsigned long long>(k.fragments), static_cast<unsigned long long>(k.lazyTrees),
        kernel.DistinctNodes(), kernel.PlaneCount(), kernel.GridExponent());
    std::fprintf(stderr, "bspcsg: stats: output: %zu triangles, %zu vertices\n",
                 mesh.triangles.size(), mesh.vertices.size());
    std::fprintf(stderr,
                 "bspcsg: stats: time: read %.3f s, build %.3f s, merge %.3f s, boundary %.3f s, "
                 "mesh %.3f s, write %.3f s, total %.3f s\n",
                 tRead, k.secondsBuild, k.secondsMerge, k.secondsBoundary, tMesh, tWrite,
                 Seconds(start));
  }
  return 0;
}

int RunDiff(const std::vector<std::string>& args) {
  std::vector<std::string> inputPaths;
  double tolerance = kDefaultTolerance;
  KernelOptions kernelOptions;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    std::string value;
    bool missing = false;
    if (a == "-h" || a == "--help") {
      std::printf("%s\n", kDiffUsage);
      return 0;
    } else if (OptionValue(args, &i, "--tolerance", &value, &missing)) {
      char* end = nullptr;
      if (!missing) tolerance = std::strtod(value.c_str(), &end);
      if (missing || value.empty() || *end != '\0' || !(tolerance >= 0) ||
          !std::isfinite(tolerance))
        return Usage(kDiffUsage, "--tolerance expects a non-negative number");
    } else if (OptionValue(args, &i, "--heuristic", &value, &missing)) {
      if (missing || !ParseHeuristic(value, &kernelOptions.heuristic))
        return Usage(kDiffUsage, "--heuristic expects fewest, balanced or axis");
    } else if (a.size() > 1 && a[0] == '-') {
      return Usage(kDiffUsage, "unknown option '" + a + "'");
    } else {
      inputPaths.push_back(a);
    }
  }
  if (inputPaths.size() != 2) return Usage(kDiffUsage, "diff needs exactly two input files");
  std::vector<Input> inputs;
  if (!ReadInputs(inputPaths, &inputs)) return 1;

  Kernel kernel(BoundsOf(inputs), kernelOptions);
  std::vector<Solid> solids;
  if (!BuildSolids(kernel, inputs, &solids)) return 1;
  const Solid& a = solids[0];
  const Solid& b = solids[1];
  double va = SignedVolume(kernel.ToMesh(a));
  double vb = SignedVolume(kernel.ToMesh(b));
  // Only meshed: the differences' trees are never merged (ResultTree::kOnDemand).
  double amb = SignedVolume(
      kernel.ToMesh(kernel.Boolean(Op::kDifference, a, b, ResultTree::kOnDemand)));
  double bma = SignedVolume(
      kernel.ToMesh(kernel.Boolean(Op::kDifference, b, a, ResultTree::kOnDemand)));
  double sym = amb + bma;
  // A volume beyond the double range (coordinates near 1e308 cubed) compares nothing: an
  // error, not a difference (it read as "null" volumes, exit 3, and a warning about negative
  // volumes).
  for (int i = 0; i < 2; ++i)
    if (!std::isfinite(SignedVolume(Triangulate(inputs[size_t(i)].mesh))) ||
        !std::isfinite(i == 0 ? va : vb)) {
      std::fprintf(stderr,
                   "%s: error: the mesh's volume overflows a double (coordinates too large to "
                   "compare volumes)\n",
                   inputs[size_t(i)].path.c_str());
      return 1;
    }
  if (!std::isfinite(amb) || !std::isfinite(bma)) {
    std::fprintf(stderr, "bspcsg: error: the volume of A-B or B-A overflows a double "
                         "(coordinates too large to compare volumes)\n");
    return 1;
  }
  // Relative to A's volume; with an empty A only an empty difference counts as equal.
  double relative = va != 0 ? sym / std::fabs(va) : (sym == 0 ? 0 : HUGE_VAL);
  // A negative part is not a volume: the booleans failed (inputs that self-intersect after
  // snapping to the grid). Never call that a match.
  const double slack = tolerance * std::max(std::fabs(va), std::fabs(vb));
  bool valid = amb >= -slack && bma >= -slack;
  if (!valid)
    std::fprintf(stderr, "bspcsg: warning: A-B or B-A has negative volume; the inputs may "
                         "self-intersect once snapped to the grid\n");
  // Each solid against its own file: sub-grid slivers (vertices closer than a grid step, as in
  // any exact kernel's float output of curved booleans) cannot all be represented on the grid,
  // so the solid read can differ from the file; a file whose faces cross each other is read as
  // the space they wind around (overlapping shells: their union, less than the faces' signed
  // volume). Say by how much: the comparison is no better.
  double fileA = SignedVolume(Triangulate(inputs[0].mesh));
  double fileB = SignedVolume(Triangulate(inputs[1].mesh));
  double readErrA = fileA != 0 ? std::fabs(va - fileA) / std::fabs(fileA) : std::fabs(va);
  double readErrB = fileB != 0 ? std::fabs(vb - fileB) / std::fabs(fileB) : std::fabs(vb);
  for (int i = 0; i < 2; ++i) {
    double e = i == 0 ? readErrA : readErrB;
    if (e > 0.1 * tolerance)  // grid snapping alone moves volumes by ~1e-9: only what matters
      std::fprintf(stderr,
                   "bspcsg: warning: '%s' read onto the grid encloses %.3g relative %s than the "
                   "file (sub-grid slivers, or faces crossing each other); the comparison is "
                   "no more accurate than that\n",
                   inputs[i].path.c_str(), e,
                   (i == 0 ? va - fileA : vb - fileB) > 0 ? "more" : "less");
  }
  bool same = valid && std::fabs(relative) <= tolerance;
  std::printf(
      "{\"volume_a\":%s,\"volume_b\":%s,\"a_minus_b\":%s,\"b_minus_a\":%s,"
      "\"symmetric_difference\":%s,\"relative\":%s,\"tolerance\":%s,\"within_tolerance\":%s,"
      "\"read_error_a\":%s,\"read_error_b\":%s}\n",
      JsonNumber(va).c_str(), JsonNumber(vb).c_str(), JsonNumber(amb).c_str(),
      JsonNumber(bma).c_str(), JsonNumber(sym).c_str(), JsonNumber(relative).c_str(),
      JsonNumber(tolerance).c_str(), same ? "true" : "false", JsonNumber(readErrA).c_str(),
      JsonNumber(readErrB).c_str());
  return same ? 0 : 3;
}

}  // namespace bspcsg::cli
