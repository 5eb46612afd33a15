// io/mesh_read.cpp — ReadMesh: the STL, OFF, OBJ and PLY parsers, STL welding, face cleanup.
#include <sys/stat.h>

#include <algorithm>
#include <bit>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string_view>
#include <unordered_map>

#include "mesh_io.h"
#include "mesh_io_internal.h"

namespace bspcsg::io {
namespace {

// Inputs are read whole into memory; 4 GiB is beyond any mesh this program can build (the
// kernel's 32-bit indices) and keeps a wrong path (a device, a huge log) from exhausting memory.
constexpr uint64_t kMaxFileBytes = uint64_t(4) << 30;

// --- errors -------------------------------------------------------------------------------------

[[noreturn]] void Fail(size_t line, std::string message) {
  throw ParseError{line, std::move(message)};
}

// --- text helpers -------------------------------------------------------------------------------

bool IsSpace(char c) {
  return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\v' || c == '\f';
}

// Splits a line into whitespace-separated tokens.
void Tokenize(std::string_view line, std::vector<std::string_view>* tokens) {
  tokens->clear();
  size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && IsSpace(line[i])) ++i;
    size_t start = i;
    while (i < line.size() && !IsSpace(line[i])) ++i;
    if (i > start) tokens->push_back(line.substr(start, i - start));
  }
}

// Correctly rounded decimal → double (accepts a leading '+', "nan", "inf").
bool ParseDouble(std::string_view tok, double* v) {
  if (!tok.empty() && tok[0] == '+') tok.remove_prefix(1);
  auto [ptr, ec] = std::from_chars(tok.data(), tok.data() + tok.size(), *v);
  if (ec == std::errc::result_out_of_range && ptr == tok.data() + tok.size()) {
    // Overflow (→ ±inf, reported as non-finite later) or underflow (→ subnormal or 0): strtod
    // gives the correctly rounded value for both.
    *v = std::strtod(std::string(tok).c_str(), nullptr);
    return true;
  }
  return ec == std::errc() && ptr == tok.data() + tok.size();
}

bool ParseInt(std::string_view tok, int64_t* v) {
  if (!tok.empty() && tok[0] == '+') tok.remove_prefix(1);
  auto [ptr, ec] = std::from_chars(tok.data(), tok.data() + tok.size(), *v);
  return ec == std::errc() && ptr == tok.data() + tok.size();
}

// Appended piecewise: GCC 12 warns falsely (-Wrestrict) on "'" + std::string(...).
std::string Quote(std::string_view s) {
  std::string q(1, '\'');
  q.append(Printable(s, 40));  // control bytes (binary garbage) would garble the one line
  q.push_back('\'');
  return q;
}

// Iterates over the lines of a text, counting them (1-based), stripping '#' comments if asked.
class Lines {
 public:
  Lines(std::string_view text, bool hashComments) : text_(text), comments_(hashComments) {}
  // Next line that has a token; false at the end.
  bool Next(std::vector<std::string_view>* tokens) {
    while (pos_ < text_.size()) {
      size_t end = text_.find('\n', pos_);
      if (end == std::string_view::npos) end = text_.size();
      std::string_view line = text_.substr(pos_, end - pos_);
      pos_ = end + 1;
      ++line_;
      if (comments_) {
        size_t hash = line.find('#');
        if (hash != std::string_view::npos) line = line.substr(0, hash);
      }
      Tokenize(line, tokens);
      if (!tokens->empty()) return true;
    }
    return false;
  }
  size_t Line() const { return line_; }

 private:
  std::string_view text_;
  bool comments_;
  size_t pos_ = 0;
  size_t line_ = 0;
};

// --- OFF ----------------------------------------------------------------------------------------

