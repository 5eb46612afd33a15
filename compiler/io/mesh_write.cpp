// io/mesh_write.cpp — EncodeMesh / WriteMesh: STL (binary, ASCII), OFF, OBJ, PLY (binary, ASCII).
// Text coordinates use the shortest decimal that reads back to the same double.
#include <algorithm>
#include <array>
#include <bit>
#include <charconv>
#include <cfloat>
#include <cmath>
#include <cstdio>
#include <cstring>

#include "atomic_file.h"
#include "mesh_io.h"
#include "mesh_io_internal.h"

namespace bspcsg::io {
namespace {

void AppendDouble(std::string* s, double v) {
  char buf[32];
  auto [ptr, ec] = std::to_chars(buf, buf + sizeof buf, v);
  s->append(buf, ptr);
}

void AppendUint(std::string* s, uint64_t v) {
  char buf[24];
  auto [ptr, ec] = std::to_chars(buf, buf + sizeof buf, v);
  s->append(buf, ptr);
}

void AppendPoint(std::string* s, const Vec3& p) {
  AppendDouble(s, p[0]);
  s->push_back(' ');
  AppendDouble(s, p[1]);
  s->push_back(' ');
  AppendDouble(s, p[2]);
}

template <typename T>
void AppendLittleEndian(std::string* s, T v) {
  auto bits = std::bit_cast<std::array<char, sizeof(T)>>(v);
  if constexpr (std::endian::native == std::endian::big) std::reverse(bits.begin(), bits.end());
  s->append(bits.data(), bits.size());
}

Vec3 UnitNormal(const TriMesh& m, const std::array<uint32_t, 3>& t) {
  const Vec3 &a = m.vertices[t[0]], &b = m.vertices[t[1]], &c = m.vertices[t[2]];
  Vec3 u{b[0] - a[0], b[1] - a[1], b[2] - a[2]}, v{c[0] - a[0], c[1] - a[1], c[2] - a[2]};
  Vec3 n{u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
  double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
  if (len == 0 || !std::isfinite(len)) return {0, 0, 0};
  return {n[0] / len, n[1] / len, n[2] / len};
}

// Binary STL stores float32: a coordinate beyond FLT_MAX would be written as inf (a file with
// no valid geometry). Returns the first such vertex coordinate's problem, or "" when all fit.
std::string BinaryStlRangeProblem(const TriMesh& m) {
  for (const Vec3& p : m.vertices)
    for (double c : p)
      if (!(std::fabs(c) <= double(FLT_MAX))) {
        char buf[160];
        std::snprintf(buf, sizeof buf,
                      "coordinate %g does not fit binary STL's 32-bit floats (largest %g); "
                      "write .off, .obj or .ply, or scale the model",
                      c, double(FLT_MAX));
        return buf;
      }
  return "";
}

void EncodeBinaryStl(const TriMesh& m, std::string* s) {
  std::string header = "binary STL written by bspcsg";
  header.resize(80, ' ');
  s->append(header);
  AppendLittleEndian(s, uint32_t(m.triangles.size()));
  for (const auto& t : m.triangles) {
    Vec3 n = UnitNormal(m, t);
    for (double c : n) AppendLittleEndian(s, float(c));
    for (uint32_t vi : t)
      for (double c : m.vertices[vi]) AppendLittleEndian(s, float(c));
    AppendLittleEndian(s, uint16_t(0));
  }
}

void EncodeAsciiStl(const TriMesh& m, std::string* s) {
  s->append("solid bspcsg\n");
  for (const auto& t : m.triangles) {
    s->append("  facet normal ");
    AppendPoint(s, UnitNormal(m, t));
    s->append("\n    outer loop\n");
    for (uint32_t vi : t) {
      s->append("      vertex ");
      AppendPoint(s, m.vertices[vi]);
      s->push_back('\n');
    }
    s->append("    endloop\n  endfacet\n");
  }
  s->append("endsolid bspcsg\n");
}

void EncodeOff(const TriMesh& m, std::string* s) {
  s->append("OFF\n");
  AppendUint(s, m.vertices.size());
  s->push_back(' ');
  AppendUint(s, m.triangles.size());
  s->append(" 0\n");
  for (const Vec3& p : m.vertices) {
    AppendPoint(s, p);
    s->push_back('\n');
  }
  for (const auto& t : m.triangles) {
    s->append("3");
    for (uint32_t vi : t) {
      s->push_back(' ');
      AppendUint(s, vi);
    }
    s->push_back('\n');
  }
}

void EncodeObj(const TriMesh& m, std::string* s) {
  s->append("# written by bspcsg\n");
  for (const Vec3& p : m.vertices) {
    s->append("v ");
    AppendPoint(s, p);
    s->push_back('\n');
  }
  for (const auto& t : m.triangles) {
    s->push_back('f');
    for (uint32_t vi : t) {
      s->push_back(' ');
      AppendUint(s, uint64_t(vi) + 1);
    }
    s->push_back('\n');
  }
}

void EncodePly(const TriMesh& m, bool ascii, std::string* s) {
  s->append("ply\nformat ");
  s->append(ascii ? "ascii" : "binary_little_endian");
  s->append(" 1.0\ncomment written by bspcsg\nelement vertex ");
  AppendUint(s, m.vertices.size());
  s->append("\nproperty double x\nproperty double y\nproperty double z\nelement face ");
  AppendUint(s, m.triangles.size());
  s->append("\nproperty list uchar uint vertex_indices\nend_header\n");
  for (const Vec3& p : m.vertices) {
    if (ascii) {
      AppendPoint(s, p);
      s->push_back('\n');
    } else {
      for (double c : p) AppendLittleEndian(s, c);
    }
  }
  for (const auto& t : m.triangles) {
    if (ascii) {
      s->append("3");
      for (uint32_t vi : t) {
        s->push_back(' ');
        AppendUint(s, vi);
      }
      s->push_back('\n');
    } else {
      AppendLittleEndian(s, uint8_t(3));
      for (uint32_t vi : t) AppendLittleEndian(s, vi);
    }
  }
}

}  // namespace

bool CheckMeshExtension(const std::string& path, std::string* error) {
  std::string ext;
  MeshFormat f = FormatOfPath(path, &ext);
  if (f != MeshFormat::kUnknown && f != MeshFormat::k3mf && f != MeshFormat::kAmf) return true;
  *error = path + ": error: " + UnknownFormatProblem(ext, false);
  return false;
}

bool EncodeMesh(const std::string& path, const TriMesh& mesh, std::string* bytes,
                std::string* error, const WriteOptions& options) {
  std::string ext;
  MeshFormat format = FormatOfPath(path, &ext);
  for (const auto& t : mesh.triangles)
    for (uint32_t vi : t)
      if (vi >= mesh.vertices.size()) {
        *error = path + ": error: internal: triangle index out of range";
        return false;
      }
  bytes->clear();
  switch (format) {
    case MeshFormat::kStl:
      if (options.asciiStl) {
        EncodeAsciiStl(mesh, bytes);
        return true;
      }
      if (std::string problem = BinaryStlRangeProblem(mesh); !problem.empty()) {
        *error = path + ": error: " + problem;
        return false;
      }
      EncodeBinaryStl(mesh, bytes);
      return true;
    case MeshFormat::kOff:
      EncodeOff(mesh, bytes);
      return true;
    case MeshFormat::kObj:
      EncodeObj(mesh, bytes);
      return true;
    case MeshFormat::kPly:
      EncodePly(mesh, options.asciiPly, bytes);
      return true;
    case MeshFormat::k3mf:  // written by the back end (backend.h), not here
    case MeshFormat::kAmf:
    case MeshFormat::kUnknown:
      break;
  }
  *error = path + ": error: " + UnknownFormatProblem(ext, false);
  return false;
}

bool WriteMesh(const std::string& path, const TriMesh& mesh, std::string* error,
               const WriteOptions& options) {
  std::string bytes;
  if (!EncodeMesh(path, mesh, &bytes, error, options)) return false;
  std::string problem;
  if (!WriteFileAtomically(path, bytes, &problem)) {
    *error = path + ": error: " + problem;
    return false;
  }
  return true;
}

}  // namespace bspcsg::io
