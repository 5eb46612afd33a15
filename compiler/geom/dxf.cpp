// geom/dxf.cpp — DXF reader: group-code pairs → entities → grid-snapped segments → chained
// paths → outlines. Facts from OpenSCAD 2021.01's DxfData (documentation and source text): the
// 2^-10 grid (OpenSCAD's coarse grid) with snapping to an occupied neighbour cell, fragments of
// circles and arcs from get_fragments_from_r (arcs: ceil(n·sweep/360)), ellipses from the major
// axis vector and ratio, INSERT as scale (41/42), rotation (50) and insertion point, open paths
// first (from an end no other segment touches), then closed ones, each outline in reverse path
// order. POLYLINE/VERTEX/SEQEND is read too (OpenSCAD 2021.01 reports it as unsupported).
#include "geom/dxf.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <utility>

namespace bspcsg::geom {

namespace {

// The grid DXF points are snapped to (OpenSCAD's coarse grid): points closer than this are one
// point. Measured on OpenSCAD 2021.01's own output: its DXF vertices are multiples of 2^-10
// (1.8359375, 19.916015625 for an arc point at 1.835986, 19.915551), rounded to nearest.
constexpr double kGrid = 1.0 / 1024;
// Segments one drawing may produce (a circle of kMaxFragments is 1e5): beyond it we refuse.
constexpr size_t kMaxSegments = 50000000;

using Cell = std::pair<int64_t, int64_t>;

struct Segment {
  Cell p[2];
  bool disabled = false;
};

class Grid {
 public:
  // Grid2d::align: the nearest cell, or an occupied neighbour (smallest Manhattan distance,
  // first found in x-major order) when the cell itself is empty.
  Cell Align(double x, double y) {
    int64_t ix = static_cast<int64_t>(std::round(x / kGrid));
    int64_t iy = static_cast<int64_t>(std::round(y / kGrid));
    if (cells_.find({ix, iy}) == cells_.end()) {
      int dist = 10;
      int64_t bx = ix, by = iy;
      for (int64_t jx = ix - 1; jx <= ix + 1; ++jx)
        for (int64_t jy = iy - 1; jy <= iy + 1; ++jy) {
          if (cells_.find({jx, jy}) == cells_.end()) continue;
          int d = static_cast<int>(std::llabs(ix - jx) + std::llabs(iy - jy));
          if (d < dist) dist = d, bx = jx, by = jy;
        }
      ix = bx, iy = by;
    }
    cells_[{ix, iy}];
    return {ix, iy};
  }
  std::vector<int>& At(const Cell& c) { return cells_[c]; }

 private:
  std::map<Cell, std::vector<int>> cells_;
};

struct Reader {
  explicit Reader(const DxfOptions& o) : opt(o) {}
  const DxfOptions& opt;
  Grid grid;
  std::vector<Segment> lines;                                        // entities
  std::map<std::string, std::vector<std::pair<Vec2, Vec2>>> blocks;  // block-local, snapped
  bool inEntities = false, inBlocks = false;
  std::string currentBlock, layer;
  std::string error;

  bool LayerOk() const { return opt.layer.empty() || opt.layer == layer; }

  void AddLine(double x1, double y1, double x2, double y2) {
    if (!inEntities && !inBlocks) return;
    if (inEntities && !LayerOk()) return;
    if (lines.size() >= kMaxSegments) {
      error = "import(): too many DXF segments (limit kMaxSegments = 5e7)";
      return;
    }
    Cell a = grid.Align(x1, y1), b = grid.Align(x2, y2);
    if (inEntities) {
      int idx = static_cast<int>(lines.size());
      grid.At(a).push_back(idx);
      grid.At(b).push_back(idx);
      lines.push_back({{a, b}});
    }
    if (inBlocks && !currentBlock.empty())
      blocks[currentBlock].push_back(
          {{a.first * kGrid, a.second * kGrid}, {b.first * kGrid, b.second * kGrid}});
  }

