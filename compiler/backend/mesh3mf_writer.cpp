// mesh3mf_writer.cpp — 3MF (3D Manufacturing Format, core spec 1.x) and AMF (ASTM 52915) output
// of the result mesh, the formats slicers read with units and colors. 3MF: an OPC package (ZIP,
// zip_writer.h) of [Content_Types].xml, _rels/.rels and 3D/3dmodel.model with one mesh object in
// millimetres; with colors, one <basematerials> group whose bases are the mesh's materials in
// order (object default pindex 0, triangles of other materials carry pid/p1). AMF: plain XML,
// one <volume> per material that has triangles, each with its <material> color. Coordinates in
// shortest round-trip form; the files are deterministic.
#include <cmath>
#include <cstdio>
#include <string>

#include "backend.h"
#include "number_text.h"
#include "output_file.h"
#include "zip_writer.h"

namespace bspcsg::backend {
namespace {

// Colors are worth writing unless the mesh is all OpenSCAD's default (the 2021.01 exports do
// not write colors at all).
bool HasColors(const TriMesh& mesh) {
  return mesh.materials.size() > 1 ||
         (mesh.materials.size() == 1 && !(mesh.materials[0] == Color{}));
}

uint32_t MaterialOf(const TriMesh& mesh, size_t t) {
  return mesh.triangleMaterial.empty() ? 0 : mesh.triangleMaterial[t];
}

std::string Hex(const Color& c) {
  auto byte = [](float v) { return int(std::lround(std::fmin(std::fmax(v, 0.0f), 1.0f) * 255)); };
  char buf[16];
  std::snprintf(buf, sizeof buf, "#%02X%02X%02X%02X", byte(c.r), byte(c.g), byte(c.b), byte(c.a));
  return buf;
}

bool Finite(const TriMesh& mesh, const std::string& path, std::string* error) {
  for (const Vec3& v : mesh.vertices)
    if (!std::isfinite(v[0]) || !std::isfinite(v[1]) || !std::isfinite(v[2])) {
      *error = path + ": error: the mesh has a non-finite coordinate";
      return false;
    }
  return true;
}

}  // namespace

std::string Encode3mfModel(const TriMesh& mesh) {
  const bool colors = HasColors(mesh);
  std::string s =
      "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      "<model unit=\"millimeter\" xml:lang=\"en-US\" "
      "xmlns=\"http://schemas.microsoft.com/3dmanufacturing/core/2015/02\">\n"
      " <metadata name=\"Application\">bspcsg</metadata>\n"
      " <resources>\n";
  if (colors) {
    s += "  <basematerials id=\"1\">\n";
    for (size_t i = 0; i < mesh.materials.size(); ++i)
      s += "   <base name=\"color " + std::to_string(i) + "\" displaycolor=\"" +
           Hex(mesh.materials[i]) + "\"/>\n";
    s += "  </basematerials>\n";
  }
  s += colors ? "  <object id=\"2\" type=\"model\" pid=\"1\" pindex=\"0\">\n"
              : "  <object id=\"2\" type=\"model\">\n";
  s += "   <mesh>\n    <vertices>\n";
  for (const Vec3& v : mesh.vertices) {
    s += "     <vertex x=\"";
    AppendNumber(&s, v[0]);
    s += "\" y=\"";
    AppendNumber(&s, v[1]);
    s += "\" z=\"";
    AppendNumber(&s, v[2]);
    s += "\"/>\n";
  }
  s += "    </vertices>\n    <triangles>\n";
  for (size_t t = 0; t < mesh.triangles.size(); ++t) {
    const auto& tri = mesh.triangles[t];
    s += "     <triangle v1=\"" + std::to_string(tri[0]) + "\" v2=\"" + std::to_string(tri[1]) +
         "\" v3=\"" + std::to_string(tri[2]) + "\"";
    if (uint32_t m = MaterialOf(mesh, t); colors && m != 0)
      s += " pid=\"1\" p1=\"" + std::to_string(m) + "\"";
    s += "/>\n";
  }
  s += "    </triangles>\n   </mesh>\n  </object>\n </resources>\n"
       " <build>\n  <item objectid=\"2\"/>\n </build>\n</model>\n";
  return s;
}

bool Write3mf(const TriMesh& mesh, const std::string& path, std::string* error) {
  if (!Finite(mesh, path, error)) return false;
  std::vector<ZipEntry> entries = {
      {"[Content_Types].xml",
       "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
       "<Types xmlns=\"http://schemas.openxmlformats.org/package/2006/content-types\">\n"
       " <Default Extension=\"rels\" "
       "ContentType=\"application/vnd.openxmlformats-package.relationships+xml\"/>\n"
       " <Default Extension=\"model\" "
       "ContentType=\"application/vnd.ms-package.3dmanufacturing-3dmodel+xml\"/>\n"
       "</Types>\n"},
      {"_rels/.rels",
       "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
       "<Relationships xmlns=\"http://schemas.openxmlformats.org/package/2006/relationships\">\n"
       " <Relationship Target=\"/3D/3dmodel.model\" Id=\"rel0\" "
       "Type=\"http://schemas.microsoft.com/3dmanufacturing/2013/01/3dmodel\"/>\n"
       "</Relationships>\n"},
      {"3D/3dmodel.model", Encode3mfModel(mesh)},
  };
  std::string bytes;
  if (!BuildZip(entries, &bytes, error)) {
    *error = path + ": error: " + *error;
    return false;
  }
  return WriteOutputFile(path, bytes, error);
}

std::string EncodeAmf(const TriMesh& mesh) {
  const bool colors = HasColors(mesh);
  std::string s =
      "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      "<amf unit=\"millimeter\" version=\"1.1\">\n"
      " <metadata type=\"producer\">bspcsg</metadata>\n"
      " <object id=\"0\">\n  <mesh>\n   <vertices>\n";
  for (const Vec3& v : mesh.vertices) {
    s += "    <vertex><coordinates><x>";
    AppendNumber(&s, v[0]);
    s += "</x><y>";
    AppendNumber(&s, v[1]);
    s += "</y><z>";
    AppendNumber(&s, v[2]);
    s += "</z></coordinates></vertex>\n";
  }
  s += "   </vertices>\n";
  const size_t groups = colors ? mesh.materials.size() : 1;
  for (size_t m = 0; m < groups; ++m) {
    std::string tris;
    for (size_t t = 0; t < mesh.triangles.size(); ++t) {
      if (colors && MaterialOf(mesh, t) != m) continue;
      const auto& tri = mesh.triangles[t];
      tris += "    <triangle><v1>" + std::to_string(tri[0]) + "</v1><v2>" + std::to_string(tri[1]) +
              "</v2><v3>" + std::to_string(tri[2]) + "</v3></triangle>\n";
    }
    if (tris.empty()) continue;
    s += colors ? "   <volume materialid=\"" + std::to_string(m + 1) + "\">\n" : "   <volume>\n";
    s += tris + "   </volume>\n";
  }
  s += "  </mesh>\n </object>\n";
  if (colors)
    for (size_t m = 0; m < mesh.materials.size(); ++m) {
      const Color& c = mesh.materials[m];
      s += " <material id=\"" + std::to_string(m + 1) + "\"><color><r>";
      AppendNumber(&s, c.r);
      s += "</r><g>";
      AppendNumber(&s, c.g);
      s += "</g><b>";
      AppendNumber(&s, c.b);
      s += "</b><a>";
      AppendNumber(&s, c.a);
      s += "</a></color></material>\n";
    }
  s += "</amf>\n";
  return s;
}

bool WriteAmf(const TriMesh& mesh, const std::string& path, std::string* error) {
  return Finite(mesh, path, error) && WriteOutputFile(path, EncodeAmf(mesh), error);
}

}  // namespace bspcsg::backend
