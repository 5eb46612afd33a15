// cli/export.cpp — WriteOutputs: fold the DAG once (fold.h), then write each -o: .csg text, mesh
// files through io/ and the back ends (backend/), a 2D top-level object as .svg/.dxf, `-o -` to
// stdout. Every write is atomic (io/atomic_file.h).
#include "export.h"

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <functional>

#include "fold.h"
#include "io/atomic_file.h"
#include "io/mesh_io.h"

namespace bspcsg::cli {

namespace {

// Messages from io/ and the kernel already name their file ("x.stl: error: ..."); others get
// the diagnostics' "error: " prefix.
void ReportError(front::Diagnostics& diags, const std::string& message) {
  if (message.find(": error: ") != std::string::npos) {
    std::fprintf(stderr, "%s\n", message.c_str());
  } else {
    diags.Error(front::SourceLoc{}, message);
  }
}

void PrintStats(const FoldResult& r) {
  const FoldStats& s = r.stats;
  const KernelStats& k = s.kernel;
  double reduced = s.sizes.treeSize
                       ? 100.0 * (1.0 - double(s.sizes.collapsedSize) / double(s.sizes.treeSize))
                       : 0.0;
  std::fprintf(stderr,
               "stats: grid step %g, %zu leaves, %zu booleans (%llu of separated operands, "
               "%zu parts in the output's n-ary one)\n"
               "stats: BSP uncollapsed %llu, collapsed %llu (%.1f%% reduced), height %u\n"
               "stats: LP calls %llu (witness %llu, solves %llu), pruned %llu, uncertified %llu\n"
               "stats: output %zu triangles, %zu vertices\n"
               "stats: time lower %.3fs, build %.3fs, merge %.3fs, boundary %.3fs, mesh %.3fs\n"
               "stats: %zu tasks (%zu instances as exact grid images), task time %.3fs, critical "
               "path %.3fs, fold %.3fs\n",
               s.gridStep, s.leaves, s.booleans, (unsigned long long)k.separatedBooleans,
               s.naryParts, (unsigned long long)s.sizes.treeSize,
               (unsigned long long)s.sizes.collapsedSize, reduced, s.sizes.height,
               (unsigned long long)k.lpCalls, (unsigned long long)k.lpWitnessHits,
               (unsigned long long)k.lpSolves, (unsigned long long)k.prunedRegions,
               (unsigned long long)k.uncertified, r.mesh.triangles.size(), r.mesh.vertices.size(),
               s.secondsLower, k.secondsBuild, k.secondsMerge, k.secondsBoundary, k.secondsMesh,
               s.tasks, s.transformReuses, s.secondsTasks, s.secondsCriticalPath, s.secondsFold);
}

// The back ends' options from the command line (--camera and --imgsize were checked when the
// options were parsed).
backend::ExportOptions BackendOptions(const ModelOptions& options) {
  backend::ExportOptions eo;
  eo.gltf.draco = options.draco;
  eo.gltf.dracoOptions.positionBits = options.dracoBits;
  eo.draco.positionBits = options.dracoBits;
  std::string ignored;
  if (!options.camera.empty()) {
    backend::Camera cam;
    if (backend::ParseCamera(options.camera, &cam, &ignored)) eo.render.camera = cam;
  }
  if (!options.imgsize.empty())
    backend::ParseImageSize(options.imgsize, &eo.render.width, &eo.render.height, &ignored);
  eo.render.viewAll = options.viewAll;
  eo.render.autoCenter = options.autoCenter;
  eo.render.orthographic = options.orthographic;
  eo.render.edges = options.edges;
  if (!options.colorScheme.empty()) backend::ApplyColorScheme(options.colorScheme, &eo.render);
  return eo;
}

// Writes one mesh output in `format` (whatever the path's extension, for --export-format).
bool WriteMeshOutput(const TriMesh& mesh, backend::Format format, const std::string& path,
                     const backend::ExportOptions& eo, std::string* error) {
  if (backend::IsBackendFormat(format))
    return backend::WriteBackendFormat(mesh, format, eo, path, error);
  // io/ encodes by extension: name the format with its canonical one.
  std::string bytes;
  if (!io::EncodeMesh("output." + std::string(backend::FormatName(format)), mesh, &bytes, error))
    return false;
  std::string problem;
  if (!io::WriteFileAtomically(path, bytes, &problem)) {
    *error = path + ": error: " + problem;
    return false;
  }
  return true;
}

// Writes one output (any format) to `path`.
bool WriteOne(const std::string& path, backend::Format format, const FoldResult& folded,
              const std::vector<backend::Outline2>& outlines, const std::string& csgText,
              const backend::ExportOptions& eo, std::string* error) {
  if (format == backend::Format::kCsg) {
    std::string problem;
    if (io::WriteFileAtomically(path, csgText, &problem)) return true;
    *error = path + ": error: " + problem;
    return false;
  }
  if (backend::Is2dFormat(format) != (folded.dim == 2)) {
    // OpenSCAD refuses these too ("Current top level object is not a 2D/3D object").
    *error = folded.dim == 2
                 ? path + ": error: the top-level object is 2D: write it as .svg or .dxf, or "
                          "extrude it (linear_extrude, rotate_extrude) to write a mesh"
                 : path + ": error: the top-level object is 3D: .svg and .dxf take a 2D object "
                          "(projection() makes one)";
    return false;
  }
  if (folded.dim == 2)
    return format == backend::Format::kSvg ? backend::WriteSvg(outlines, path, error)
                                           : backend::WriteDxf(outlines, path, error);
  return WriteMeshOutput(folded.mesh, format, path, eo, error);
}

// `-o -` (as OpenSCAD): the output is made in a temporary file and copied to stdout, so a
// failed write puts nothing there. A .gltf names a separate .bin, so it cannot go to stdout.
bool WriteToStdout(backend::Format format, std::string* error,
                   const std::function<bool(const std::string&, std::string*)>& write) {
  if (format == backend::Format::kGltf) {
    *error = "-: error: a .gltf names a separate .bin file; write .glb to stdout";
    return false;
  }
  const char* dir = std::getenv("TMPDIR");
  std::string tmpl = std::string(dir && *dir ? dir : "/tmp") + "/bspcsg-stdout-XXXXXX";
  int fd = ::mkstemp(tmpl.data());
  if (fd < 0) {
    *error = "-: error: cannot create a temporary file in " + tmpl.substr(0, tmpl.rfind('/'));
    return false;
  }
  ::close(fd);
  bool ok = write(tmpl, error);
  if (ok) {
    std::string bytes;
    std::FILE* f = std::fopen(tmpl.c_str(), "rb");
    char buf[1 << 16];
    size_t n;
    while (f && (n = std::fread(buf, 1, sizeof buf, f)) > 0) bytes.append(buf, n);
    if (f) std::fclose(f);
    ok = f && std::fwrite(bytes.data(), 1, bytes.size(), stdout) == bytes.size() &&
         std::fflush(stdout) == 0;
    if (!ok) *error = "-: error: cannot write to stdout";
  } else {
    for (size_t at; (at = error->find(tmpl)) != std::string::npos;)
      error->replace(at, tmpl.size(), "-");
  }
  std::remove(tmpl.c_str());
  return ok;
}

}  // namespace

std::optional<backend::Format> OutputFormat(const std::string& path,
                                            const std::string& exportFormat) {
  std::optional<backend::Format> f =
      exportFormat.empty() ? backend::FormatFromPath(path) : backend::FormatFromName(exportFormat);
  if (f == backend::Format::kEcho) return std::nullopt;
  return f;
}

int WriteOutputs(const eval::Node* csgRoot, const eval::Node* meshRoot, const ModelOptions& options,
                 front::Diagnostics& diags, ProgressBar* progress) {
  std::vector<backend::Format> formats;
  bool anyMesh = false;
  for (const std::string& path : options.outputs) {
    formats.push_back(*OutputFormat(path, options.exportFormat));  // checked by the parser
    anyMesh |= formats.back() != backend::Format::kCsg;
  }
  FoldResult folded;
  auto scriptError = [&](const std::string& message) {  // no location: name the script
    std::fprintf(stderr, "%s: error: %s\n", options.input.c_str(), message.c_str());
    return 1;
  };
  if (anyMesh) {
    if (!meshRoot) return scriptError("nothing to export (no 3D geometry at the top level)");
    FoldOptions fo;
    fo.jobs = FoldJobs(options.jobs);
    fo.treeSizes = options.stats;
    if (progress)
      fo.progress = [progress](size_t done, size_t total) { progress->Update(done, total); };
    folded = FoldDag(*meshRoot, fo);
    if (progress) progress->Finish();  // before any message on the same terminal
    if (!folded.error.empty()) {
      if (folded.error.find(": error: ") != std::string::npos) {
        // A file's own error (an imported mesh): first as it is, then where it was imported.
        std::fprintf(stderr, "%s\n", folded.error.c_str());
        if (folded.errorLoc.Valid()) diags.Note(folded.errorLoc, "imported here");
      } else if (folded.errorLoc.Valid()) {
        diags.Error(folded.errorLoc, folded.error);
      } else {
        return scriptError(folded.error);
      }
      return 1;
    }
    for (const auto& [loc, message] : folded.warnings) {
      if (loc.Valid()) diags.Warning(loc, message);
      else std::fprintf(stderr, "%s: warning: %s\n", options.input.c_str(), message.c_str());
    }
    if (options.hardWarnings && !folded.warnings.empty())
      return scriptError("--hardwarnings: a warning is an error; nothing written");
    if (folded.dim == 0) return scriptError("the top-level object is empty; nothing to export");
    if (options.stats && folded.dim == 2) {
      size_t vertices = 0;
      for (const geom::Outline2d& o : folded.shape.outlines) vertices += o.vertices.size();
      std::fprintf(stderr, "stats: 2D: %zu outlines, %zu vertices, time %.3fs\n",
                   folded.shape.outlines.size(), vertices, folded.stats.secondsLower);
    }
  }
  if (anyMesh && folded.dim == 3) {
    if (options.stats) PrintStats(folded);
    // The kernel promises a closed, consistently oriented 2-manifold; say so when it is not
    // (the files are still written: the best result there is; the counts help a report).
    if (EdgeReport edges = CheckEdges(folded.mesh); !edges.ClosedManifold())
      std::fprintf(stderr,
                   "%s: warning: internal: the result is not a closed 2-manifold (%zu boundary, "
                   "%zu non-manifold, %zu misoriented edges, %zu degenerate triangles)\n",
                   options.input.c_str(), edges.boundaryEdges, edges.nonManifoldEdges,
                   edges.misorientedEdges, edges.degenerateTriangles);
  }
  std::string csgText = csgRoot ? eval::DumpCsg(*csgRoot) : std::string();
  backend::ExportOptions eo = BackendOptions(options);
  std::vector<backend::Outline2> outlines;  // a 2D top level, once for every .svg/.dxf
  for (const geom::Outline2d& o : folded.shape.outlines) {
    outlines.emplace_back();
    for (const geom::Vec2& v : o.vertices) outlines.back().push_back({v[0], v[1]});
  }
  int rc = 0;
  for (size_t i = 0; i < options.outputs.size(); ++i) {
    std::string error;
    auto write = [&](const std::string& path, std::string* err) {
      return WriteOne(path, formats[i], folded, outlines, csgText, eo, err);
    };
    bool ok = options.outputs[i] == "-" ? WriteToStdout(formats[i], &error, write)
                                         : write(options.outputs[i], &error);
    if (!ok) {
      ReportError(diags, error);
      rc = 1;
    }
  }
  return rc;
}

}  // namespace bspcsg::cli
