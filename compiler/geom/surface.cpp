// geom/surface.cpp — surface(): height map readers (.dat text, PNG through stb_image) and the
// solid OpenSCAD 2021.01's SurfaceNode::createGeometry builds from them (facts from its
// documentation and source text: cell triangles, side quads, bottom polygon, min value − 1).
#include "geom/surface.h"

#define STB_IMAGE_IMPLEMENTATION
#define STB_IMAGE_STATIC
#define STBI_ONLY_PNG
#define STBI_NO_STDIO
#include <stb/stb_image.h>

#include <algorithm>
#include <cstring>
#include <fstream>
#include <iterator>
#include <map>
#include <sstream>

#include "geom/fragments.h"

namespace bspcsg::geom {

namespace {

// Largest image or matrix we build a solid of (4 triangles per cell: 2.4e8 faces at this size).
constexpr double kMaxCells = 6e7;
// Largest surface() file read (see ReadHeightMap).
constexpr uint64_t kMaxSurfaceFileBytes = uint64_t{256} << 20;

bool IsPng(const std::string& bytes) {
  static const unsigned char kSig[8] = {0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a};
  return bytes.size() >= 8 && std::memcmp(bytes.data(), kSig, 8) == 0;
}

// The solid has a vertex per value and one per cell centre: bounded as every primitive is
// (a 3000 x 3000 matrix, within kMaxCells, took minutes and gigabytes to build). Checked before
// the image is decoded or the matrix allocated.
bool TooManyCells(double rows, double columns, std::string* error) {
  if (2.0 * rows * columns <= kMaxPrimitiveVertices) return false;
  *error = "surface(): " + TooManyVertices(2.0 * rows * columns);
  return true;
}

Result<HeightMap> FromPng(const std::string& path, const std::string& bytes, bool invert) {
  int w = 0, h = 0, channels = 0;
  std::string error;
  // A few KiB of PNG can claim 30000 x 30000 pixels (3.6 GB decoded): its header first.
  if (stbi_info_from_memory(reinterpret_cast<const stbi_uc*>(bytes.data()),
                            static_cast<int>(bytes.size()), &w, &h, &channels) &&
      TooManyCells(h, w, &error))
    return Result<HeightMap>::Fail(error);
  unsigned char* px = stbi_load_from_memory(reinterpret_cast<const stbi_uc*>(bytes.data()),
                                            static_cast<int>(bytes.size()), &w, &h, &channels, 4);
  if (!px) return Result<HeightMap>::Fail("surface(): can't read PNG image '" + path + "'");
  HeightMap m;
  if (static_cast<double>(w) * h > kMaxCells) {
    stbi_image_free(px);
    return Result<HeightMap>::Fail("surface(): image too large (limit kMaxCells = 6e7 pixels)");
  }
  m.rows = h, m.columns = w;
  m.z.assign(static_cast<size_t>(w) * h, 0);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const unsigned char* p = px + 4 * (static_cast<size_t>(y) * w + x);
      double pixel = 0.2126 * p[0] + 0.7152 * p[1] + 0.0722 * p[2];
      // The image's top row is the map's last row (y grows upwards).
      m.z[static_cast<size_t>(h - 1 - y) * w + x] = 100.0 / 255 * (invert ? 1 - pixel : pixel);
    }
  stbi_image_free(px);
  return Success(std::move(m));
}

// One number as boost::lexical_cast<double> accepts it: the whole token must be consumed.
bool ParseNumber(const std::string& token, double* out) {
  std::istringstream s(token);
  s.imbue(std::locale::classic());
  s >> *out;
  return s && (s >> std::ws).eof();
}

Result<HeightMap> FromDat(const std::string& text, const std::string& path, std::string* warning) {
  std::map<std::pair<int, int>, double> data;
  int rows = 0, columns = 0;
  std::istringstream in(text);
  std::string line;
  bool stop = false;
  while (!stop && std::getline(in, line)) {
    size_t a = line.find_first_not_of(" \t\r\n\f\v");
    if (a == std::string::npos || line[a] == '#') continue;
    line = line.substr(a, line.find_last_not_of(" \t\r\n\f\v") + 1 - a);
    int col = 0;
    size_t i = 0;
    while (i < line.size()) {
      size_t s = line.find_first_not_of(" \t", i);
      if (s == std::string::npos) break;
      size_t e = line.find_first_of(" \t", s);
      if (e == std::string::npos) e = line.size();
      std::string token = line.substr(s, e - s);
      double v;
      if (!ParseNumber(token, &v)) {
        if (!in.eof())
          *warning = "Illegal value in '" + path +
                     "': bad lexical cast: source type value could "
                     "not be interpreted as target";
        stop = true;
        break;
      }
      data[{rows, col++}] = v;
      // Each value is a map entry (~80 bytes): stop reading a huge file once the values alone
      // are beyond the vertex budget (two vertices each).
      if (2.0 * double(data.size()) > kMaxPrimitiveVertices)
        return Result<HeightMap>::Fail(
            "surface(): too many values: more than " + std::to_string(data.size() - 1) +
            " in '" + path + "' (limit kMaxPrimitiveVertices = 1e+06, two vertices a value)");
      columns = std::max(columns, col);
      i = e;
    }
    if (stop) break;
    ++rows;
  }
  HeightMap m;
  int maxRow = 0;
  for (const auto& [k, v] : data) maxRow = std::max(maxRow, k.first + 1);
  m.rows = maxRow, m.columns = columns;
  if (std::string error; TooManyCells(m.rows, m.columns, &error))
    return Result<HeightMap>::Fail(error);
  if (static_cast<double>(m.rows) * m.columns > kMaxCells)
    return Result<HeightMap>::Fail("surface(): matrix too large (limit kMaxCells = 6e7 values)");
  m.z.assign(static_cast<size_t>(m.rows) * m.columns, 0);
  for (const auto& [k, v] : data) m.z[static_cast<size_t>(k.first) * m.columns + k.second] = v;
  return Success(std::move(m));
}

}  // namespace

