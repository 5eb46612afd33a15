// tests/backend/mesh3mf_test.cpp — 3MF and AMF: the model XML exactly (tetrahedron, with and
// without colors), and the .3mf package read back with zlib: three entries with the expected
// names, CRCs that match, inflated contents equal to what was encoded, byte-identical reruns.
#include <gtest/gtest.h>
#include <zlib.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <string>

#include "backend.h"
#include "test_meshes.h"

namespace bspcsg::backend {
namespace {
using testing::Tetra;
using testing::TwoMaterialCube;

std::string ReadBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

uint32_t Get(const std::string& s, size_t at, int bytes) {
  uint32_t v = 0;
  for (int i = bytes - 1; i >= 0; --i) v = (v << 8) | uint8_t(s[at + i]);
  return v;
}

// The entries of a ZIP written by BuildZip (local headers in order), inflated and CRC-checked.
std::map<std::string, std::string> Unzip(const std::string& zip) {
  std::map<std::string, std::string> files;
  size_t at = 0;
  while (at + 30 <= zip.size() && Get(zip, at, 4) == 0x04034b50) {
    EXPECT_EQ(Get(zip, at + 8, 2), 8u);  // deflate
    uint32_t crc = Get(zip, at + 14, 4), packed = Get(zip, at + 18, 4), size = Get(zip, at + 22, 4);
    uint32_t nameLength = Get(zip, at + 26, 2), extra = Get(zip, at + 28, 2);
    std::string name = zip.substr(at + 30, nameLength);
    std::string data(size, '\0');
    z_stream z{};
    EXPECT_EQ(inflateInit2(&z, -15), Z_OK);
    z.next_in =
        reinterpret_cast<Bytef*>(const_cast<char*>(zip.data() + at + 30 + nameLength + extra));
    z.avail_in = packed;
    z.next_out = reinterpret_cast<Bytef*>(data.data());
    z.avail_out = size;
    EXPECT_EQ(inflate(&z, Z_FINISH), Z_STREAM_END) << name;
    inflateEnd(&z);
    EXPECT_EQ(uint32_t(crc32(0, reinterpret_cast<const Bytef*>(data.data()), size)), crc) << name;
    files[name] = data;
    at += 30 + nameLength + extra + packed;
  }
  EXPECT_EQ(Get(zip, at, 4), 0x02014b50u);  // the central directory follows
  EXPECT_EQ(Get(zip, zip.size() - 22, 4), 0x06054b50u);
  EXPECT_EQ(Get(zip, zip.size() - 22 + 10, 2), files.size());
  return files;
}

TEST(Mesh3mf, TetraModelWithoutColors) {
  TriMesh m = Tetra();
  m.vertices[1][0] = 0.1;  // shortest round-trip text
  EXPECT_EQ(Encode3mfModel(m),
            "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
            "<model unit=\"millimeter\" xml:lang=\"en-US\" "
            "xmlns=\"http://schemas.microsoft.com/3dmanufacturing/core/2015/02\">\n"
            " <metadata name=\"Application\">bspcsg</metadata>\n"
            " <resources>\n"
            "  <object id=\"2\" type=\"model\">\n"
            "   <mesh>\n    <vertices>\n"
            "     <vertex x=\"0\" y=\"0\" z=\"0\"/>\n"
            "     <vertex x=\"0.1\" y=\"0\" z=\"0\"/>\n"
            "     <vertex x=\"0\" y=\"1\" z=\"0\"/>\n"
            "     <vertex x=\"0\" y=\"0\" z=\"1\"/>\n"
            "    </vertices>\n    <triangles>\n"
            "     <triangle v1=\"0\" v2=\"2\" v3=\"1\"/>\n"
            "     <triangle v1=\"0\" v2=\"1\" v3=\"3\"/>\n"
            "     <triangle v1=\"0\" v2=\"3\" v3=\"2\"/>\n"
            "     <triangle v1=\"1\" v2=\"2\" v3=\"3\"/>\n"
            "    </triangles>\n   </mesh>\n  </object>\n </resources>\n"
            " <build>\n  <item objectid=\"2\"/>\n </build>\n</model>\n");
}

TEST(Mesh3mf, ColorsBecomeBaseMaterials) {
  TriMesh m = Tetra();
  m.materials = {Color{}, Color{1, 0, 0, 0.5f}};
  m.triangleMaterial = {0, 1, 0, 1};
  std::string x = Encode3mfModel(m);
  EXPECT_NE(x.find("  <basematerials id=\"1\">\n"
                   "   <base name=\"color 0\" displaycolor=\"#F9D72CFF\"/>\n"
                   "   <base name=\"color 1\" displaycolor=\"#FF000080\"/>\n"
                   "  </basematerials>\n"
                   "  <object id=\"2\" type=\"model\" pid=\"1\" pindex=\"0\">\n"),
            std::string::npos)
      << x;
  EXPECT_NE(x.find("<triangle v1=\"0\" v2=\"2\" v3=\"1\"/>\n"), std::string::npos);
  EXPECT_NE(x.find("<triangle v1=\"0\" v2=\"1\" v3=\"3\" pid=\"1\" p1=\"1\"/>\n"),
            std::string::npos);
  std::string amf = EncodeAmf(m);
  EXPECT_NE(amf.find("   <volume materialid=\"2\">\n"
                     "    <triangle><v1>0</v1><v2>1</v2><v3>3</v3></triangle>\n"
                     "    <triangle><v1>1</v1><v2>2</v2><v3>3</v3></triangle>\n"
                     "   </volume>\n"),
            std::string::npos)
      << amf;
  EXPECT_NE(amf.find(" <material id=\"2\"><color><r>1</r><g>0</g><b>0</b><a>0.5</a></color>"
                     "</material>\n"),
            std::string::npos)
      << amf;
  EXPECT_NE(amf.find("<vertex><coordinates><x>1</x><y>0</y><z>0</z></coordinates></vertex>\n"),
            std::string::npos);
}

TEST(Mesh3mf, PackageUnzipsToItsParts) {
  TriMesh m = TwoMaterialCube();
  std::string dir = ::testing::TempDir();
  std::string a = dir + "/mesh3mf_a.3mf", b = dir + "/mesh3mf_b.3mf", error;
  ASSERT_TRUE(Write3mf(m, a, &error)) << error;
  ASSERT_TRUE(WriteBackendFormat(m, Format::k3mf, ExportOptions{}, b, &error)) << error;
  std::string bytes = ReadBytes(a);
  EXPECT_TRUE(bytes == ReadBytes(b));  // deterministic
  std::map<std::string, std::string> files = Unzip(bytes);
  ASSERT_EQ(files.size(), 3u);
  EXPECT_EQ(files["3D/3dmodel.model"], Encode3mfModel(m));
  EXPECT_NE(files["[Content_Types].xml"].find(
                "ContentType=\"application/vnd.ms-package.3dmanufacturing-3dmodel+xml\""),
            std::string::npos);
  EXPECT_NE(files["_rels/.rels"].find("Target=\"/3D/3dmodel.model\""), std::string::npos);
  std::filesystem::remove(a);
  std::filesystem::remove(b);
}

TEST(Mesh3mf, NonFiniteVertexIsRefusedAndNothingWritten) {
  TriMesh m = Tetra();
  m.vertices[2][1] = std::nan("");
  std::string path = ::testing::TempDir() + "/mesh3mf_nan.3mf", error;
  EXPECT_FALSE(Write3mf(m, path, &error));
  EXPECT_EQ(error, path + ": error: the mesh has a non-finite coordinate");
  EXPECT_FALSE(std::filesystem::exists(path));
  EXPECT_FALSE(WriteAmf(m, path + ".amf", &error));
  EXPECT_FALSE(std::filesystem::exists(path + ".amf"));
}

}  // namespace
}  // namespace bspcsg::backend