// OFF: [ST][C][N]OFF header, "nV nF [nE]" (same line or next), nV vertex lines (x y z, extra
// values such as colours ignored), nF face lines "n i0 .. i(n-1)" (trailing colour ignored).
void ParseOff(std::string_view text, PolyMesh* mesh) {
  Lines lines(text, true);
  std::vector<std::string_view> t;
  if (!lines.Next(&t)) Fail(0, "file contains no triangles");
  std::string_view magic = t[0];
  if (magic.size() < 3 || magic.substr(magic.size() - 3) != "OFF")
    Fail(lines.Line(), "expected 'OFF' header, found " + Quote(magic));
  if (magic.find('4') != std::string_view::npos || magic.find('n') != std::string_view::npos)
    Fail(lines.Line(), "only 3-dimensional OFF files are supported");
  size_t first = 1;
  if (t.size() > 1 && t[1] == "BINARY") Fail(lines.Line(), "binary OFF files are not supported");
  if (t.size() == 1) {
    if (!lines.Next(&t)) Fail(lines.Line(), "expected vertex and face counts");
    first = 0;
  }
  int64_t nv = 0, nf = 0, ne = 0;
  size_t counts = t.size() - first;
  if (counts < 2 || counts > 3 || !ParseInt(t[first], &nv) || !ParseInt(t[first + 1], &nf) ||
      (counts == 3 && !ParseInt(t[first + 2], &ne)) || nv < 0 || nf < 0)
    Fail(lines.Line(), "expected vertex and face counts 'nV nF [nE]'");
  if (uint64_t(nv) > text.size() || uint64_t(nf) > text.size())
    Fail(lines.Line(), "vertex or face count larger than the file");
  mesh->vertices.reserve(size_t(nv));
  for (int64_t i = 0; i < nv; ++i) {
    if (!lines.Next(&t))
      Fail(lines.Line(), "unexpected end of file: expected " + std::to_string(nv) +
                             " vertices, found " + std::to_string(i));
    Vec3 p;
    if (t.size() < 3) Fail(lines.Line(), "expected 3 vertex coordinates");
    for (int k = 0; k < 3; ++k)
      if (!ParseDouble(t[k], &p[k])) Fail(lines.Line(), "invalid number " + Quote(t[k]));
    mesh->vertices.push_back(p);
  }
  mesh->faces.reserve(size_t(nf));
  for (int64_t i = 0; i < nf; ++i) {
    if (!lines.Next(&t))
      Fail(lines.Line(), "unexpected end of file: expected " + std::to_string(nf) +
                             " faces, found " + std::to_string(i));
    int64_t n = 0;
    if (!ParseInt(t[0], &n) || n < 0) Fail(lines.Line(), "invalid face size " + Quote(t[0]));
    if (size_t(n) + 1 > t.size())
      Fail(lines.Line(), "face lists " + std::to_string(t.size() - 1) + " indices, expected " +
                             std::to_string(n));
    std::vector<uint32_t> face;
    face.reserve(size_t(n));
    for (int64_t k = 0; k < n; ++k) {
      int64_t idx = 0;
      if (!ParseInt(t[size_t(k) + 1], &idx))
        Fail(lines.Line(), "invalid index " + Quote(t[size_t(k) + 1]));
      if (idx < 0 || idx >= nv)
        Fail(lines.Line(), "face index " + std::to_string(idx) + " out of range (" +
                               std::to_string(nv) + " vertices)");
      face.push_back(uint32_t(idx));
    }
    mesh->faces.push_back(std::move(face));
  }
}

// --- OBJ ----------------------------------------------------------------------------------------

// OBJ: "v x y z [w | r g b]" and "f a[/t][/n] ..." with 1-based or negative (relative) position
// indices; texture and normal indices and every other statement are ignored.
void ParseObj(std::string_view text, PolyMesh* mesh) {
  Lines lines(text, true);
  std::vector<std::string_view> t;
  while (lines.Next(&t)) {
    if (t[0] == "v") {
      if (t.size() < 4) Fail(lines.Line(), "expected 3 vertex coordinates");
      Vec3 p;
      for (int k = 0; k < 3; ++k)
        if (!ParseDouble(t[size_t(k) + 1], &p[k]))
          Fail(lines.Line(), "invalid number " + Quote(t[size_t(k) + 1]));
      mesh->vertices.push_back(p);
    } else if (t[0] == "f") {
      std::vector<uint32_t> face;
      face.reserve(t.size() - 1);
      int64_t nv = int64_t(mesh->vertices.size());
      for (size_t k = 1; k < t.size(); ++k) {
        std::string_view tok = t[k].substr(0, t[k].find('/'));
        int64_t idx = 0;
        if (!ParseInt(tok, &idx) || idx == 0)
          Fail(lines.Line(), "invalid face index " + Quote(t[k]));
        int64_t zeroBased = idx > 0 ? idx - 1 : nv + idx;
        if (zeroBased < 0 || zeroBased >= nv)
          Fail(lines.Line(), "face index " + std::to_string(idx) + " out of range (" +
                                 std::to_string(nv) + " vertices so far)");
        face.push_back(uint32_t(zeroBased));
      }
      mesh->faces.push_back(std::move(face));
    }
  }
}

