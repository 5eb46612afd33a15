// draco_codec.cpp — Draco encoding of a primitive, and the .drc writer.
#include "draco_codec.h"

#include <draco/compression/decode.h>
#include <draco/compression/encode.h>
#include <draco/core/decoder_buffer.h>
#include <draco/core/encoder_buffer.h>
#include <draco/mesh/mesh.h>

#include <cmath>
#include <memory>

#include "output_file.h"

namespace bspcsg::backend {
namespace {

// Draco's quantizer takes 1..30 bits per component (larger values overflow its int32 range).
constexpr int kMaxDracoBits = 30;
constexpr int kMaxCompressionLevel = 10;  // Draco speeds are 0..10

int AddFloat3Attribute(draco::Mesh* mesh, draco::GeometryAttribute::Type type,
                       const std::vector<Float3>& values) {
  draco::GeometryAttribute attribute;
  attribute.Init(type, nullptr, 3, draco::DT_FLOAT32, false, sizeof(Float3), 0);
  const int id = mesh->AddAttribute(attribute, /*identity_mapping=*/true,
                                    static_cast<uint32_t>(values.size()));
  draco::PointAttribute* added = mesh->attribute(id);
  for (size_t i = 0; i < values.size(); ++i) {
    added->SetAttributeValue(draco::AttributeValueIndex(static_cast<uint32_t>(i)),
                             values[i].data());
  }
  return id;
}

bool Decode(const std::string& bytes, DracoBlob* out, std::string* error) {
  draco::DecoderBuffer buffer;
  buffer.Init(bytes.data(), bytes.size());
  draco::Decoder decoder;
  auto decoded = decoder.DecodeMeshFromBuffer(&buffer);
  if (!decoded.ok()) {
    *error = "Draco round trip failed: " + decoded.status().error_msg_string();
    return false;
  }
  const std::unique_ptr<draco::Mesh> mesh = std::move(decoded).value();
  out->points = mesh->num_points();
  out->faces = mesh->num_faces();
  const draco::PointAttribute* positions = mesh->GetAttributeByUniqueId(out->positionId);
  if (!positions) {
    *error = "Draco round trip lost the POSITION attribute";
    return false;
  }
  for (uint32_t i = 0; i < mesh->num_points(); ++i) {
    Float3 p{0, 0, 0};
    if (!positions->ConvertValue<float, 3>(positions->mapped_index(draco::PointIndex(i)),
                                           p.data())) {
      *error = "Draco round trip gave an unreadable position";
      return false;
    }
    for (int k = 0; k < 3; ++k) {
      out->min[k] = i == 0 ? p[k] : std::fmin(out->min[k], p[k]);
      out->max[k] = i == 0 ? p[k] : std::fmax(out->max[k], p[k]);
    }
  }
  return true;
}

}  // namespace

bool CheckDracoOptions(const DracoOptions& options, std::string* error) {
  auto inRange = [](int v, int lo, int hi) { return v >= lo && v <= hi; };
  if (!inRange(options.positionBits, 1, kMaxDracoBits)) {
    *error = "--draco-bits must be 1.." + std::to_string(kMaxDracoBits) + ", got " +
             std::to_string(options.positionBits);
    return false;
  }
  if (!inRange(options.normalBits, 1, kMaxDracoBits)) {
    *error = "Draco normal bits must be 1.." + std::to_string(kMaxDracoBits) + ", got " +
             std::to_string(options.normalBits);
    return false;
  }
  if (!inRange(options.compressionLevel, 0, kMaxCompressionLevel)) {
    *error = "Draco compression level must be 0.." + std::to_string(kMaxCompressionLevel) +
             ", got " + std::to_string(options.compressionLevel);
    return false;
  }
  return true;
}

bool EncodeDraco(const Primitive& prim, const DracoOptions& options, DracoBlob* out,
                 std::string* error) {
  if (!CheckDracoOptions(options, error)) return false;
  draco::Mesh mesh;
  mesh.set_num_points(static_cast<uint32_t>(prim.positions.size()));
  const int positionAtt = AddFloat3Attribute(&mesh, draco::GeometryAttribute::POSITION,
                                             prim.positions);
  int normalAtt = -1;
  if (!prim.normals.empty()) {
    normalAtt = AddFloat3Attribute(&mesh, draco::GeometryAttribute::NORMAL, prim.normals);
  }
  for (size_t t = 0; t < prim.TriangleCount(); ++t) {
    draco::Mesh::Face face;
    for (int k = 0; k < 3; ++k) face[k] = draco::PointIndex(prim.indices[3 * t + k]);
    mesh.AddFace(face);
  }
  out->positionId = static_cast<int>(mesh.attribute(positionAtt)->unique_id());
  out->normalId = normalAtt < 0 ? -1 : static_cast<int>(mesh.attribute(normalAtt)->unique_id());

  draco::Encoder encoder;
  const int speed = kMaxCompressionLevel - options.compressionLevel;
  encoder.SetSpeedOptions(speed, speed);
  if (prim.TriangleCount() == 0) {
    // Edgebreaker refuses a mesh without triangles and Draco's quantizer crashes on zero points:
    // the sequential coder, unquantized, writes the empty mesh as a valid .drc.
    encoder.SetEncodingMethod(draco::MESH_SEQUENTIAL_ENCODING);
  } else {
    encoder.SetAttributeQuantization(draco::GeometryAttribute::POSITION, options.positionBits);
    encoder.SetAttributeQuantization(draco::GeometryAttribute::NORMAL, options.normalBits);
  }
  draco::EncoderBuffer buffer;
  const draco::Status status = encoder.EncodeMeshToBuffer(mesh, &buffer);
  if (!status.ok()) {
    *error = "Draco encoding failed: " + status.error_msg_string();
    return false;
  }
  out->bytes.assign(buffer.data(), buffer.size());
  return Decode(out->bytes, out, error);
}

bool WriteDraco(const TriMesh& mesh, const DracoOptions& options, const std::string& path,
                std::string* error) {
  // One Draco mesh of every triangle: .drc has no materials, so group nothing.
  const TriMesh single{mesh.vertices, mesh.triangles, {}, {}};
  PrimitiveSet set;
  std::string why;
  if (!BuildPrimitives(single, options.normals, &set, &why)) {
    *error = "cannot write '" + path + "': " + why;
    return false;
  }
  const Primitive empty;
  const Primitive& prim = set.primitives.empty() ? empty : set.primitives[0];
  DracoBlob blob;
  if (!EncodeDraco(prim, options, &blob, &why)) {
    *error = "cannot write '" + path + "': " + why;
    return false;
  }
  return WriteOutputFile(path, blob.bytes, error);
}

}  // namespace bspcsg::backend