Result<HeightMap> ReadHeightMap(const std::string& path, bool invert, std::string* warning) {
  warning->clear();
  std::ifstream f(path, std::ios::binary);
  if (!f) return Result<HeightMap>::Fail("surface(): cannot open file '" + path + "'");
  // Within kMaxPrimitiveVertices a PNG is at most a few MiB and a matrix a few tens of MiB of
  // text (5e5 values): a larger file is refused before it is read into memory.
  f.seekg(0, std::ios::end);
  if (std::streamoff size = f.tellg(); size > std::streamoff(kMaxSurfaceFileBytes))
    return Result<HeightMap>::Fail("surface(): file '" + path + "' too large: " +
                                   std::to_string(size) + " bytes (limit kMaxSurfaceFileBytes = " +
                                   std::to_string(kMaxSurfaceFileBytes) + ")");
  f.seekg(0, std::ios::beg);
  std::string bytes((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  Result<HeightMap> m = IsPng(bytes) ? FromPng(path, bytes, invert) : FromDat(bytes, path, warning);
  // The solid has a vertex per value and one per cell centre: bounded as every primitive is
  // (a 3000 x 3000 matrix, within kMaxCells, took minutes and gigabytes to build).
  if (m.Ok() && 2.0 * m.value.rows * m.value.columns > kMaxPrimitiveVertices)
    return Result<HeightMap>::Fail("surface(): " +
                                   TooManyVertices(2.0 * m.value.rows * m.value.columns));
  return m;
}

SurfaceMesh SurfaceSolid(const HeightMap& m, bool center) {
  SurfaceMesh out;
  const int rows = m.rows, cols = m.columns;
  if (rows < 2 || cols < 2) return out;
  double minVal = 0;
  for (double v : m.z) minVal = std::min(minVal, v - 1);
  const double ox = center ? -(cols - 1) / 2.0 : 0, oy = center ? -(rows - 1) / 2.0 : 0;
  std::map<std::array<double, 3>, int64_t> index;
  auto vtx = [&](double x, double y, double z) {
    std::array<double, 3> p{x, y, z};
    auto [it, fresh] = index.emplace(p, static_cast<int64_t>(out.points.size()));
    if (fresh) out.points.push_back(p);
    return it->second;
  };
  // Faces are written counter-clockwise from outside (OpenSCAD's PolySet order) and reversed
  // at the end into polyhedron() order.
  auto face = [&](std::vector<int64_t> f) { out.faces.push_back(std::move(f)); };
  for (int i = 1; i < rows; ++i)
    for (int j = 1; j < cols; ++j) {
      double v1 = m.At(i - 1, j - 1), v2 = m.At(i - 1, j), v3 = m.At(i, j - 1), v4 = m.At(i, j);
      double vx = (v1 + v2 + v3 + v4) / 4;
      int64_t a = vtx(ox + j - 1, oy + i - 1, v1), b = vtx(ox + j, oy + i - 1, v2);
      int64_t c = vtx(ox + j - 1, oy + i, v3), d = vtx(ox + j, oy + i, v4);
      int64_t mid = vtx(ox + j - 0.5, oy + i - 0.5, vx);
      face({a, b, mid});
      face({b, d, mid});
      face({d, c, mid});
      face({c, a, mid});
    }
  for (int i = 1; i < rows; ++i) {
    // x = 0 side (outward −x) and x = cols−1 side (outward +x).
    face({vtx(ox, oy + i - 1, minVal), vtx(ox, oy + i - 1, m.At(i - 1, 0)),
          vtx(ox, oy + i, m.At(i, 0)), vtx(ox, oy + i, minVal)});
    const double xr = ox + cols - 1;
    face({vtx(xr, oy + i, minVal), vtx(xr, oy + i, m.At(i, cols - 1)),
          vtx(xr, oy + i - 1, m.At(i - 1, cols - 1)), vtx(xr, oy + i - 1, minVal)});
  }
  for (int i = 1; i < cols; ++i) {
    face({vtx(ox + i, oy, minVal), vtx(ox + i, oy, m.At(0, i)), vtx(ox + i - 1, oy, m.At(0, i - 1)),
          vtx(ox + i - 1, oy, minVal)});
    const double yt = oy + rows - 1;
    face({vtx(ox + i - 1, yt, minVal), vtx(ox + i - 1, yt, m.At(rows - 1, i - 1)),
          vtx(ox + i, yt, m.At(rows - 1, i)), vtx(ox + i, yt, minVal)});
  }
  // Bottom: around the rectangle clockwise seen from above (counter-clockwise from below).
  std::vector<int64_t> bottom;
  for (int i = 0; i < cols - 1; ++i) bottom.push_back(vtx(ox + i, oy, minVal));
  for (int i = 0; i < rows - 1; ++i) bottom.push_back(vtx(ox + cols - 1, oy + i, minVal));
  for (int i = cols - 1; i > 0; --i) bottom.push_back(vtx(ox + i, oy + rows - 1, minVal));
  for (int i = rows - 1; i > 0; --i) bottom.push_back(vtx(ox, oy + i, minVal));
  std::reverse(bottom.begin(), bottom.end());
  face(std::move(bottom));
  for (auto& f : out.faces) std::reverse(f.begin(), f.end());
  return out;
}

}  // namespace bspcsg::geom