// --- STL ----------------------------------------------------------------------------------------

// Welds exactly equal corners (+0 and -0 are the same point) and builds the indexed mesh.
class Welder {
 public:
  explicit Welder(PolyMesh* mesh) : mesh_(mesh) {}
  uint32_t Add(const Vec3& p) {
    std::array<uint64_t, 3> key;
    for (int k = 0; k < 3; ++k) key[k] = std::bit_cast<uint64_t>(p[k] == 0.0 ? 0.0 : p[k]);
    auto [it, inserted] = index_.try_emplace(key, uint32_t(mesh_->vertices.size()));
    if (inserted) mesh_->vertices.push_back(p);
    return it->second;
  }

 private:
  struct KeyHash {
    size_t operator()(const std::array<uint64_t, 3>& k) const {
      uint64_t h = k[0] * 0x9e3779b97f4a7c15ull;
      h = (h ^ (h >> 29) ^ k[1]) * 0xbf58476d1ce4e5b9ull;
      h = (h ^ (h >> 32) ^ k[2]) * 0x94d049bb133111ebull;
      return size_t(h ^ (h >> 31));
    }
  };
  PolyMesh* mesh_;
  std::unordered_map<std::array<uint64_t, 3>, uint32_t, KeyHash> index_;
};

void CheckFiniteCorner(const Vec3& p, size_t corner) {
  if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
    Fail(0, "non-finite vertex coordinate (vertex " + std::to_string(corner) + ")");
}

uint32_t LoadU32(const unsigned char* p) {
  return p[0] | p[1] << 8 | p[2] << 16 | uint32_t(p[3]) << 24;
}

float LoadF32(const unsigned char* p) { return std::bit_cast<float>(LoadU32(p)); }

void ParseBinaryStl(std::string_view data, PolyMesh* mesh) {
  const auto* bytes = reinterpret_cast<const unsigned char*>(data.data());
  uint32_t n = LoadU32(bytes + 80);
  Welder welder(mesh);
  size_t corner = 0;
  for (uint32_t i = 0; i < n; ++i) {
    const unsigned char* rec = bytes + 84 + size_t(i) * 50 + 12;  // skip the facet normal
    std::vector<uint32_t> face(3);
    for (int c = 0; c < 3; ++c) {
      Vec3 p{LoadF32(rec + 12 * c), LoadF32(rec + 12 * c + 4), LoadF32(rec + 12 * c + 8)};
      CheckFiniteCorner(p, corner++);
      face[size_t(c)] = welder.Add(p);
    }
    mesh->faces.push_back(std::move(face));
  }
}

// ASCII STL: solid NAME { facet normal n n n / outer loop / vertex x y z (3+) / endloop /
// endfacet } endsolid [NAME]; several solids in one file are concatenated.
void ParseAsciiStl(std::string_view text, PolyMesh* mesh) {
  Lines lines(text, false);
  std::vector<std::string_view> t;
  Welder welder(mesh);
  std::vector<Vec3> loop;
  bool inLoop = false;
  size_t corner = 0;
  while (lines.Next(&t)) {
    std::string_view kw = t[0];
    if (kw == "solid" || kw == "endsolid" || kw == "endfacet") continue;  // names are free text
    if (kw == "facet") {
      if (t.size() < 2 || t[1] != "normal") Fail(lines.Line(), "expected 'facet normal'");
    } else if (kw == "outer") {
      if (t.size() < 2 || t[1] != "loop") Fail(lines.Line(), "expected 'outer loop'");
      if (inLoop) Fail(lines.Line(), "'outer loop' inside a loop");
      inLoop = true;
      loop.clear();
    } else if (kw == "vertex") {
      if (!inLoop) Fail(lines.Line(), "'vertex' outside 'outer loop'");
      if (t.size() < 4) Fail(lines.Line(), "expected 3 vertex coordinates");
      Vec3 p;
      for (int k = 0; k < 3; ++k)
        if (!ParseDouble(t[size_t(k) + 1], &p[k]))
          Fail(lines.Line(), "invalid number " + Quote(t[size_t(k) + 1]));
      CheckFiniteCorner(p, corner++);
      loop.push_back(p);
    } else if (kw == "endloop") {
      if (!inLoop) Fail(lines.Line(), "'endloop' without 'outer loop'");
      inLoop = false;
      std::vector<uint32_t> face;
      for (const Vec3& p : loop) face.push_back(welder.Add(p));
      mesh->faces.push_back(std::move(face));
    } else {
      Fail(lines.Line(), "unexpected " + Quote(kw) + " in ASCII STL");
    }
  }
  if (inLoop) Fail(lines.Line(), "unexpected end of file inside 'outer loop'");
}

