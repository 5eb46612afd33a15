// shape2d_writers.cpp — a 2D top-level object as SVG or DXF, the files OpenSCAD users export a
// 2D design to (laser cutters, CNC, drawings). The same structure as OpenSCAD 2021.01's:
// SVG one <path> of every outline ("M x,-y L ... z", y up as in the model, units mm, the page
// the bounding box widened to whole mm), DXF an R12 file: empty BLOCKS, one LINE per outline
// edge on layer 0 (OpenSCAD adds an OBJECTS section, which R12 does not have; ezdxf's audit
// removes it). Coordinates are written in the shortest form that reads back to the same double
// (OpenSCAD's 6 digits lose geometry).
#include <cmath>
#include <string>

#include "backend.h"
#include "number_text.h"
#include "output_file.h"

namespace bspcsg::backend {
namespace {

bool Finite(const std::vector<Outline2>& outlines, const std::string& path, std::string* error) {
  for (const Outline2& o : outlines)
    for (const auto& p : o)
      if (!std::isfinite(p[0]) || !std::isfinite(p[1])) {
        *error = path + ": error: the 2D object has a non-finite coordinate";
        return false;
      }
  return true;
}

bool Write(const std::string& path, const std::string& bytes, std::string* error) {
  return WriteOutputFile(path, bytes, error);
}

}  // namespace

std::string EncodeSvg(const std::vector<Outline2>& outlines) {
  double lo[2] = {0, 0}, hi[2] = {0, 0};
  bool first = true;
  for (const Outline2& o : outlines)
    for (const auto& p : o)
      for (int k = 0; k < 2; ++k) {
        lo[k] = first || p[k] < lo[k] ? p[k] : lo[k];
        hi[k] = first || p[k] > hi[k] ? p[k] : hi[k];
        if (k == 1) first = false;
      }
  // The page is the bounding box widened to whole millimetres, as OpenSCAD's: its import()
  // places a file by the page, so only this reads back where the shape was.
  for (int k = 0; k < 2; ++k) lo[k] = std::floor(lo[k]), hi[k] = std::ceil(hi[k]);
  std::string s =
      "<?xml version=\"1.0\" standalone=\"no\"?>\n"
      "<!DOCTYPE svg PUBLIC \"-//W3C//DTD SVG 1.1//EN\" "
      "\"http://www.w3.org/Graphics/SVG/1.1/DTD/svg11.dtd\">\n<svg width=\"";
  AppendNumber(&s, hi[0] - lo[0]);
  s += "mm\" height=\"";
  AppendNumber(&s, hi[1] - lo[1]);
  s += "mm\" viewBox=\"";
  AppendNumber(&s, lo[0]);
  s += ' ';
  AppendNumber(&s, -hi[1]);
  s += ' ';
  AppendNumber(&s, hi[0] - lo[0]);
  s += ' ';
  AppendNumber(&s, hi[1] - lo[1]);
  s += "\" xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\">\n<title>bspcsg model</title>\n"
       "<path d=\"\n";
  for (const Outline2& o : outlines) {
    if (o.empty()) continue;
    for (size_t i = 0; i < o.size(); ++i) {
      s += i == 0 ? "M " : " L ";
      AppendNumber(&s, o[i][0]);
      s += ',';
      AppendNumber(&s, -o[i][1]);
    }
    s += " z\n";
  }
  // Outer outlines run counter-clockwise and holes clockwise, so the default nonzero fill rule
  // leaves the holes open, as evenodd would.
  s += "\" stroke=\"black\" fill=\"lightgray\" stroke-width=\"0.5\"/>\n</svg>\n";
  return s;
}

std::string EncodeDxf(const std::vector<Outline2>& outlines) {
  std::string s = "  0\nSECTION\n  2\nBLOCKS\n  0\nENDSEC\n  0\nSECTION\n  2\nENTITIES\n";
  for (const Outline2& o : outlines)
    for (size_t i = 0; i < o.size(); ++i) {
      const auto& a = o[i];
      const auto& b = o[(i + 1) % o.size()];
      s += "  0\nLINE\n  8\n0\n 10\n";
      AppendNumber(&s, a[0]);
      s += "\n 20\n";
      AppendNumber(&s, a[1]);
      s += "\n 11\n";
      AppendNumber(&s, b[0]);
      s += "\n 21\n";
      AppendNumber(&s, b[1]);
      s += '\n';
    }
  s += "  0\nENDSEC\n  0\nEOF\n";
  return s;
}

bool WriteSvg(const std::vector<Outline2>& outlines, const std::string& path, std::string* error) {
  return Finite(outlines, path, error) && Write(path, EncodeSvg(outlines), error);
}

bool WriteDxf(const std::vector<Outline2>& outlines, const std::string& path, std::string* error) {
  return Finite(outlines, path, error) && Write(path, EncodeDxf(outlines), error);
}

}  // namespace bspcsg::backend
