// tests/geom/geom_test_util.h — shared checks for geom tests: OpenSCAD OFF/SVG readers, number
// comparison at OpenSCAD's print precision, closed-manifold and volume checks.
#pragma once
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>

#include "bspcsg/mesh.h"
#include "geom/polygon2d.h"

namespace geomtest {

inline std::string DataPath(const std::string& name) {
  return std::string(BSPCSG_GEOM_DATA) + "/" + name;
}

inline std::string ReadText(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// OFF as OpenSCAD 2021.01 writes it ("OFF V F 0", vertices, "n i0 i1 ...").
inline bool ReadOff(const std::string& path, bspcsg::PolyMesh* mesh) {
  std::ifstream in(path);
  std::string magic;
  size_t nv, nf, ne;
  if (!(in >> magic >> nv >> nf >> ne) || magic != "OFF") return false;
  mesh->vertices.resize(nv);
  for (auto& v : mesh->vertices) in >> v[0] >> v[1] >> v[2];
  mesh->faces.resize(nf);
  for (auto& f : mesh->faces) {
    size_t n;
    in >> n;
    f.resize(n);
    for (auto& i : f) in >> i;
  }
  return bool(in);
}

// The outlines of OpenSCAD's SVG export ("M x,-y L x,-y ... z" per outline; y is negated).
inline std::vector<bspcsg::geom::Outline2d> ReadSvg(const std::string& path) {
  std::string text = ReadText(path);
  std::vector<bspcsg::geom::Outline2d> out;
  size_t start = text.find("d=\"");
  if (start == std::string::npos) return out;
  std::string d = text.substr(start + 3, text.find('"', start + 3) - start - 3);
  std::regex tok("([ML])\\s*([-0-9.e+]+),([-0-9.e+]+)");
  for (auto it = std::sregex_iterator(d.begin(), d.end(), tok); it != std::sregex_iterator();
       ++it) {
    if ((*it)[1] == "M") out.emplace_back();
    out.back().vertices.push_back({std::stod((*it)[2]), -std::stod((*it)[3])});
  }
  return out;
}

// Is `ours` what OpenSCAD would print as `printed` (6 significant digits)?
inline bool SamePrinted(double ours, double printed) {
  if (printed == 0) return ours == 0;
  return std::fabs(ours - printed) <= 5.0000001e-6 * std::fabs(printed);
}

inline void ExpectClosed(const bspcsg::PolyMesh& m) {
  bspcsg::EdgeReport r = bspcsg::CheckEdges(bspcsg::Triangulate(m));
  EXPECT_TRUE(r.ClosedManifold()) << "boundary " << r.boundaryEdges << " nonmanifold "
                                  << r.nonManifoldEdges << " misoriented " << r.misorientedEdges
                                  << " degenerate " << r.degenerateTriangles;
}

inline double Volume(const bspcsg::PolyMesh& m) {
  return bspcsg::SignedVolume(bspcsg::Triangulate(m));
}

}  // namespace geomtest