bool StartsWithSolid(std::string_view data) {
  size_t i = 0;
  while (i < data.size() && IsSpace(data[i])) ++i;
  return data.substr(i, 5) == "solid";
}

// Binary when the size matches the header's triangle count (some binary files start with
// "solid" too), ASCII when the file starts with "solid", otherwise a broken binary file.
void ParseStl(std::string_view data, PolyMesh* mesh) {
  if (data.size() >= 84) {
    uint32_t n = LoadU32(reinterpret_cast<const unsigned char*>(data.data()) + 80);
    if (84 + uint64_t(n) * 50 == data.size()) return ParseBinaryStl(data, mesh);
    if (!StartsWithSolid(data))
      Fail(0, "binary STL size mismatch: header says " + std::to_string(n) + " triangles (" +
                  std::to_string(84 + uint64_t(n) * 50) + " bytes), file has " +
                  std::to_string(data.size()) + " bytes");
  } else if (!StartsWithSolid(data)) {
    if (data.empty()) Fail(0, "file contains no triangles");
    Fail(0, "truncated binary STL: " + std::to_string(data.size()) + " bytes, header needs 84");
  }
  ParseAsciiStl(data, mesh);
}

// --- PLY ----------------------------------------------------------------------------------------

enum class PlyType : uint8_t {
  kInt8,
  kUint8,
  kInt16,
  kUint16,
  kInt32,
  kUint32,
  kFloat32,
  kFloat64
};

bool ParsePlyType(std::string_view s, PlyType* t) {
  static const std::pair<std::string_view, PlyType> kNames[] = {
      {"char", PlyType::kInt8},      {"int8", PlyType::kInt8},       {"uchar", PlyType::kUint8},
      {"uint8", PlyType::kUint8},    {"short", PlyType::kInt16},     {"int16", PlyType::kInt16},
      {"ushort", PlyType::kUint16},  {"uint16", PlyType::kUint16},   {"int", PlyType::kInt32},
      {"int32", PlyType::kInt32},    {"uint", PlyType::kUint32},     {"uint32", PlyType::kUint32},
      {"float", PlyType::kFloat32},  {"float32", PlyType::kFloat32}, {"double", PlyType::kFloat64},
      {"float64", PlyType::kFloat64}};
  for (const auto& [name, type] : kNames)
    if (s == name) {
      *t = type;
      return true;
    }
  return false;
}

size_t PlySize(PlyType t) {
  switch (t) {
    case PlyType::kInt8:
    case PlyType::kUint8:
      return 1;
    case PlyType::kInt16:
    case PlyType::kUint16:
      return 2;
    case PlyType::kInt32:
    case PlyType::kUint32:
    case PlyType::kFloat32:
      return 4;
    case PlyType::kFloat64:
      return 8;
  }
  return 0;
}

struct PlyProperty {
  std::string name;
  PlyType type = PlyType::kFloat32;
  bool isList = false;
  PlyType countType = PlyType::kUint8;
};

struct PlyElement {
  std::string name;
  uint64_t count = 0;
  std::vector<PlyProperty> properties;
};

