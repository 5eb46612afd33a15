// backend_test.cpp — glTF/GLB, Draco and PNG back ends: structure read back with tinygltf and
// draco's own decoder, byte-identical reruns, PNG pixels decoded with stb_image, option parsing.
#define STB_IMAGE_IMPLEMENTATION
#define STB_IMAGE_STATIC
#include <stb_image.h>
#include <gtest/gtest.h>
#include <tiny_gltf.h>

#include <draco/compression/decode.h>

#include <cmath>
#include <cstring>
#include <nlohmann/json.hpp>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>

#include "backend.h"
#include "primitives.h"
#include "test_meshes.h"

namespace bspcsg::backend {
namespace {

namespace fs = std::filesystem;
using testing::GridSlab;
using testing::kBigGrid;
using testing::Tetra;
using testing::TwoMaterialCube;

// One scratch folder per test process (CTest runs test cases in parallel processes, and other
// runs may share /tmp), removed when the process ends.
struct ScratchDir {
  fs::path path = fs::temp_directory_path() / ("bspcsg_backend_test_" + std::to_string(getpid()));
  ~ScratchDir() {
    std::error_code ignored;
    fs::remove_all(path, ignored);
  }
};

std::string TempPath(const std::string& name) {
  static ScratchDir scratch;
  fs::create_directories(scratch.path);
  return (scratch.path / name).string();
}

std::string ReadAll(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream out;
  out << in.rdbuf();
  return out.str();
}

tinygltf::Model Load(const std::string& path) {
  tinygltf::TinyGLTF loader;
  tinygltf::Model model;
  std::string err, warn;
  const bool ok = path.ends_with(".glb") ? loader.LoadBinaryFromFile(&model, &err, &warn, path)
                                         : loader.LoadASCIIFromFile(&model, &err, &warn, path);
  EXPECT_TRUE(ok) << err;
  EXPECT_EQ(err, "");
  return model;
}

// ---- formats -----------------------------------------------------------------------------

TEST(BackendFormat, FromPathIsCaseInsensitive) {
  EXPECT_EQ(FormatFromPath("out/model.GLB"), Format::kGlb);
  EXPECT_EQ(FormatFromPath("a.b/model.gltf"), Format::kGltf);
  EXPECT_EQ(FormatFromPath("x.Stl"), Format::kStl);
  EXPECT_EQ(FormatFromPath("x.drc"), Format::kDrc);
  EXPECT_EQ(FormatFromPath("x.png"), Format::kPng);
  EXPECT_EQ(FormatFromPath("x.csg"), Format::kCsg);
  EXPECT_EQ(FormatFromPath("x.echo"), Format::kEcho);
}

TEST(BackendFormat, FromPathWithoutExtension) {
  EXPECT_EQ(FormatFromPath("model"), std::nullopt);
  EXPECT_EQ(FormatFromPath("dir.glb/model"), std::nullopt);
  EXPECT_EQ(FormatFromPath(".glb"), std::nullopt);
  EXPECT_EQ(FormatFromPath("x.draco"), std::nullopt);  // a name, not an extension
  EXPECT_EQ(FormatFromPath("x.3ds"), std::nullopt);
}

TEST(BackendFormat, FromName) {
  EXPECT_EQ(FormatFromName("glb"), Format::kGlb);
  EXPECT_EQ(FormatFromName("GLTF"), Format::kGltf);
  EXPECT_EQ(FormatFromName("binstl"), Format::kStl);
  EXPECT_EQ(FormatFromName("draco"), Format::kDrc);
  EXPECT_EQ(FormatFromName("off"), Format::kOff);
  EXPECT_EQ(FormatFromName("obj"), Format::kObj);
  EXPECT_EQ(FormatFromName("ply"), Format::kPly);
  EXPECT_EQ(FormatFromName("nope"), std::nullopt);
  EXPECT_EQ(FormatName(Format::kGlb), "glb");
  EXPECT_EQ(FormatName(Format::kStl), "stl");
}

TEST(BackendFormat, WriteBackendFormatIgnoresExtension) {
  const std::string path = TempPath("model.out");
  std::string error;
  ASSERT_TRUE(WriteBackendFormat(Tetra(), Format::kGlb, ExportOptions{}, path, &error)) << error;
  EXPECT_EQ(ReadAll(path).substr(0, 4), "glTF");
  ASSERT_TRUE(WriteBackendFormat(Tetra(), Format::kGltf, ExportOptions{}, path, &error)) << error;
  EXPECT_EQ(ReadAll(path).substr(0, 1), "{");
  EXPECT_TRUE(fs::exists(TempPath("model.bin")));
  EXPECT_FALSE(WriteBackendFormat(Tetra(), Format::kStl, ExportOptions{}, path, &error));
  EXPECT_EQ(error, "cannot write '" + path + "': format 'stl' is not written by the backend");
  EXPECT_TRUE(IsBackendFormat(Format::kPng));
  EXPECT_FALSE(IsBackendFormat(Format::kOff));
}

// ---- primitives --------------------------------------------------------------------------

TEST(BackendPrimitives, CubeSplitsVerticesPerFacePlane) {
  PrimitiveSet set;
  std::string error;
  ASSERT_TRUE(BuildPrimitives(TwoMaterialCube(), true, &set, &error)) << error;
  ASSERT_EQ(set.primitives.size(), 2u);
  EXPECT_EQ(set.primitives[0].material, 0u);  // sides come first in the mesh
  EXPECT_EQ(set.primitives[0].positions.size(), 16u);
  EXPECT_EQ(set.primitives[0].TriangleCount(), 8u);
  EXPECT_EQ(set.primitives[1].positions.size(), 8u);
  EXPECT_EQ(set.primitives[1].TriangleCount(), 4u);
  // Every triangle's vertices carry exactly that triangle's normal.
  for (const Primitive& prim : set.primitives) {
    for (size_t t = 0; t < prim.TriangleCount(); ++t) {
      const Float3& n = prim.normals[prim.indices[3 * t]];
      for (int k = 1; k < 3; ++k) EXPECT_EQ(prim.normals[prim.indices[3 * t + k]], n);
      EXPECT_FLOAT_EQ(std::fabs(n[0]) + std::fabs(n[1]) + std::fabs(n[2]), 1.0f);
    }
  }
}

TEST(BackendPrimitives, WithoutNormalsVerticesAreShared) {
  PrimitiveSet set;
  std::string error;
  ASSERT_TRUE(BuildPrimitives(TwoMaterialCube(), false, &set, &error)) << error;
  EXPECT_EQ(set.primitives[0].positions.size(), 8u);  // the sides touch all 8 corners
  EXPECT_EQ(set.primitives[1].positions.size(), 8u);
  EXPECT_TRUE(set.primitives[0].normals.empty());
}

TEST(BackendPrimitives, RejectsMaterialOutOfRange) {
  TriMesh mesh = TwoMaterialCube();
  mesh.triangleMaterial[5] = 7;
  PrimitiveSet set;
  std::string error;
  EXPECT_FALSE(BuildPrimitives(mesh, true, &set, &error));
  EXPECT_EQ(error, "triangle 5 uses material 7 of 2");
}

TEST(BackendPrimitives, RejectsNonFiniteVertex) {
  TriMesh mesh = Tetra();
  mesh.vertices[2][1] = std::nan("");
  PrimitiveSet set;
  std::string error;
  EXPECT_FALSE(BuildPrimitives(mesh, true, &set, &error));
  EXPECT_EQ(error, "vertex 2 is not finite or does not fit a float");
}

// ---- glTF --------------------------------------------------------------------------------

TEST(BackendGltf, CubeGlbStructure) {
  const std::string path = TempPath("cube.glb");
  std::string error;
  ASSERT_TRUE(WriteGltf(TwoMaterialCube(), GltfOptions{}, path, &error)) << error;
  const tinygltf::Model model = Load(path);
  EXPECT_EQ(model.asset.generator, "bspcsg 0.1.0");
  ASSERT_EQ(model.meshes.size(), 1u);
  ASSERT_EQ(model.meshes[0].primitives.size(), 2u);
  ASSERT_EQ(model.materials.size(), 2u);
  const auto& blue = model.materials[0].pbrMetallicRoughness.baseColorFactor;
  EXPECT_EQ(blue, (std::vector<double>{0.2, 0.4, 0.8, 1.0}));
  EXPECT_EQ(model.materials[0].alphaMode, "OPAQUE");
  const auto& sides = model.meshes[0].primitives[0];
  const auto& position = model.accessors[sides.attributes.at("POSITION")];
  EXPECT_EQ(position.count, 16u);
  EXPECT_EQ(position.minValues, (std::vector<double>{0, 0, 0}));
  EXPECT_EQ(position.maxValues, (std::vector<double>{10, 10, 10}));
  EXPECT_EQ(model.accessors[sides.attributes.at("NORMAL")].count, 16u);
  const auto& indices = model.accessors[sides.indices];
  EXPECT_EQ(indices.count, 24u);
  EXPECT_EQ(indices.componentType, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT);
  EXPECT_EQ(model.accessors[model.meshes[0].primitives[1].indices].count, 12u);
  ASSERT_EQ(model.nodes.size(), 1u);
  EXPECT_EQ(model.nodes[0].mesh, 0);
}

TEST(BackendGltf, TranslucentMaterialBlends) {
  const std::string path = TempPath("cube_alpha.glb");
  std::string error;
  ASSERT_TRUE(WriteGltf(TwoMaterialCube(10, 0.5f), GltfOptions{}, path, &error)) << error;
  const tinygltf::Model model = Load(path);
  EXPECT_EQ(model.materials[0].alphaMode, "BLEND");
  EXPECT_EQ(model.materials[0].pbrMetallicRoughness.baseColorFactor[3], 0.5);
  EXPECT_EQ(model.materials[1].alphaMode, "OPAQUE");
}

TEST(BackendGltf, ColorsAreClampedToUnitRange) {
  TriMesh mesh = Tetra();
  mesh.materials = {Color{1.5f, -0.25f, std::nanf(""), 2.0f}};
  const std::string path = TempPath("clamped.glb");
  std::string error;
  ASSERT_TRUE(WriteGltf(mesh, GltfOptions{}, path, &error)) << error;
  const tinygltf::Model model = Load(path);
  EXPECT_EQ(model.materials[0].pbrMetallicRoughness.baseColorFactor,
            (std::vector<double>{1.0, 0.0, 0.0, 1.0}));
  EXPECT_EQ(model.materials[0].alphaMode, "OPAQUE");
}

TEST(BackendGltf, TextGltfWritesRelativeBin) {
  const std::string path = TempPath("tetra model.gltf");
  std::string error;
  ASSERT_TRUE(WriteGltf(Tetra(), GltfOptions{}, path, &error)) << error;
  const std::string json = ReadAll(path);
  EXPECT_NE(json.find("\"uri\": \"tetra%20model.bin\""), std::string::npos) << json;
  EXPECT_EQ(json.find("data:"), std::string::npos);
  const tinygltf::Model model = Load(path);
  ASSERT_EQ(model.buffers.size(), 1u);
  EXPECT_EQ(model.buffers[0].data.size(), fs::file_size(TempPath("tetra model.bin")));
  ASSERT_EQ(model.meshes[0].primitives.size(), 1u);
  EXPECT_EQ(model.accessors[model.meshes[0].primitives[0].attributes.at("POSITION")].count, 12u);
  EXPECT_FALSE(fs::exists(path + ".tmp"));
}

TEST(BackendGltf, BigMeshUsesUint32Indices) {
  const std::string path = TempPath("big.glb");
  std::string error;
  ASSERT_TRUE(WriteGltf(GridSlab(kBigGrid), GltfOptions{}, path, &error)) << error;
  const tinygltf::Model model = Load(path);
  const auto& prim = model.meshes[0].primitives[0];
  EXPECT_GT(model.accessors[prim.attributes.at("POSITION")].count, 65535u);
  EXPECT_EQ(model.accessors[prim.indices].componentType, TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT);
  const size_t n = kBigGrid - 1;
  EXPECT_EQ(model.accessors[prim.indices].count, 3 * (4 * n * n + 8 * n));
}

TEST(BackendGltf, EmptyMeshHasNodeWithoutMesh) {
  const std::string path = TempPath("empty.glb");
  std::string error;
  ASSERT_TRUE(WriteGltf(TriMesh{}, GltfOptions{}, path, &error)) << error;
  const tinygltf::Model model = Load(path);
  EXPECT_EQ(model.meshes.size(), 0u);
  ASSERT_EQ(model.nodes.size(), 1u);
  EXPECT_EQ(model.nodes[0].mesh, -1);
  EXPECT_EQ(model.buffers.size(), 0u);
  ASSERT_EQ(model.scenes.size(), 1u);
  EXPECT_EQ(model.scenes[0].nodes, std::vector<int>{0});
}

TEST(BackendGltf, ByteIdenticalAcrossRuns) {
  for (const char* name : {"det.glb", "det.gltf", "det_draco.glb"}) {
    GltfOptions options;
    options.draco = std::string(name).find("draco") != std::string::npos;
    fs::create_directories(TempPath("run_a"));
    fs::create_directories(TempPath("run_b"));
    const std::string a = TempPath(std::string("run_a/") + name);
    const std::string b = TempPath(std::string("run_b/") + name);
    std::string error;
    ASSERT_TRUE(WriteGltf(TwoMaterialCube(), options, a, &error)) << error;
    ASSERT_TRUE(WriteGltf(TwoMaterialCube(), options, b, &error)) << error;
    const std::string bytesA = ReadAll(a);
    EXPECT_GT(bytesA.size(), 100u);
    EXPECT_EQ(bytesA, ReadAll(b)) << name;
    if (std::string(name).ends_with(".gltf")) {
      EXPECT_EQ(ReadAll(TempPath("run_a/det.bin")), ReadAll(TempPath("run_b/det.bin")));
    }
  }
}

TEST(BackendGltf, BadMeshLeavesNoFile) {
  TriMesh mesh = Tetra();
  mesh.triangles[1][2] = 99;
  const std::string path = TempPath("bad.glb");
  fs::remove(path);
  std::string error;
  EXPECT_FALSE(WriteGltf(mesh, GltfOptions{}, path, &error));
  EXPECT_EQ(error, "cannot write '" + path + "': triangle 1 uses vertex 99 of 4");
  EXPECT_FALSE(fs::exists(path));
  EXPECT_FALSE(fs::exists(path + ".tmp"));
}

TEST(BackendGltf, UnwritableFolderReportsError) {
  std::string error;
  EXPECT_FALSE(WriteGltf(Tetra(), GltfOptions{}, "/nonexistent-dir/x.glb", &error));
  EXPECT_EQ(error,
            "cannot write '/nonexistent-dir/x.glb': cannot create temporary file: No such file or "
            "directory");
}

// tinygltf 2.7's loader rejects accessors without a bufferView unless built with Draco, so the
// Draco GLB is read by hand: JSON chunk at 20, BIN chunk after it.
struct Glb {
  nlohmann::json json;
  std::string bin;
};

Glb ReadGlb(const std::string& path) {
  const std::string bytes = ReadAll(path);
  Glb glb;
  EXPECT_EQ(bytes.substr(0, 4), "glTF");
  uint32_t jsonLength = 0, binLength = 0;
  std::memcpy(&jsonLength, bytes.data() + 12, 4);
  glb.json = nlohmann::json::parse(bytes.substr(20, jsonLength));
  if (20 + jsonLength + 8 <= bytes.size()) {
    std::memcpy(&binLength, bytes.data() + 20 + jsonLength, 4);
    glb.bin = bytes.substr(28 + jsonLength, binLength);
  }
  return glb;
}

TEST(BackendGltf, DracoPrimitivesDescribeDecodedData) {
  const std::string path = TempPath("cube_draco.glb");
  GltfOptions options;
  options.draco = true;
  std::string error;
  ASSERT_TRUE(WriteGltf(TwoMaterialCube(), options, path, &error)) << error;
  const Glb glb = ReadGlb(path);
  const nlohmann::json& json = glb.json;
  const std::string ext = "KHR_draco_mesh_compression";
  EXPECT_EQ(json["extensionsRequired"], nlohmann::json::array({ext}));
  EXPECT_EQ(json["extensionsUsed"], nlohmann::json::array({ext}));
  ASSERT_EQ(json["meshes"][0]["primitives"].size(), 2u);
  size_t faces = 0;
  for (const auto& prim : json["meshes"][0]["primitives"]) {
    const auto& draco = prim["extensions"][ext];
    const auto& view = json["bufferViews"][draco["bufferView"].get<int>()];
    const auto& position = json["accessors"][prim["attributes"]["POSITION"].get<int>()];
    EXPECT_FALSE(position.contains("bufferView"));
    EXPECT_EQ(position["min"], nlohmann::json::array({0.0, 0.0, 0.0}));
    EXPECT_EQ(position["max"], nlohmann::json::array({10.0, 10.0, 10.0}));
    draco::DecoderBuffer buffer;
    buffer.Init(glb.bin.data() + view.value("byteOffset", 0), view["byteLength"].get<size_t>());
    auto decoded = draco::Decoder().DecodeMeshFromBuffer(&buffer);
    ASSERT_TRUE(decoded.ok());
    const auto& mesh = decoded.value();
    EXPECT_EQ(position["count"].get<size_t>(), mesh->num_points());
    EXPECT_EQ(json["accessors"][prim["indices"].get<int>()]["count"].get<size_t>(),
              3 * mesh->num_faces());
    EXPECT_NE(mesh->GetAttributeByUniqueId(draco["attributes"]["NORMAL"].get<int>()), nullptr);
    EXPECT_NE(mesh->GetAttributeByUniqueId(draco["attributes"]["POSITION"].get<int>()), nullptr);
    faces += mesh->num_faces();
  }
  EXPECT_EQ(faces, 12u);
}

// ---- Draco -------------------------------------------------------------------------------

std::unique_ptr<draco::Mesh> DecodeFile(const std::string& path) {
  const std::string bytes = ReadAll(path);
  draco::DecoderBuffer buffer;
  buffer.Init(bytes.data(), bytes.size());
  auto decoded = draco::Decoder().DecodeMeshFromBuffer(&buffer);
  EXPECT_TRUE(decoded.ok()) << decoded.status().error_msg_string();
  return decoded.ok() ? std::move(decoded).value() : nullptr;
}

TEST(BackendDraco, CubeDrcCounts) {
  const std::string path = TempPath("cube.drc");
  std::string error;
  ASSERT_TRUE(WriteDraco(TwoMaterialCube(), DracoOptions{}, path, &error)) << error;
  auto mesh = DecodeFile(path);
  ASSERT_NE(mesh, nullptr);
  EXPECT_EQ(mesh->num_points(), 8u);
  EXPECT_EQ(mesh->num_faces(), 12u);
  EXPECT_EQ(mesh->GetNamedAttribute(draco::GeometryAttribute::NORMAL), nullptr);
}

TEST(BackendDraco, EmptyMeshGivesEmptyDrc) {
  const std::string path = TempPath("empty.drc");
  std::string error;
  ASSERT_TRUE(WriteDraco(TriMesh{}, DracoOptions{}, path, &error)) << error;
  auto mesh = DecodeFile(path);
  ASSERT_NE(mesh, nullptr);
  EXPECT_EQ(mesh->num_points(), 0u);
  EXPECT_EQ(mesh->num_faces(), 0u);
}

TEST(BackendDraco, NormalsSplitVertices) {
  const std::string path = TempPath("cube_normals.drc");
  DracoOptions options;
  options.normals = true;
  std::string error;
  ASSERT_TRUE(WriteDraco(TwoMaterialCube(), options, path, &error)) << error;
  auto mesh = DecodeFile(path);
  ASSERT_NE(mesh, nullptr);
  EXPECT_EQ(mesh->num_points(), 24u);
  EXPECT_EQ(mesh->num_faces(), 12u);
  EXPECT_NE(mesh->GetNamedAttribute(draco::GeometryAttribute::NORMAL), nullptr);
}

TEST(BackendDraco, QuantizationBitsBoundTheError) {
  // 8 bits over a 10-unit cube: the grid step is 10/255, so corners stay within half a step.
  DracoOptions options;
  options.positionBits = 8;
  const std::string path = TempPath("cube8.drc");
  std::string error;
  ASSERT_TRUE(WriteDraco(TwoMaterialCube(), options, path, &error)) << error;
  auto mesh = DecodeFile(path);
  ASSERT_NE(mesh, nullptr);
  const auto* pos = mesh->GetNamedAttribute(draco::GeometryAttribute::POSITION);
  for (uint32_t i = 0; i < mesh->num_points(); ++i) {
    float p[3];
    ASSERT_TRUE((pos->ConvertValue<float, 3>(pos->mapped_index(draco::PointIndex(i)), p)));
    for (float c : p) EXPECT_LT(std::min(std::fabs(c), std::fabs(c - 10)), 10.0 / 255 / 2 + 1e-5);
  }
}

TEST(BackendDraco, RejectsBadBits) {
  DracoOptions options;
  options.positionBits = 31;
  std::string error;
  EXPECT_FALSE(WriteDraco(Tetra(), options, TempPath("bad.drc"), &error));
  EXPECT_EQ(error,
            "cannot write '" + TempPath("bad.drc") + "': --draco-bits must be 1..30, got 31");
}

TEST(BackendDraco, ByteIdenticalAcrossRuns) {
  std::string error;
  ASSERT_TRUE(WriteDraco(GridSlab(20), DracoOptions{}, TempPath("d1.drc"), &error)) << error;
  ASSERT_TRUE(WriteDraco(GridSlab(20), DracoOptions{}, TempPath("d2.drc"), &error)) << error;
  EXPECT_EQ(ReadAll(TempPath("d1.drc")), ReadAll(TempPath("d2.drc")));
}

// ---- PNG ---------------------------------------------------------------------------------

struct Image {
  int width = 0, height = 0;
  std::vector<uint8_t> rgb;
  std::array<int, 3> At(int x, int y) const {
    const size_t i = (static_cast<size_t>(y) * width + x) * 3;
    return {rgb[i], rgb[i + 1], rgb[i + 2]};
  }
};

Image Decode(const std::string& path) {
  Image image;
  int channels = 0;
  unsigned char* data = stbi_load(path.c_str(), &image.width, &image.height, &channels, 3);
  EXPECT_NE(data, nullptr) << path;
  if (data) {
    image.rgb.assign(data, data + static_cast<size_t>(image.width) * image.height * 3);
    stbi_image_free(data);
  }
  return image;
}

// The pixel is the material color times one shading factor (ambient + Lambert, <= 1).
void ExpectShadedColor(const std::array<int, 3>& pixel, const Color& color) {
  const double k = pixel[0] / (255.0 * color.r);
  EXPECT_GT(k, 0.2);
  EXPECT_LE(k, 1.0 + 0.5 / (255.0 * color.r));  // 8-bit rounding
  EXPECT_NEAR(pixel[1], 255.0 * color.g * k, 1.5);
  EXPECT_NEAR(pixel[2], 255.0 * color.b * k, 1.5);
}

TEST(BackendPng, DefaultViewCube) {
  const std::string path = TempPath("cube.png");
  std::string error;
  TriMesh cube = TwoMaterialCube();
  cube.materials = {Color{}, Color{}};  // all OpenSCAD yellow
  ASSERT_TRUE(RenderPng(cube, RenderOptions{}, path, &error)) << error;
  const Image image = Decode(path);
  ASSERT_EQ(image.width, 800);
  ASSERT_EQ(image.height, 600);
  const std::array<int, 3> background{255, 255, 229};
  for (auto [x, y] : {std::pair{0, 0}, {799, 0}, {0, 599}, {799, 599}, {5, 300}, {400, 3}}) {
    EXPECT_EQ(image.At(x, y), background) << x << "," << y;
  }
  // Auto-centered on the bounding box: the image center shows the cube, shaded yellow.
  ExpectShadedColor(image.At(400, 300), Color{});
  // Fitted like OpenSCAD's viewall: the cube spans a good part of the image, not all of it.
  int covered = 0;
  for (int x = 0; x < 800; ++x) covered += image.At(x, 300) != background;
  EXPECT_GT(covered, 200);
  EXPECT_LT(covered, 600);
}

// --colorscheme: OpenSCAD's Tomorrow scheme gives the background #f8f8f8 and, for faces at the
// default material, its face color #3e999f; a colored material keeps its own color.
TEST(BackendPng, ColorSchemeSetsBackgroundAndDefaultFaces) {
  RenderOptions options;
  options.width = 160, options.height = 120;
  ASSERT_TRUE(ApplyColorScheme("Tomorrow", &options));
  EXPECT_FALSE(ApplyColorScheme("tomorrow", &options));  // names as OpenSCAD spells them
  const std::string path = TempPath("scheme.png");
  std::string error;
  TriMesh cube = TwoMaterialCube();
  cube.materials = {Color{}, Color{}};
  ASSERT_TRUE(RenderPng(cube, options, path, &error)) << error;
  Image image = Decode(path);
  EXPECT_EQ(image.At(0, 0), (std::array<int, 3>{0xf8, 0xf8, 0xf8}));
  {  // shaded #3e999f: the shading factor from the largest channel, the others follow it
    const std::array<int, 3> p = image.At(80, 60);
    const double k = p[2] / double(0x9f);
    EXPECT_GT(k, 0.2);
    EXPECT_NEAR(p[0], 0x3e * k, 2.0);
    EXPECT_NEAR(p[1], 0x99 * k, 2.0);
  }
  cube.materials = {Color{1, 0, 0, 1}, Color{1, 0, 0, 1}};  // color("red"): kept
  ASSERT_TRUE(RenderPng(cube, options, path, &error)) << error;
  image = Decode(path);
  ExpectShadedColor(image.At(80, 60), Color{1, 0, 0, 1});
  RenderOptions cornfield;  // Cornfield is the defaults
  ASSERT_TRUE(ApplyColorScheme("Cornfield", &cornfield));
  EXPECT_EQ(cornfield.background, RenderOptions{}.background);
  EXPECT_EQ(cornfield.edgeColor, RenderOptions{}.edgeColor);
  EXPECT_FALSE(cornfield.defaultFace.has_value());
}

TEST(BackendPng, CameraInsideMeshClipsNearPlane) {
  // Eye at the cube's center looking at the y = 0 face (from inside): the four faces around the
  // eye cross the near plane and must be clipped, not smeared over the image.
  RenderOptions options;
  options.width = 40;
  options.height = 30;
  std::string error;
  Camera camera;
  ASSERT_TRUE(ParseCamera("5,5,5,5,0,5", &camera, &error)) << error;
  options.camera = camera;
  const std::string path = TempPath("inside.png");
  ASSERT_TRUE(RenderPng(TwoMaterialCube(), options, path, &error)) << error;
  const Image image = Decode(path);
  const double k = 0.2 + 1 / std::sqrt(3.0);  // face normal along the view axis
  const auto center = image.At(20, 15);
  EXPECT_NEAR(center[0], 255 * 0.2 * k, 1);
  EXPECT_NEAR(center[1], 255 * 0.4 * k, 1);
  EXPECT_NEAR(center[2], 255 * 0.8 * k, 1);
  // The face fills the view (half-height 5 tan 11.25° < 5): every pixel is that face.
  for (int y = 0; y < 30; ++y)
    for (int x = 0; x < 40; ++x) ASSERT_EQ(image.At(x, y), center) << x << "," << y;
}

TEST(BackendPng, FloorBehindCameraIsClipped) {
  // A floor from behind the eye to far ahead, seen from 1 unit above looking level: below the
  // horizon (the middle row) is floor, above is background. Unclipped, the vertices behind the
  // eye would project mirrored and the floor would not fill the lower half.
  TriMesh floor;
  floor.vertices = {{-100, -100, 0}, {100, -100, 0}, {100, 100, 0}, {-100, 100, 0}};
  floor.triangles = {{0, 1, 2}, {0, 2, 3}};
  RenderOptions options;
  options.width = 40;
  options.height = 30;
  std::string error;
  Camera camera;
  ASSERT_TRUE(ParseCamera("0,0,1,0,10,1", &camera, &error)) << error;
  options.camera = camera;
  const std::string path = TempPath("floor.png");
  ASSERT_TRUE(RenderPng(floor, options, path, &error)) << error;
  const Image image = Decode(path);
  const std::array<int, 3> background{255, 255, 229};
  for (int x = 0; x < 40; ++x) {
    EXPECT_EQ(image.At(x, 2), background) << x;
    EXPECT_NE(image.At(x, 27), background) << x;
    ExpectShadedColor(image.At(x, 27), Color{});
  }
}

TEST(BackendPng, OrthographicFitsSameAsPerspectiveCenter) {
  RenderOptions options;
  options.width = 100;
  options.height = 100;
  options.orthographic = true;
  std::string error;
  const std::string path = TempPath("ortho.png");
  TriMesh cube = TwoMaterialCube();
  cube.materials = {Color{}, Color{}};
  ASSERT_TRUE(RenderPng(cube, options, path, &error)) << error;
  const Image image = Decode(path);
  ExpectShadedColor(image.At(50, 50), Color{});
  EXPECT_EQ(image.At(0, 0), (std::array<int, 3>{255, 255, 229}));
}

TEST(BackendPng, VectorCameraFromAboveSeesTop) {
  RenderOptions options;
  options.width = 64;
  options.height = 48;
  std::string error;
  Camera camera;
  ASSERT_TRUE(ParseCamera("5,5,100,5,5,5", &camera, &error)) << error;
  options.camera = camera;
  const std::string path = TempPath("top.png");
  ASSERT_TRUE(RenderPng(TwoMaterialCube(), options, path, &error)) << error;
  const Image image = Decode(path);
  ASSERT_EQ(image.width, 64);
  ExpectShadedColor(image.At(32, 24), Color{0.8f, 0.1f, 0.1f, 1});
  EXPECT_EQ(image.At(0, 0), (std::array<int, 3>{255, 255, 229}));
}

TEST(BackendPng, GimbalCameraFromFrontSeesSide) {
  // $vpr = [90,0,0] looks along +y at the y = 0 face; distance 60 keeps the face larger than
  // the centre pixel but smaller than the image.
  RenderOptions options;
  options.width = 80;
  options.height = 60;
  std::string error;
  Camera camera;
  ASSERT_TRUE(ParseCamera("5,5,5,90,0,0,60", &camera, &error)) << error;
  options.camera = camera;
  const std::string path = TempPath("front.png");
  ASSERT_TRUE(RenderPng(TwoMaterialCube(), options, path, &error)) << error;
  const Image image = Decode(path);
  // Face normal is eye +z: shade = 0.2 + 1/sqrt(3).
  const double k = 0.2 + 1 / std::sqrt(3.0);
  const auto center = image.At(40, 30);
  EXPECT_NEAR(center[0], 255 * 0.2 * k, 1);
  EXPECT_NEAR(center[1], 255 * 0.4 * k, 1);
  EXPECT_NEAR(center[2], 255 * 0.8 * k, 1);
  EXPECT_EQ(image.At(1, 1), (std::array<int, 3>{255, 255, 229}));
}

TEST(BackendPng, EmptyMeshIsBackground) {
  RenderOptions options;
  options.width = 16;
  options.height = 8;
  std::string error;
  const std::string path = TempPath("empty.png");
  ASSERT_TRUE(RenderPng(TriMesh{}, options, path, &error)) << error;
  const Image image = Decode(path);
  ASSERT_EQ(image.rgb.size(), 16u * 8 * 3);
  for (int y = 0; y < 8; ++y)
    for (int x = 0; x < 16; ++x) EXPECT_EQ(image.At(x, y), (std::array<int, 3>{255, 255, 229}));
}

TEST(BackendPng, ByteIdenticalAcrossRuns) {
  RenderOptions options;
  options.edges = true;
  std::string error;
  ASSERT_TRUE(RenderPng(TwoMaterialCube(10, 0.5f), options, TempPath("p1.png"), &error));
  ASSERT_TRUE(RenderPng(TwoMaterialCube(10, 0.5f), options, TempPath("p2.png"), &error));
  EXPECT_EQ(ReadAll(TempPath("p1.png")), ReadAll(TempPath("p2.png")));
}

// The two boxes of tests/data/backend/openscad-2021.01/two_boxes.scad, as separate closed boxes
// (OpenSCAD's preview draws them with a z-buffer, without a union).
TriMesh TwoBoxes() {
  TriMesh mesh;
  auto addBox = [&mesh](const Vec3& origin, const Vec3& size, uint32_t material) {
    TriMesh box = TwoMaterialCube(1);
    const uint32_t base = static_cast<uint32_t>(mesh.vertices.size());
    for (const Vec3& v : box.vertices) {
      mesh.vertices.push_back({origin[0] + v[0] * size[0], origin[1] + v[1] * size[1],
                               origin[2] + v[2] * size[2]});
    }
    for (const auto& t : box.triangles) {
      mesh.triangles.push_back({base + t[0], base + t[1], base + t[2]});
      mesh.triangleMaterial.push_back(material);
    }
  };
  addBox({0, 0, 0}, {10, 10, 10}, 0);
  addBox({10, 0, 0}, {10, 5, 3}, 1);
  mesh.materials = {Color{0.2f, 0.4f, 0.8f, 1}, Color{0.8f, 0.1f, 0.1f, 1}};
  return mesh;
}

// Renders TwoBoxes() like the reference and returns the share of pixels that differ by more
// than 2 levels in some channel (silhouette pixels: OpenSCAD does not anti-alias).
double DifferenceFromOpenScad(const std::string& reference, const RenderOptions& options) {
  const Image expected =
      Decode(std::string(BSPCSG_BACKEND_DATA) + "/openscad-2021.01/" + reference);
  const std::string path = TempPath("ours_" + reference);
  std::string error;
  EXPECT_TRUE(RenderPng(TwoBoxes(), options, path, &error)) << error;
  const Image actual = Decode(path);
  EXPECT_EQ(actual.width, expected.width);
  EXPECT_EQ(actual.height, expected.height);
  if (actual.rgb.size() != expected.rgb.size() || expected.rgb.empty()) return 1.0;
  size_t differing = 0;
  for (int y = 0; y < expected.height; ++y) {
    for (int x = 0; x < expected.width; ++x) {
      const auto a = actual.At(x, y), e = expected.At(x, y);
      for (int k = 0; k < 3; ++k) {
        if (std::abs(a[k] - e[k]) > 2) {
          ++differing;
          break;
        }
      }
    }
  }
  return static_cast<double>(differing) / (expected.width * expected.height);
}

RenderOptions SizedOptions(int width, int height, const char* camera) {
  RenderOptions options;
  options.width = width;
  options.height = height;
  if (camera) {
    Camera c;
    std::string error;
    EXPECT_TRUE(ParseCamera(camera, &c, &error)) << error;
    options.camera = c;
  }
  return options;
}

// Measured: 0.7-0.9% of the pixels differ (silhouettes only). A wrong camera, light or color
// changes whole faces (10%+ of these images).
constexpr double kMaxDifferingShare = 0.015;

TEST(BackendPng, MatchesOpenScadDefaultView) {
  EXPECT_LT(DifferenceFromOpenScad("default.png", SizedOptions(400, 300, nullptr)),
            kMaxDifferingShare);
}

TEST(BackendPng, MatchesOpenScadGimbalCamera) {
  EXPECT_LT(DifferenceFromOpenScad("gimbal.png", SizedOptions(320, 240, "5,5,5,60,0,135,80")),
            kMaxDifferingShare);
}

TEST(BackendPng, MatchesOpenScadVectorCamera) {
  EXPECT_LT(DifferenceFromOpenScad("vector.png", SizedOptions(320, 240, "30,-40,35,5,5,5")),
            kMaxDifferingShare);
}

TEST(BackendPng, MatchesOpenScadOrthographic) {
  RenderOptions options = SizedOptions(320, 240, nullptr);
  options.orthographic = true;
  EXPECT_LT(DifferenceFromOpenScad("ortho.png", options), kMaxDifferingShare);
}

TEST(BackendPng, MatchesOpenScadViewAllAutoCenter) {
  RenderOptions options = SizedOptions(320, 240, "0,0,0,30,0,300,500");
  options.viewAll = true;
  options.autoCenter = true;
  EXPECT_LT(DifferenceFromOpenScad("gimbal_viewall.png", options), kMaxDifferingShare);
}

TEST(BackendPng, MatchesOpenScadViewAllKeepsTranslate) {
  // --viewall alone refits the distance around the given center; --autocenter alone does nothing
  // in OpenSCAD (it only acts inside viewall).
  RenderOptions options = SizedOptions(320, 240, "5,0,0,55,0,25,140");
  options.viewAll = true;
  EXPECT_LT(DifferenceFromOpenScad("viewall_only.png", options), kMaxDifferingShare);
}

TEST(BackendPng, ParseCameraForms) {
  Camera camera;
  std::string error;
  ASSERT_TRUE(ParseCamera("1,2,3,55,0,25,140", &camera, &error));
  EXPECT_EQ(camera.kind, Camera::Kind::kGimbal);
  EXPECT_EQ(camera.translate, (std::array<double, 3>{1, 2, 3}));
  EXPECT_EQ(camera.rotate, (std::array<double, 3>{55, 0, 25}));
  EXPECT_EQ(camera.distance, 140);
  ASSERT_TRUE(ParseCamera("10,-10,5e1,0,0,0", &camera, &error));
  EXPECT_EQ(camera.kind, Camera::Kind::kVector);
  EXPECT_EQ(camera.eye, (std::array<double, 3>{10, -10, 50}));
  EXPECT_FALSE(ParseCamera("1,2,3,4,5", &camera, &error));
  EXPECT_EQ(error,
            "--camera needs 7 numbers (translate x,y,z, rotate x,y,z, distance) or 6 (eye x,y,z, "
            "center x,y,z), got '1,2,3,4,5'");
  EXPECT_FALSE(ParseCamera("1,2,3,4,5,x", &camera, &error));
  EXPECT_FALSE(ParseCamera("1,2,3,4,5,6,", &camera, &error));
  EXPECT_FALSE(ParseCamera("1,2,3,4,5,nan", &camera, &error));
}

TEST(BackendPng, ParseImageSize) {
  int w = 0, h = 0;
  std::string error;
  ASSERT_TRUE(ParseImageSize("1024,768", &w, &h, &error));
  EXPECT_EQ(w, 1024);
  EXPECT_EQ(h, 768);
  EXPECT_FALSE(ParseImageSize("0,10", &w, &h, &error));
  EXPECT_FALSE(ParseImageSize("10.5,10", &w, &h, &error));
  EXPECT_FALSE(ParseImageSize("100000,10", &w, &h, &error));
  EXPECT_EQ(error, "--imgsize needs two whole numbers W,H in 1..8192 (kMaxImageSide), got "
                   "'100000,10'");
}

}  // namespace
}  // namespace bspcsg::backend
