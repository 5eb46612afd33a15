// fixture_writer.cpp — writes the backend outputs that the CTest node checks validate and
// decode (usage: backend_fixture_writer OUTDIR). Exits non-zero if any writer fails.
#include <cstdio>
#include <filesystem>
#include <string>

#include "backend.h"
#include "test_meshes.h"

using namespace bspcsg;
using namespace bspcsg::backend;

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: backend_fixture_writer OUTDIR\n");
    return 2;
  }
  const std::string dir = argv[1];
  std::filesystem::create_directories(dir);
  int failures = 0;
  auto check = [&](bool ok, const std::string& error) {
    if (!ok) {
      std::fprintf(stderr, "%s\n", error.c_str());
      ++failures;
    }
  };
  struct Named {
    const char* name;
    TriMesh mesh;
  };
  const Named meshes[] = {{"cube", testing::TwoMaterialCube()},
                          {"cube_alpha", testing::TwoMaterialCube(10, 0.5f)},
                          {"tetra", testing::Tetra()},
                          {"big", testing::GridSlab(testing::kBigGrid)},
                          {"empty", TriMesh{}}};
  std::string error;
  for (const Named& m : meshes) {
    GltfOptions plain;
    check(WriteGltf(m.mesh, plain, dir + "/" + m.name + ".glb", &error), error);
    check(WriteGltf(m.mesh, plain, dir + "/" + m.name + ".gltf", &error), error);
    GltfOptions draco;
    draco.draco = true;
    check(WriteGltf(m.mesh, draco, dir + "/" + m.name + "_draco.glb", &error), error);
    check(WriteGltf(m.mesh, draco, dir + "/" + m.name + "_draco.gltf", &error), error);
    draco.normals = false;
    check(WriteGltf(m.mesh, draco, dir + "/" + m.name + "_draco_nonormals.glb", &error), error);
    DracoOptions drc;
    check(WriteDraco(m.mesh, drc, dir + "/" + m.name + ".drc", &error), error);
    drc.normals = true;
    check(WriteDraco(m.mesh, drc, dir + "/" + m.name + "_normals.drc", &error), error);
  }
  std::printf("%d failures\n", failures);
  return failures == 0 ? 0 : 1;
}