// Reads scalars of the body: ASCII tokens or binary values of either byte order.
class PlyBody {
 public:
  PlyBody(std::string_view data, int format, size_t line)
      : data_(data), format_(format), line_(line) {}
  // format: 0 ascii, 1 binary little endian, 2 binary big endian
  double Read(PlyType t) {
    if (format_ == 0) return ReadAscii();
    size_t n = PlySize(t);
    if (pos_ + n > data_.size()) Fail(0, "unexpected end of file in PLY data");
    unsigned char b[8];
    std::memcpy(b, data_.data() + pos_, n);
    pos_ += n;
    if ((format_ == 2) == (std::endian::native == std::endian::little)) std::reverse(b, b + n);
    switch (t) {
      case PlyType::kInt8:
        return double(int8_t(b[0]));
      case PlyType::kUint8:
        return double(b[0]);
      case PlyType::kInt16: {
        int16_t v;
        std::memcpy(&v, b, 2);
        return v;
      }
      case PlyType::kUint16: {
        uint16_t v;
        std::memcpy(&v, b, 2);
        return v;
      }
      case PlyType::kInt32: {
        int32_t v;
        std::memcpy(&v, b, 4);
        return v;
      }
      case PlyType::kUint32: {
        uint32_t v;
        std::memcpy(&v, b, 4);
        return v;
      }
      case PlyType::kFloat32: {
        float v;
        std::memcpy(&v, b, 4);
        return v;
      }
      case PlyType::kFloat64: {
        double v;
        std::memcpy(&v, b, 8);
        return v;
      }
    }
    return 0;
  }
  size_t Line() const { return format_ == 0 ? line_ : 0; }

 private:
  double ReadAscii() {
    while (pos_ < data_.size() && IsSpace(data_[pos_])) {
      if (data_[pos_] == '\n') ++line_;
      ++pos_;
    }
    size_t start = pos_;
    while (pos_ < data_.size() && !IsSpace(data_[pos_])) ++pos_;
    if (pos_ == start) Fail(line_, "unexpected end of file in PLY data");
    double v;
    std::string_view tok = data_.substr(start, pos_ - start);
    if (!ParseDouble(tok, &v)) Fail(line_, "invalid number " + Quote(tok));
    return v;
  }
  std::string_view data_;
  int format_;
  size_t line_;
  size_t pos_ = 0;
};