  int Frags(double r) {
    Result<int> n = Fragments(r, opt.fp);
    if (!n.Ok()) {
      error = "import(): " + n.error;
      return 0;
    }
    return n.value;
  }
};

// Path of cells from segment `line`, entered at end `point`, following unused segments.
std::vector<Cell> Walk(Reader& rd, int line, int point) {
  std::vector<Cell> path{rd.lines[line].p[point]};
  while (true) {
    Cell ref = rd.lines[line].p[!point];
    path.push_back(ref);
    rd.lines[line].disabled = true;
    bool found = false;
    for (int k : rd.grid.At(ref)) {
      if (rd.lines[k].disabled) continue;
      if (rd.lines[k].p[0] == ref) {
        line = k, point = 0, found = true;
        break;
      }
      if (rd.lines[k].p[1] == ref) {
        line = k, point = 1, found = true;
        break;
      }
    }
    if (!found) return path;
  }
}

std::string Trim(const std::string& s) {
  size_t a = s.find_first_not_of(" \t\r\n");
  if (a == std::string::npos) return "";
  return s.substr(a, s.find_last_not_of(" \t\r\n") + 1 - a);
}

bool ParseInt(const std::string& s, int* out) {
  if (s.empty()) return false;
  char* end = nullptr;
  long v = std::strtol(s.c_str(), &end, 10);
  if (*end != 0) return false;
  *out = static_cast<int>(v);
  return true;
}

double ToDouble(const std::string& s) { return std::strtod(s.c_str(), nullptr); }

}  // namespace

Result<Polygon2d> ReadDxf(const std::string& path, const DxfOptions& opt,
                          std::vector<std::string>* warnings) {
  std::ifstream f(path);
  if (!f) return Result<Polygon2d>::Fail("import(): cannot open DXF file '" + path + "'");
  Reader rd(opt);
  std::string mode, name, iddata;
  int flags = 0;
  std::vector<double> xs, ys;
  double radius = 0, arcStart = 0, arcStop = 0, ellStart = 0, ellStop = 0;
  // POLYLINE … VERTEX … SEQEND: the vertices collected so far and the polyline's flags.
  bool inPolyline = false;
  int polyFlags = 0;
  std::string polyLayer;
  std::vector<Vec2> polyVerts;
  std::map<std::string, int> unsupported;
  std::vector<std::string> unsupportedOrder;

  std::string idLine, data;
  while (std::getline(f, idLine)) {
    if (!std::getline(f, data)) data.clear();
    idLine = Trim(idLine);
    data = Trim(data);
    int id;
    if (!ParseInt(idLine, &id)) {
      // Shown printable and short: a binary file would otherwise flood the terminal.
      std::string shown;
      for (char c : idLine.substr(0, 40)) shown += (c >= 32 && c < 127) ? c : '?';
      if (idLine.size() > 40) shown += "...";
      warnings->push_back("Illegal ID '" + shown + "' in \"" + path + "\".");
      break;
    }
    auto coord = [&](double v, double origin) {
      return rd.inBlocks ? v : (v - origin) * opt.scale;
    };
    switch (id) {
      case 0: {
        const int n = static_cast<int>(xs.size());
        if (mode == "SECTION") {
          rd.inEntities = iddata == "ENTITIES";
          rd.inBlocks = iddata == "BLOCKS";
        } else if (mode == "LINE") {
          if (n >= 2 && ys.size() >= 2) rd.AddLine(xs[0], ys[0], xs[1], ys[1]);
        } else if (mode == "LWPOLYLINE") {
          const int m = std::min<int>(n, static_cast<int>(ys.size()));
          for (int i = 1; i < m; ++i) rd.AddLine(xs[i - 1], ys[i - 1], xs[i], ys[i]);
          if ((flags & 1) && m > 0) rd.AddLine(xs[m - 1], ys[m - 1], xs[0], ys[0]);
        } else if (mode == "POLYLINE") {
          inPolyline = true;
          polyFlags = flags;
          polyLayer = rd.layer;
          polyVerts.clear();
        } else if (mode == "VERTEX" && inPolyline) {
          if (n >= 1 && !ys.empty()) polyVerts.push_back({xs[0], ys[0]});
        } else if (mode == "SEQEND" && inPolyline) {
          std::string saved = rd.layer;
          rd.layer = polyLayer;
          const int m = static_cast<int>(polyVerts.size());
          for (int i = 1; i < m; ++i)
            rd.AddLine(polyVerts[i - 1][0], polyVerts[i - 1][1], polyVerts[i][0], polyVerts[i][1]);
          if ((polyFlags & 1) && m > 0)
            rd.AddLine(polyVerts[m - 1][0], polyVerts[m - 1][1], polyVerts[0][0], polyVerts[0][1]);
          rd.layer = saved;
          inPolyline = false;
        } else if (mode == "CIRCLE" && n >= 1 && !ys.empty()) {
          int k = rd.Frags(radius);
          for (int i = 0; i < k; ++i) {
            double a1 = (2 * M_PI * i) / k, a2 = (2 * M_PI * (i + 1)) / k;
            rd.AddLine(std::cos(a1) * radius + xs[0], std::sin(a1) * radius + ys[0],
                       std::cos(a2) * radius + xs[0], std::sin(a2) * radius + ys[0]);
          }
        } else if (mode == "ARC" && n >= 1 && !ys.empty()) {
          int k = rd.Frags(radius);
          while (arcStart > arcStop) arcStop += 360.0;
          const double sweep = arcStop - arcStart;
          k = static_cast<int>(std::ceil(k * sweep / 360));
          for (int i = 0; i < k; ++i) {
            double a1 = (arcStart + (sweep * i) / k) * M_PI / 180.0;
            double a2 = (arcStart + (sweep * (i + 1)) / k) * M_PI / 180.0;
            rd.AddLine(std::cos(a1) * radius + xs[0], std::sin(a1) * radius + ys[0],
                       std::cos(a2) * radius + xs[0], std::sin(a2) * radius + ys[0]);
          }
        } else if (mode == "ELLIPSE" && n >= 2 && ys.size() >= 2) {
          while (ellStart > ellStop) ellStop += 2 * M_PI;
          const double cex = xs[1], cey = ys[1];  // major axis end, relative to the centre
          const double rMajor = std::sqrt(cex * cex + cey * cey);
          double cosv = std::clamp(cex / rMajor, -1.0, 1.0);
          double rot = std::acos(cosv);
          if (cey < 0.0) rot = 2 * M_PI - rot;
          const double rMinor = rMajor * radius;  // code 40 is the axis ratio here
          const double sweep = ellStop - ellStart;
          int k = rd.Frags(rMajor);
          k = static_cast<int>(std::ceil(k * sweep / (2 * M_PI)));
          double px = 0, py = 0;
          for (int i = 0; i <= k; ++i) {
            double a = ellStart + sweep * i / k;
            double x = std::cos(a) * rMajor, y = std::sin(a) * rMinor;
            double qx = std::cos(rot) * x - std::sin(rot) * y + xs[0];
            double qy = std::sin(rot) * x + std::cos(rot) * y + ys[0];
            if (i > 0) rd.AddLine(px, py, qx, qy);
            px = qx, py = qy;
          }
        } else if (mode == "INSERT" && n >= 1 && !ys.empty()) {
          // Scale in 41/42 (ellStart/ellStop), rotation in 50 (arcStart), as OpenSCAD reads them.
          const double a = arcStart * M_PI / 180.0;
          auto it = rd.blocks.find(iddata);
          if (it != rd.blocks.end()) {
            const auto segs = it->second;
            for (const auto& [p, q] : segs) {
              double lx1 = p[0] * ellStart, ly1 = p[1] * ellStop;
              double lx2 = q[0] * ellStart, ly2 = q[1] * ellStop;
              rd.AddLine((std::cos(a) * lx1 - std::sin(a) * ly1) * opt.scale + xs[0],
                         (std::sin(a) * lx1 + std::cos(a) * ly1) * opt.scale + ys[0],
                         (std::cos(a) * lx2 - std::sin(a) * ly2) * opt.scale + xs[0],
                         (std::sin(a) * lx2 + std::cos(a) * ly2) * opt.scale + ys[0]);
            }
          }
        } else if (mode == "BLOCK") {
          rd.currentBlock = iddata;
        } else if (mode == "ENDBLK") {
          rd.currentBlock.clear();
        } else if (mode == "ENDSEC" || mode.empty() || mode == "DIMENSION") {
          // DIMENSION feeds dxf_dim(), not the shape.
        } else if (rd.inBlocks || (rd.inEntities && rd.LayerOk())) {
          if (unsupported[mode]++ == 0) unsupportedOrder.push_back(mode);
        }
        if (!rd.error.empty()) return Result<Polygon2d>::Fail(rd.error);
        mode = data;
        rd.layer.clear();
        name.clear();
        iddata.clear();
        flags = 0;
        xs.clear();
        ys.clear();
        radius = arcStart = arcStop = ellStart = ellStop = 0;
        if (mode == "INSERT") ellStart = ellStop = 1.0;
        break;
      }
      case 1:
        name = data;
        break;
      case 2:
        iddata = data;
        break;
      case 8:
        rd.layer = data;
        break;
      case 10:
      case 11:
        xs.push_back(coord(ToDouble(data), opt.originX));
        break;
      case 20:
      case 21:
        ys.push_back(coord(ToDouble(data), opt.originY));
        break;
      case 40:
        radius = ToDouble(data);
        if (!rd.inBlocks) radius *= opt.scale;
        break;
      case 41:
        ellStart = ToDouble(data);
        break;
      case 42:
        ellStop = ToDouble(data);
        break;
      case 50:
        arcStart = ToDouble(data);
        break;
      case 51:
        arcStop = ToDouble(data);
        break;
      case 70:
        flags = std::atoi(data.c_str());
        break;
      default:
        break;
    }
  }
  for (const std::string& m : unsupportedOrder) {
    std::ostringstream s;
    s << "Unsupported DXF Entity '" << m << "' (" << unsupported[m] << ") in ";
    if (!opt.layer.empty()) s << "layer \"" << opt.layer << "\" of ";
    s << "\"" << path << "\".";
    warnings->push_back(s.str());
  }

  // Chain segments: open paths first (from an end that no other unused segment touches), then
  // closed ones from the lowest unused segment.
  std::vector<std::pair<std::vector<Cell>, bool>> paths;
  const int count = static_cast<int>(rd.lines.size());
  int remaining = count;
  auto enabledCount = [&] {
    int c = 0;
    for (const Segment& s : rd.lines) c += !s.disabled;
    return c;
  };
  while (remaining > 0) {
    int startLine = -1, startPoint = 0;
    for (int i = 0; i < count && startLine < 0; ++i) {
      if (rd.lines[i].disabled) continue;
      for (int j = 0; j < 2 && startLine < 0; ++j) {
        bool touched = false;
        for (int k : rd.grid.At(rd.lines[i].p[j]))
          if (k != i && !rd.lines[k].disabled) touched = true;
        if (!touched) startLine = i, startPoint = j;
      }
    }
    if (startLine < 0) break;
    paths.push_back({Walk(rd, startLine, startPoint), false});
    remaining = enabledCount();
  }
  for (int i = 0; i < count; ++i) {
    if (rd.lines[i].disabled) continue;
    paths.push_back({Walk(rd, i, 0), true});
  }

  Polygon2d out;
  for (const auto& [cells, closed] : paths) {
    Outline2d o;
    const size_t size = cells.size();
    const size_t end = closed ? size : size + 1;  // a closed path repeats its first point
    for (size_t j = 1; j < end; ++j) {
      const Cell& c = cells[size - j];
      o.vertices.push_back({c.first * kGrid, c.second * kGrid});
    }
    out.outlines.push_back(std::move(o));
  }
  return Success(std::move(out));
}

}  // namespace bspcsg::geom
