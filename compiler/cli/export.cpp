// cli/export.cpp — ExportGeometry: fold the DAG (fold.h), then write the output file through
// the mesh writers (io/) or the back ends (backend/). Every write is atomic.
#include "export.h"

#include <cstdio>

#include "backend/backend.h"
#include "fold.h"
#include "io/mesh_io.h"

namespace bspcsg::cli {

int ExportGeometry(const eval::Dag& dag, const ModelOptions& options, front::Diagnostics& diags) {
  std::optional<backend::Format> format = options.exportFormat.empty()
                                              ? backend::FormatFromPath(options.output)
                                              : backend::FormatFromName(options.exportFormat);
  if (!format) {
    diags.Error(front::SourceLoc{}, "unknown export format for '" + options.output + "'");
    return 2;
  }
  if (!dag.Root()) {
    diags.Error(front::SourceLoc{}, "nothing to export");
    return 1;
  }
  FoldResult r = FoldDag(*dag.Root());
  if (!r.error.empty()) {
    if (r.error.find(": error: ") != std::string::npos) {
      std::fprintf(stderr, "%s\n", r.error.c_str());  // already names its file
    } else {
      diags.Error(r.errorLoc, r.error);
    }
    return 1;
  }
  if (r.dim == 0) {
    diags.Error(front::SourceLoc{}, "the top-level object is empty; nothing to export");
    return 1;
  }
  if (options.stats) {
    const FoldStats& s = r.stats;
    const KernelStats& k = s.kernel;
    double reduced = s.sizes.treeSize ? 100.0 * (1.0 - double(s.sizes.collapsedSize) /
                                                          double(s.sizes.treeSize))
                                      : 0.0;
    std::fprintf(stderr,
                 "stats: grid step %g, %zu leaves, %zu booleans\n"
                 "stats: BSP uncollapsed %llu, collapsed %llu (%.1f%% reduced), height %u\n"
                 "stats: LP calls %llu (witness %llu, solves %llu), pruned %llu, uncertified %llu\n"
                 "stats: output %zu triangles, %zu vertices\n"
                 "stats: time lower %.3fs, build %.3fs, merge %.3fs, boundary %.3fs, mesh %.3fs\n",
                 s.gridStep, s.leaves, s.booleans, (unsigned long long)s.sizes.treeSize,
                 (unsigned long long)s.sizes.collapsedSize, reduced, s.sizes.height,
                 (unsigned long long)k.lpCalls, (unsigned long long)k.lpWitnessHits,
                 (unsigned long long)k.lpSolves, (unsigned long long)k.prunedRegions,
                 (unsigned long long)k.uncertified, r.mesh.triangles.size(),
                 r.mesh.vertices.size(), s.secondsLower, k.secondsBuild, k.secondsMerge,
                 k.secondsBoundary, k.secondsMesh);
  }
  std::string error;
  bool ok;
  if (backend::IsBackendFormat(*format)) {
    backend::ExportOptions eo;
    eo.gltf.draco = options.draco;
    eo.gltf.dracoOptions.positionBits = options.dracoBits;
    eo.draco.positionBits = options.dracoBits;
    if (!options.camera.empty()) {
      backend::Camera cam;
      if (!backend::ParseCamera(options.camera, &cam, &error)) {
        diags.Error(front::SourceLoc{}, "--camera: " + error);
        return 2;
      }
      eo.render.camera = cam;
    }
    if (!options.imgsize.empty() &&
        !backend::ParseImageSize(options.imgsize, &eo.render.width, &eo.render.height, &error)) {
      diags.Error(front::SourceLoc{}, "--imgsize: " + error);
      return 2;
    }
    ok = backend::WriteBackendFormat(r.mesh, *format, eo, options.output, &error);
  } else {
    ok = io::WriteMesh(options.output, r.mesh, &error);
  }
  if (!ok) {
    diags.Error(front::SourceLoc{}, error);
    return 1;
  }
  return 0;
}

}  // namespace bspcsg::cli