void ParsePly(std::string_view data, PolyMesh* mesh) {
  // Header: lines up to "end_header".
  size_t pos = 0, line = 0;
  int format = -1;
  std::vector<PlyElement> elements;
  std::vector<std::string_view> t;
  bool ended = false;
  while (pos < data.size() && !ended) {
    size_t end = data.find('\n', pos);
    if (end == std::string_view::npos) end = data.size();
    std::string_view text = data.substr(pos, end - pos);
    pos = end + 1;
    ++line;
    Tokenize(text, &t);
    if (line == 1) {
      if (t.size() != 1 || t[0] != "ply") Fail(1, "expected 'ply' header");
      continue;
    }
    if (t.empty() || t[0] == "comment" || t[0] == "obj_info") continue;
    if (t[0] == "format") {
      if (t.size() < 2) Fail(line, "expected PLY format");
      if (t[1] == "ascii")
        format = 0;
      else if (t[1] == "binary_little_endian")
        format = 1;
      else if (t[1] == "binary_big_endian")
        format = 2;
      else
        Fail(line, "unknown PLY format " + Quote(t[1]));
    } else if (t[0] == "element") {
      int64_t n = 0;
      if (t.size() != 3 || !ParseInt(t[2], &n) || n < 0)
        Fail(line, "expected 'element NAME COUNT'");
      if (uint64_t(n) > data.size()) Fail(line, "element count larger than the file");
      elements.push_back({std::string(t[1]), uint64_t(n), {}});
    } else if (t[0] == "property") {
      if (elements.empty()) Fail(line, "'property' before any 'element'");
      PlyProperty p;
      if (t.size() == 5 && t[1] == "list") {
        p.isList = true;
        if (!ParsePlyType(t[2], &p.countType) || !ParsePlyType(t[3], &p.type))
          Fail(line, "unknown PLY property type");
        p.name = std::string(t[4]);
      } else if (t.size() == 3) {
        if (!ParsePlyType(t[1], &p.type)) Fail(line, "unknown PLY property type " + Quote(t[1]));
        p.name = std::string(t[2]);
      } else {
        Fail(line, "expected 'property TYPE NAME' or 'property list CTYPE TYPE NAME'");
      }
      elements.back().properties.push_back(p);
    } else if (t[0] == "end_header") {
      ended = true;
    } else {
      Fail(line, "unexpected " + Quote(t[0]) + " in PLY header");
    }
  }
  if (!ended) Fail(line, "PLY header has no 'end_header'");
  if (format < 0) Fail(line, "PLY header has no 'format' line");

  PlyBody body(data.substr(std::min(pos, data.size())), format, line + 1);
  for (const PlyElement& e : elements) {
    bool isVertex = e.name == "vertex", isFace = e.name == "face";
    int xyz[3] = {-1, -1, -1};
    int indexList = -1;
    for (size_t k = 0; k < e.properties.size(); ++k) {
      const PlyProperty& p = e.properties[k];
      if (isVertex && !p.isList && p.name.size() == 1 && p.name[0] >= 'x' && p.name[0] <= 'z')
        xyz[p.name[0] - 'x'] = int(k);
      if (isFace && p.isList &&
          (p.name == "vertex_indices" || p.name == "vertex_index" || indexList < 0))
        indexList = int(k);
    }
    if (isVertex && (xyz[0] < 0 || xyz[1] < 0 || xyz[2] < 0))
      Fail(0, "PLY vertex element lacks an x, y or z property");
    if (isFace && indexList < 0) Fail(0, "PLY face element has no vertex_indices list");
    for (uint64_t i = 0; i < e.count; ++i) {
      Vec3 p{};
      std::vector<uint32_t> face;
      for (size_t k = 0; k < e.properties.size(); ++k) {
        const PlyProperty& prop = e.properties[k];
        if (!prop.isList) {
          double v = body.Read(prop.type);
          for (int c = 0; c < 3; ++c)
            if (isVertex && xyz[c] == int(k)) p[c] = v;
          continue;
        }
        double n = body.Read(prop.countType);
        if (!(n >= 0) || n != std::floor(n) || n > double(data.size()))
          Fail(body.Line(), "invalid PLY list length");
        for (uint64_t j = 0; j < uint64_t(n); ++j) {
          double v = body.Read(prop.type);
          if (isFace && int(k) == indexList) {
            if (!(v >= 0) || v != std::floor(v) || v > 4294967295.0)
              Fail(body.Line(), "invalid face index");
            face.push_back(uint32_t(v));
          }
        }
      }
      if (isVertex) mesh->vertices.push_back(p);
      if (isFace) mesh->faces.push_back(std::move(face));
    }
  }
  for (size_t f = 0; f < mesh->faces.size(); ++f)
    for (uint32_t idx : mesh->faces[f])
      if (idx >= mesh->vertices.size())
        Fail(0, "face " + std::to_string(f) + ": index " + std::to_string(idx) + " out of range (" +
                    std::to_string(mesh->vertices.size()) + " vertices)");
}

// --- common -------------------------------------------------------------------------------------

// Merges consecutive repeated corners (cyclically); false when fewer than 3 remain.
bool CleanFace(std::vector<uint32_t>* face) {
  auto& f = *face;
  auto last = std::unique(f.begin(), f.end());
  f.erase(last, f.end());
  while (f.size() > 1 && f.front() == f.back()) f.pop_back();
  return f.size() >= 3;
}

bool ReadFile(const std::string& path, std::string* data, std::string* problem) {
  struct stat st;
  if (::stat(path.c_str(), &st) != 0) {
    *problem = "cannot open file";
    return false;
  }
  if (S_ISDIR(st.st_mode)) {
    *problem = "cannot open file: is a directory";
    return false;
  }
  // A device (a link to /dev/zero or /dev/urandom) never ends: it would be read up to the limit
  // (gigabytes, seconds). Pipes stay allowed (`bspcsg boolean union <(gen) b.stl`).
  if (S_ISCHR(st.st_mode) || S_ISBLK(st.st_mode)) {
    *problem = "cannot open file: not a regular file (a device)";
    return false;
  }
  if (S_ISREG(st.st_mode) && uint64_t(st.st_size) > kMaxFileBytes) {
    *problem = "file larger than 4 GiB";
    return false;
  }
  FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) {
    *problem = "cannot open file";
    return false;
  }
  data->clear();
  char buf[1 << 16];
  size_t n;
  if (S_ISREG(st.st_mode)) data->reserve(size_t(st.st_size));
  while ((n = std::fread(buf, 1, sizeof buf, f)) > 0) {
    if (data->size() + n > kMaxFileBytes) {  // checked first: no growth past the limit
      std::fclose(f);
      *problem = "file larger than 4 GiB";
      return false;
    }
    data->append(buf, n);
  }
  bool failed = std::ferror(f) != 0;
  std::fclose(f);
  if (failed) {
    *problem = "cannot read file";
    return false;
  }
  return true;
}

}  // namespace

