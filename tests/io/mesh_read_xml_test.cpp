// tests/io/mesh_read_xml_test.cpp — reading 3MF and AMF: OpenSCAD 2021.01's own files (its 3MF
// is a ZIP64 package from lib3mf) give the mesh it wrote (counts, closed, volume), AMF objects
// with per-object indices, a zipped AMF, and hostile files: not a ZIP, truncated or bombed
// entries, indices out of range, missing coordinates, bad numbers — one error line each.
#include <gtest/gtest.h>
#include <zlib.h>

#include <cmath>
#include <string>

#include "io/io_test_util.h"
#include "mesh_check.h"
#include "mesh_io.h"

namespace bspcsg::io {
namespace {

using testing::ReadText;
using testing::TempDir;
using testing::WriteText;

const std::string kData = std::string(BSPCSG_TEST_DATA) + "/io/";

std::string ReadError(const std::string& path) {
  PolyMesh m;
  std::string error;
  EXPECT_FALSE(ReadMesh(path, &m, &error));
  return error;
}

void Put16(std::string* s, uint32_t v) { s->push_back(char(v & 0xff)), s->push_back(char(v >> 8)); }
void Put32(std::string* s, uint32_t v) { Put16(s, v & 0xffff), Put16(s, v >> 16); }

// A one-entry ZIP: `packed` stored (method 0) or already deflated (method 8), with the sizes
// and CRC given (so that tests can lie about them).
std::string OneEntryZip(const std::string& name, const std::string& packed, uint16_t method,
                        uint32_t size, uint32_t crc) {
  std::string z, central;
  auto common = [&](std::string* s) {
    Put16(s, 20), Put16(s, 0), Put16(s, method), Put16(s, 0), Put16(s, 0x21);
    Put32(s, crc), Put32(s, uint32_t(packed.size())), Put32(s, size);
    Put16(s, uint16_t(name.size())), Put16(s, 0);
  };
  Put32(&z, 0x04034b50), common(&z), z += name, z += packed;
  Put32(&central, 0x02014b50), Put16(&central, 20), common(&central);
  Put16(&central, 0), Put16(&central, 0), Put16(&central, 0), Put32(&central, 0),
      Put32(&central, 0);
  central += name;
  uint32_t at = uint32_t(z.size());
  z += central;
  Put32(&z, 0x06054b50), Put16(&z, 0), Put16(&z, 0), Put16(&z, 1), Put16(&z, 1);
  Put32(&z, uint32_t(central.size())), Put32(&z, at), Put16(&z, 0);
  return z;
}

std::string Deflated(const std::string& s) {
  z_stream z{};
  deflateInit2(&z, 9, Z_DEFLATED, -15, 9, Z_DEFAULT_STRATEGY);
  std::string out(deflateBound(&z, uLong(s.size())), '\0');
  z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(s.data()));
  z.avail_in = uInt(s.size());
  z.next_out = reinterpret_cast<Bytef*>(out.data());
  z.avail_out = uInt(out.size());
  deflate(&z, Z_FINISH);
  out.resize(z.total_out);
  deflateEnd(&z);
  return out;
}

uint32_t Crc(const std::string& s) {
  return uint32_t(crc32(0, reinterpret_cast<const Bytef*>(s.data()), uInt(s.size())));
}

double Volume(const PolyMesh& m) { return SignedVolume(Triangulate(m)); }

TEST(Read3mf, OpenscadZip64PackageGivesItsMesh) {
  PolyMesh m;
  std::string error;
  ASSERT_TRUE(ReadMesh(kData + "openscad_cube_minus_sphere.3mf", &m, &error)) << error;
  EXPECT_EQ(m.vertices.size(), 72u);
  EXPECT_EQ(m.faces.size(), 160u);
  EXPECT_TRUE(CheckEdges(Triangulate(m)).ClosedManifold());
  // 8 - the sphere's part inside the cube, OpenSCAD's 6 printed digits: 2.69589...
  EXPECT_NEAR(Volume(m), 2.6958956, 1e-6);
}

TEST(ReadAmf, OpenscadFileGivesItsMesh) {
  PolyMesh m;
  std::string error;
  ASSERT_TRUE(ReadMesh(kData + "openscad_cube_minus_sphere.amf", &m, &error)) << error;
  EXPECT_EQ(m.vertices.size(), 72u);
  EXPECT_EQ(m.faces.size(), 160u);
  EXPECT_TRUE(CheckEdges(Triangulate(m)).ClosedManifold());
  EXPECT_NEAR(Volume(m), 2.6958925, 1e-6);
}

constexpr const char* kTetraVertices =
    "<vertices>"
    "<vertex><coordinates><x>0</x><y>0</y><z>0</z></coordinates></vertex>"
    "<vertex><coordinates><x>1</x><y>0</y><z>0</z></coordinates></vertex>"
    "<vertex><coordinates><x>0</x><y>1</y><z>0</z></coordinates></vertex>"
    "<vertex><coordinates><x>0</x><y>0</y><z>+1e0</z></coordinates></vertex>"
    "</vertices>";
constexpr const char* kTetraVolume =
    "<volume><triangle><v1>0</v1><v2>2</v2><v3>1</v3></triangle>"
    "<triangle><v1>0</v1><v2>1</v2><v3>3</v3></triangle></volume>"
    "<!-- a comment <triangle> --><volume materialid=\"2\">"
    "<triangle><v1>0</v1><v2>3</v2><v3>2</v3></triangle>"
    "<triangle><v1> 1 </v1><v2>2</v2><v3>3</v3></triangle></volume>";

std::string Amf(int objects) {
  std::string s = "<?xml version=\"1.0\"?>\n<amf unit=\"millimeter\">";
  for (int i = 0; i < objects; ++i)
    s += "<object id=\"" + std::to_string(i) + "\"><mesh>" + kTetraVertices + kTetraVolume +
         "</mesh></object>";
  return s + "</amf>\n";
}

TEST(ReadAmf, TwoObjectsIndexTheirOwnVertices) {
  TempDir dir;
  WriteText(dir / "t.amf", Amf(2));
  PolyMesh m;
  std::string error;
  ASSERT_TRUE(ReadMesh(dir / "t.amf", &m, &error)) << error;
  ASSERT_EQ(m.vertices.size(), 8u);
  ASSERT_EQ(m.faces.size(), 8u);
  EXPECT_EQ(m.faces[4], (std::vector<uint32_t>{4, 6, 5}));
  EXPECT_EQ(m.faces[7], (std::vector<uint32_t>{5, 6, 7}));
  EXPECT_DOUBLE_EQ(Volume(m), 2.0 / 6);
}

TEST(ReadAmf, ZippedAmfIsRead) {
  TempDir dir;
  std::string amf = Amf(1);
  WriteText(dir / "z.amf", OneEntryZip("z.amf", Deflated(amf), 8, uint32_t(amf.size()), Crc(amf)));
  PolyMesh m;
  std::string error;
  ASSERT_TRUE(ReadMesh(dir / "z.amf", &m, &error)) << error;
  EXPECT_EQ(m.faces.size(), 4u);
  EXPECT_DOUBLE_EQ(Volume(m), 1.0 / 6);
}

TEST(ReadAmf, HostileFilesGiveOneErrorLine) {
  TempDir dir;
  auto expect = [&](const std::string& text, const std::string& problem) {
    WriteText(dir / "h.amf", text);
    EXPECT_EQ(ReadError(dir / "h.amf"), dir / "h.amf: error: " + problem) << text;
  };
  std::string amf = Amf(1);
  std::string big = amf;
  big.replace(big.find("<v1> 1 </v1>"), 12, "<v1>4</v1>");
  expect(big, "triangle index 4 out of range (4 vertices)");
  std::string nan = amf;
  nan.replace(nan.find("<x>1</x>"), 8, "<x>nan</x>");
  expect(nan, "non-finite coordinate in a <vertex>");
  std::string word = amf;
  word.replace(word.find("<x>1</x>"), 8, "<x>1mm</x>");
  expect(word, "bad number '1mm' in a <vertex>");
  std::string noZ = amf;
  noZ.replace(noZ.find("<z>+1e0</z>"), 11, "");
  expect(noZ, "a <vertex> without x, y, z");
  expect("<html></html>", "not an AMF file (no <amf> element)");
  expect("<amf><object><mesh><vertices><vertex", "malformed XML: unterminated tag <vertex>");
  expect("<amf><!-- never closed", "malformed XML: unterminated '<!--'");
  expect("<amf></amf>", "file contains no triangles");
}

TEST(Read3mf, HostileFilesGiveOneErrorLine) {
  TempDir dir;
  auto expect = [&](const std::string& bytes, const std::string& problem) {
    WriteText(dir / "h.3mf", bytes);
    EXPECT_EQ(ReadError(dir / "h.3mf"), dir / "h.3mf: error: " + problem);
  };
  expect("<model/>", "not a 3MF file (not a ZIP package)");
  const std::string model =
      "<model><resources><object id=\"1\"><mesh><vertices><vertex x=\"0\" y=\"0\" z=\"0\"/>"
      "</vertices><triangles><triangle v1=\"0\" v2=\"0\" v3=\"1\"/></triangles></mesh></object>"
      "</resources></model>";
  std::string zip = OneEntryZip("3D/3dmodel.model", model, 0, uint32_t(model.size()), Crc(model));
  expect(zip, "triangle index 1 out of range (1 vertices)");
  expect(OneEntryZip("other.xml", model, 0, uint32_t(model.size()), Crc(model)),
         "not a 3MF package (no model part '3D/3dmodel.model')");
  expect(zip.substr(0, zip.size() - 30), "corrupt ZIP archive (no end of central directory)");
  // A "bomb": 10 MB of zeros declared as 100 bytes; inflation stops at the declared size.
  std::string zeros(10 << 20, '\0');
  expect(OneEntryZip("3D/3dmodel.model", Deflated(zeros), 8, 100, Crc(zeros)),
         "corrupt ZIP entry '3D/3dmodel.model'");
  // A tiny entry that claims 4 GB: refused before any allocation (deflate expands <= 1032:1).
  expect(OneEntryZip("3D/3dmodel.model", Deflated(model), 8, 0xfffffff0u, Crc(model)),
         "corrupt ZIP entry '3D/3dmodel.model'");
  expect(OneEntryZip("3D/3dmodel.model", Deflated(model), 8, 1u << 30, Crc(model)),
         "corrupt ZIP entry '3D/3dmodel.model'");
  expect(OneEntryZip("3D/3dmodel.model", model, 12, uint32_t(model.size()), Crc(model)),
         "ZIP entry '3D/3dmodel.model' uses compression method 12 (only stored and deflate are "
         "supported)");
}

}  // namespace
}  // namespace bspcsg::io
