// gltf_writer.cpp — glTF 2.0 writer (.glb, .gltf + .bin) on tinygltf's serializer: one mesh,
// one primitive per material, float32 POSITION with exact min/max, flat NORMAL, uint16/uint32
// indices, pbrMetallicRoughness materials; optionally every primitive Draco-compressed
// (KHR_draco_mesh_compression). Buffers are laid out in primitive order, every view 4-aligned.
#include <tiny_gltf.h>

#include <cctype>
#include <charconv>
#include <cstring>
#include <limits>
#include <nlohmann/json.hpp>

#include "backend.h"
#include "draco_codec.h"
#include "output_file.h"
#include "primitives.h"

#ifndef BSPCSG_VERSION
#define BSPCSG_VERSION "unknown"
#endif

namespace bspcsg::backend {
namespace {

constexpr char kDracoExtension[] = "KHR_draco_mesh_compression";
// GLB stores lengths as uint32 (glTF 2.0 §4.4.3); keep the whole file below 4 GiB.
constexpr uint64_t kMaxGlbBytes = std::numeric_limits<uint32_t>::max() - 1024;
// An index accessor must not hold the largest value of its type (primitive restart, §3.7.2.1),
// so uint16 serves primitives of at most 65535 vertices (indices 0..65534).
constexpr size_t kMaxUint16Vertices = 65535;

// The shortest decimal that reads back as the same float (0.976f → 0.976), for colors; the
// value is clamped to [0, 1] first (NaN → 0), the range glTF allows for color factors.
double ShortFloat(float f) {
  f = f > 1.0f ? 1.0f : (f >= 0.0f ? f : 0.0f);
  char text[32];
  const auto result = std::to_chars(text, text + sizeof text, f);
  double d = f;
  std::from_chars(text, result.ptr, d);
  return d;
}

std::string BaseName(const std::string& path) {
  const size_t slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

// A relative URI for a file name: RFC 3986 unreserved characters stay, the rest is %XX.
std::string UriEncode(const std::string& name) {
  static const char kHex[] = "0123456789ABCDEF";
  std::string out;
  for (unsigned char c : name) {
    if (std::isalnum(c) || c == '-' || c == '.' || c == '_' || c == '~') {
      out.push_back(static_cast<char>(c));
    } else {
      out += {'%', kHex[c >> 4], kHex[c & 15]};
    }
  }
  return out;
}

std::string WithoutExtension(const std::string& path) {
  const size_t slash = path.find_last_of('/');
  const size_t dot = path.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return path;
  return path.substr(0, dot);
}

class GltfBuilder {
 public:
  explicit GltfBuilder(tinygltf::Model* model) : model_(model) {
    model_->buffers.emplace_back();
  }

  // Appends bytes as a new bufferView (4-aligned); returns its index.
  int AddView(const void* data, size_t size, int target) {
    std::vector<unsigned char>& buffer = model_->buffers[0].data;
    while (buffer.size() % 4 != 0) buffer.push_back(0);
    tinygltf::BufferView view;
    view.buffer = 0;
    view.byteOffset = buffer.size();
    view.byteLength = size;
    view.target = target;
    const auto* bytes = static_cast<const unsigned char*>(data);
    buffer.insert(buffer.end(), bytes, bytes + size);
    model_->bufferViews.push_back(view);
    return static_cast<int>(model_->bufferViews.size() - 1);
  }

  int AddAccessor(int view, int componentType, int type, size_t count, std::vector<double> min,
                  std::vector<double> max) {
    tinygltf::Accessor accessor;
    accessor.bufferView = view;
    accessor.componentType = componentType;
    accessor.type = type;
    accessor.count = count;
    accessor.minValues = std::move(min);
    accessor.maxValues = std::move(max);
    model_->accessors.push_back(accessor);
    return static_cast<int>(model_->accessors.size() - 1);
  }

  int AddVec3Accessor(int view, size_t count, const Float3& min, const Float3& max) {
    return AddAccessor(view, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, count,
                       {min[0], min[1], min[2]}, {max[0], max[1], max[2]});
  }

  // Index accessor, uint16 when the vertex count allows; view < 0: no data (Draco).
  int AddIndices(const std::vector<uint32_t>& indices, size_t vertexCount, bool withData) {
    const bool small = vertexCount <= kMaxUint16Vertices;
    int view = -1;
    if (withData && small) {
      std::vector<uint16_t> narrow(indices.begin(), indices.end());
      view = AddView(narrow.data(), narrow.size() * sizeof(uint16_t),
                     TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
    } else if (withData) {
      view = AddView(indices.data(), indices.size() * sizeof(uint32_t),
                     TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
    }
    const int type =
        small ? TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT : TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
    return AddAccessor(view, type, TINYGLTF_TYPE_SCALAR, indices.size(), {}, {});
  }

  void AddMaterial(const Color& color) {
    tinygltf::Material material;
    material.pbrMetallicRoughness.baseColorFactor = {ShortFloat(color.r), ShortFloat(color.g),
                                                     ShortFloat(color.b), ShortFloat(color.a)};
    material.pbrMetallicRoughness.metallicFactor = 0.0;  // CSG output is plastic, not metal
    material.pbrMetallicRoughness.roughnessFactor = 0.5;
    if (!(color.a >= 1.0f)) material.alphaMode = "BLEND";
    model_->materials.push_back(material);
  }

 private:
  tinygltf::Model* model_;
};

// Plain primitive: POSITION, NORMAL, indices as bufferViews.
tinygltf::Primitive PlainPrimitive(const Primitive& prim, GltfBuilder* builder) {
  tinygltf::Primitive out;
  out.mode = TINYGLTF_MODE_TRIANGLES;
  Float3 min, max;
  Bounds(prim.positions, &min, &max);
  const int positions = builder->AddView(prim.positions.data(),
                                         prim.positions.size() * sizeof(Float3),
                                         TINYGLTF_TARGET_ARRAY_BUFFER);
  out.attributes["POSITION"] = builder->AddVec3Accessor(positions, prim.positions.size(), min,
                                                        max);
  if (!prim.normals.empty()) {
    Float3 nmin, nmax;
    Bounds(prim.normals, &nmin, &nmax);
    const int normals = builder->AddView(prim.normals.data(),
                                         prim.normals.size() * sizeof(Float3),
                                         TINYGLTF_TARGET_ARRAY_BUFFER);
    // min/max are optional for NORMAL; leave them out (they would only be noise).
    out.attributes["NORMAL"] = builder->AddAccessor(normals, TINYGLTF_COMPONENT_TYPE_FLOAT,
                                                    TINYGLTF_TYPE_VEC3, prim.normals.size(),
                                                    {}, {});
  }
  out.indices = builder->AddIndices(prim.indices, prim.positions.size(), true);
  return out;
}

// Draco primitive: accessors without bufferViews, describing the decoded data; the bitstream
// is one bufferView referenced by the extension.
bool DracoPrimitive(const Primitive& prim, const DracoOptions& options, GltfBuilder* builder,
                    tinygltf::Primitive* out, std::string* error) {
  DracoBlob blob;
  if (!EncodeDraco(prim, options, &blob, error)) return false;
  out->mode = TINYGLTF_MODE_TRIANGLES;
  out->attributes["POSITION"] = builder->AddVec3Accessor(-1, blob.points, blob.min, blob.max);
  tinygltf::Value::Object attributes;
  attributes["POSITION"] = tinygltf::Value(blob.positionId);
  if (blob.normalId >= 0) {
    out->attributes["NORMAL"] = builder->AddAccessor(-1, TINYGLTF_COMPONENT_TYPE_FLOAT,
                                                     TINYGLTF_TYPE_VEC3, blob.points, {}, {});
    attributes["NORMAL"] = tinygltf::Value(blob.normalId);
  }
  std::vector<uint32_t> indexCount(blob.faces * 3);  // only its size is used
  out->indices = builder->AddIndices(indexCount, blob.points, false);
  const int view = builder->AddView(blob.bytes.data(), blob.bytes.size(), 0);
  tinygltf::Value::Object extension;
  extension["bufferView"] = tinygltf::Value(view);
  extension["attributes"] = tinygltf::Value(std::move(attributes));
  out->extensions[kDracoExtension] = tinygltf::Value(std::move(extension));
  return true;
}

bool BuildModel(const TriMesh& mesh, const GltfOptions& options, tinygltf::Model* model,
                std::string* error) {
  PrimitiveSet set;
  if (!BuildPrimitives(mesh, options.normals, &set, error)) return false;
  model->asset.version = "2.0";
  model->asset.generator =
      options.generator.empty() ? std::string("bspcsg ") + BSPCSG_VERSION : options.generator;
  model->defaultScene = 0;
  tinygltf::Scene scene;
  scene.nodes.push_back(0);
  model->scenes.push_back(scene);
  tinygltf::Node node;
  node.name = "model";  // a node with no property would serialize as null
  if (set.primitives.empty()) {
    model->nodes.push_back(node);  // empty mesh: a scene with one node and no mesh
    return true;
  }
  GltfBuilder builder(model);
  tinygltf::Mesh gltfMesh;
  DracoOptions dracoOptions = options.dracoOptions;
  dracoOptions.normals = options.normals;
  for (const Primitive& prim : set.primitives) {
    tinygltf::Primitive out;
    if (options.draco) {
      if (!DracoPrimitive(prim, dracoOptions, &builder, &out, error)) return false;
    } else {
      out = PlainPrimitive(prim, &builder);
    }
    out.material = static_cast<int>(model->materials.size());
    builder.AddMaterial(set.palette[prim.material]);
    gltfMesh.primitives.push_back(out);
  }
  std::vector<unsigned char>& buffer = model->buffers[0].data;
  while (buffer.size() % 4 != 0) buffer.push_back(0);
  model->meshes.push_back(gltfMesh);
  node.mesh = 0;
  model->nodes.push_back(node);
  if (options.draco) {
    model->extensionsUsed.push_back(kDracoExtension);
    model->extensionsRequired.push_back(kDracoExtension);
  }
  return true;
}

}  // namespace

bool WriteGltf(const TriMesh& mesh, const GltfOptions& options, const std::string& path,
               std::string* error) {
  const bool binary = options.binary.value_or(FormatFromPath(path) != Format::kGltf);
  tinygltf::Model model;
  std::string why;
  if (!BuildModel(mesh, options, &model, &why)) {
    *error = "cannot write '" + path + "': " + why;
    return false;
  }
  tinygltf::TinyGLTF gltf;
  std::ostringstream stream;
  if (binary) {
    if (!model.buffers.empty() && model.buffers[0].data.size() > kMaxGlbBytes) {
      *error = "cannot write '" + path + "': binary data exceeds the GLB limit of 4 GiB";
      return false;
    }
    gltf.WriteGltfSceneToStream(&model, stream, false, true);
    return WriteOutputFile(path, stream.str(), error);
  }

  // JSON + separate .bin: tinygltf's stream writer embeds buffers as data URIs, so serialize
  // with the buffer emptied and point the JSON at the .bin ourselves.
  std::vector<unsigned char> data;
  if (!model.buffers.empty()) data.swap(model.buffers[0].data);
  gltf.WriteGltfSceneToStream(&model, stream, true, false);
  if (model.buffers.empty()) return WriteOutputFile(path, stream.str(), error);
  nlohmann::json json = nlohmann::json::parse(stream.str());
  std::string binPath = WithoutExtension(path) + ".bin";
  if (binPath == path) binPath = path + ".bin";  // "x.bin" as the JSON's own name
  json["buffers"][0] = {{"byteLength", data.size()}, {"uri", UriEncode(BaseName(binPath))}};
  if (!WriteOutputFile(binPath, std::string_view(reinterpret_cast<const char*>(data.data()),
                                                 data.size()),
                       error)) {
    return false;
  }
  return WriteOutputFile(path, json.dump(2) + "\n", error);
}

}  // namespace bspcsg::backend