std::string Printable(std::string_view s, size_t max) {
  std::string out;
  size_t i = 0;
  while (i < s.size() && out.size() < max) {
    const auto c = static_cast<unsigned char>(s[i]);
    // A UTF-8 sequence of n bytes, whole and with continuation bytes, is kept.
    size_t n = c < 0x80 ? 1 : (c >> 5) == 6 ? 2 : (c >> 4) == 14 ? 3 : (c >> 3) == 30 ? 4 : 0;
    bool ok = n > 0 && i + n <= s.size() && c >= 0x20 && c != 0x7f;
    for (size_t k = 1; ok && k < n; ++k) ok = (static_cast<unsigned char>(s[i + k]) >> 6) == 2;
    if (ok) {
      out.append(s.substr(i, n));
      i += n;
    } else {
      out.push_back('?');
      ++i;
    }
  }
  if (i < s.size()) out.append("...");
  return out;
}

MeshFormat FormatOfPath(const std::string& path, std::string* ext) {
  size_t slash = path.find_last_of('/');
  size_t dot = path.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) {
    ext->clear();
    return MeshFormat::kUnknown;
  }
  *ext = path.substr(dot);
  std::string lower = *ext;
  for (char& c : lower) c = char(std::tolower(static_cast<unsigned char>(c)));
  if (lower == ".stl") return MeshFormat::kStl;
  if (lower == ".off") return MeshFormat::kOff;
  if (lower == ".obj") return MeshFormat::kObj;
  if (lower == ".ply") return MeshFormat::kPly;
  if (lower == ".3mf") return MeshFormat::k3mf;
  if (lower == ".amf") return MeshFormat::kAmf;
  return MeshFormat::kUnknown;
}

std::string UnknownFormatProblem(const std::string& ext, bool reading) {
  const std::string known = reading ? ".stl .off .obj .ply .3mf .amf" : ".stl .off .obj .ply";
  if (ext.empty()) return "unknown mesh format (no extension; expected " + known + ")";
  return "unknown mesh format '" + ext + "' (expected " + known + ")";
}

bool ReadMesh(const std::string& path, PolyMesh* out, std::string* error) {
  auto fail = [&](size_t line, const std::string& problem) {
    *error = path;
    if (line) error->append(":").append(std::to_string(line));
    error->append(": error: ").append(problem);
    return false;
  };
  std::string ext;
  MeshFormat format = FormatOfPath(path, &ext);
  if (format == MeshFormat::kUnknown) return fail(0, UnknownFormatProblem(ext));
  std::string data, problem;
  if (!ReadFile(path, &data, &problem)) return fail(0, problem);
  std::string_view text = data;
  if (format != MeshFormat::kStl && text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);
  PolyMesh mesh;
  try {
    switch (format) {
      case MeshFormat::kStl:
        ParseStl(text, &mesh);
        break;
      case MeshFormat::kOff:
        ParseOff(text, &mesh);
        break;
      case MeshFormat::kObj:
        ParseObj(text, &mesh);
        break;
      case MeshFormat::kPly:
        ParsePly(text, &mesh);
        break;
      case MeshFormat::k3mf:
        Parse3mf(data, &mesh);
        break;
      case MeshFormat::kAmf:
        ParseAmf(text, &mesh);
        break;
      case MeshFormat::kUnknown:
        break;
    }
    for (size_t i = 0; i < mesh.vertices.size(); ++i) CheckFiniteCorner(mesh.vertices[i], i);
  } catch (const ParseError& e) {
    return fail(e.line, e.message);
  }
  size_t kept = 0;
  for (size_t i = 0; i < mesh.faces.size(); ++i) {
    if (!CleanFace(&mesh.faces[i])) continue;
    if (kept != i) mesh.faces[kept] = std::move(mesh.faces[i]);  // never self-move
    ++kept;
  }
  mesh.faces.resize(kept);
  if (mesh.faces.empty()) return fail(0, "file contains no triangles");
  *out = std::move(mesh);
  return true;
}

}  // namespace bspcsg::io
