// tests/io/mesh_io_test.cpp — ReadMesh/WriteMesh: round trips of every format, STL welding,
// OFF/OBJ/PLY dialects, and the exact error line of every bad input.
#include "mesh_io.h"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <numbers>

#include "io/io_test_util.h"
#include "mesh_check.h"

namespace bspcsg::io {
namespace {

using testing::Cube;
using testing::ReadText;
using testing::TempDir;
using testing::WriteText;

std::string Data(const std::string& name) { return std::string(BSPCSG_TEST_DATA) + "/" + name; }

// A closed tetrahedron with coordinates that need all 17 digits (and a subnormal, a -0).
TriMesh AwkwardTetra() {
  TriMesh m;
  m.vertices = {{0.1, 0.2, 0.30000000000000004},
                {1.0 / 3.0, -0.0, 4.9406564584124654e-324},
                {std::numbers::pi, 12345.678901234567, 1e-300},
                {-2.718281828459045, 7.0 / 11.0, 1e300}};
  m.triangles = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  return m;
}

void ExpectSameBits(const Vec3& a, const Vec3& b) {
  for (int k = 0; k < 3; ++k)
    EXPECT_EQ(std::bit_cast<uint64_t>(a[k]), std::bit_cast<uint64_t>(b[k]))
        << a[k] << " vs " << b[k];
}

// Every text format (and binary PLY) gives back the same doubles, bit for bit, and the same
// faces. (-0 survives in OFF/OBJ/PLY; STL welds -0 with 0 but keeps the first corner's bits.)
TEST(MeshIo, RoundTripBitExact) {
  TempDir dir;
  TriMesh m = AwkwardTetra();
  struct Case {
    const char* name;
    WriteOptions options;
  } cases[] = {{"t.off", {}},
               {"t.obj", {}},
               {"t.ply", {}},
               {"t_ascii.ply", {.asciiStl = false, .asciiPly = true}},
               {"t_ascii.stl", {.asciiStl = true}}};
  for (const auto& c : cases) {
    SCOPED_TRACE(c.name);
    std::string path = dir / c.name, error;
    ASSERT_TRUE(WriteMesh(path, m, &error, c.options)) << error;
    PolyMesh back;
    ASSERT_TRUE(ReadMesh(path, &back, &error)) << error;
    ASSERT_EQ(back.vertices.size(), m.vertices.size());
    ASSERT_EQ(back.faces.size(), m.triangles.size());
    for (size_t f = 0; f < m.triangles.size(); ++f) {
      ASSERT_EQ(back.faces[f].size(), 3u);
      for (int k = 0; k < 3; ++k)
        ExpectSameBits(back.vertices[back.faces[f][size_t(k)]],
                       m.vertices[m.triangles[f][size_t(k)]]);
    }
  }
}

TEST(MeshIo, BinaryStlRoundsToFloat) {
  TempDir dir;
  TriMesh m = AwkwardTetra();
  m.vertices[3][2] = 1e30;  // a float can't hold 1e300
  std::string path = dir / "t.stl", error;
  ASSERT_TRUE(WriteMesh(path, m, &error)) << error;
  EXPECT_EQ(ReadText(path).size(), 84u + 50u * 4u);
  PolyMesh back;
  ASSERT_TRUE(ReadMesh(path, &back, &error)) << error;
  ASSERT_EQ(back.vertices.size(), 4u);
  for (size_t f = 0; f < 4; ++f)
    for (int k = 0; k < 3; ++k) {
      const Vec3& want = m.vertices[m.triangles[f][size_t(k)]];
      const Vec3& got = back.vertices[back.faces[f][size_t(k)]];
      for (int c = 0; c < 3; ++c) EXPECT_EQ(got[c], double(float(want[c])));
    }
}

TEST(MeshIo, OffTextIsShortestRoundTrip) {
  TempDir dir;
  TriMesh m;
  m.vertices = {{0.1, 0, 1}, {1, 0, 0}, {0, 1, 0}};
  m.triangles = {{0, 1, 2}};
  std::string error;
  ASSERT_TRUE(WriteMesh(dir / "a.off", m, &error)) << error;
  EXPECT_EQ(ReadText(dir / "a.off"), "OFF\n3 1 0\n0.1 0 1\n1 0 0\n0 1 0\n3 0 1 2\n");
  ASSERT_TRUE(WriteMesh(dir / "a.obj", m, &error)) << error;
  EXPECT_EQ(ReadText(dir / "a.obj"), "# written by bspcsg\nv 0.1 0 1\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
}

// STL has no shared vertices: the 36 corners of a cube weld to 8 (+0 and -0 are one point).
TEST(MeshIo, StlWeldsExactlyEqualCorners) {
  TempDir dir;
  PolyMesh cube = Cube();
  cube.vertices[0] = {-0.0, 0.0, -0.0};
  std::string stl = "solid cube\n";
  auto corner = [&](uint32_t v, bool negZero) {
    Vec3 p = cube.vertices[v];
    std::ostringstream s;
    if (v == 0)
      s << (negZero ? "-0 0 -0" : "0 -0 0");
    else
      s << p[0] << " " << p[1] << " " << p[2];
    return s.str();
  };
  int n = 0;
  for (const auto& f : cube.faces)
    for (size_t i = 2; i < 4; ++i) {
      stl += "facet normal 0 0 0\n outer loop\n";
      for (uint32_t v : {f[0], f[i - 1], f[i]}) stl += "  vertex " + corner(v, n++ % 2 == 0) + "\n";
      stl += " endloop\nendfacet\n";
    }
  stl += "endsolid cube\n";
  WriteText(dir / "cube.stl", stl);
  PolyMesh m;
  std::string error, problem;
  ASSERT_TRUE(ReadMesh(dir / "cube.stl", &m, &error)) << error;
  EXPECT_EQ(m.vertices.size(), 8u);
  EXPECT_EQ(m.faces.size(), 12u);
  EXPECT_TRUE(ValidateClosedMesh(m, &problem)) << problem;
  EXPECT_DOUBLE_EQ(CheckClosedMesh(m).signedVolume, 1.0);
}

TEST(MeshIo, StlUppercaseExtensionAndBinaryStartingWithSolid) {
  TempDir dir;
  TriMesh m = AwkwardTetra();
  m.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  std::string bytes, error;
  ASSERT_TRUE(EncodeMesh("x.stl", m, &bytes, &error));
  bytes.replace(0, 5, "solid");  // some exporters start binary headers with "solid"
  WriteText(dir / "T.STL", bytes);
  PolyMesh back;
  ASSERT_TRUE(ReadMesh(dir / "T.STL", &back, &error)) << error;
  EXPECT_EQ(back.vertices.size(), 4u);
  EXPECT_EQ(back.faces.size(), 4u);
}

// goblet.off: UTF-8 BOM, "520 510" header without edge count, quads, 18 unused vertices.
TEST(MeshIo, OffWithBomAndNoEdgeCount) {
  PolyMesh m;
  std::string error, problem;
  ASSERT_TRUE(ReadMesh(Data("io/goblet.off"), &m, &error)) << error;
  EXPECT_EQ(m.vertices.size(), 520u);
  EXPECT_EQ(m.faces.size(), 510u);
  size_t quads = 0;
  for (const auto& f : m.faces) quads += f.size() == 4;
  EXPECT_EQ(quads, 490u);
  ASSERT_TRUE(ValidateClosedMesh(m, &problem)) << problem;
  EXPECT_NEAR(CheckClosedMesh(m).signedVolume, 0.08723, 5e-6);
  EXPECT_EQ(Triangulate(m).triangles.size(), 1000u);
}

TEST(MeshIo, OffCountsOnHeaderLineAndComments) {
  TempDir dir;
  WriteText(dir / "t.off",
            "OFF 4 4 6 # counts here\n# comment\n0 0 0\n1 0 0 0.5 0.5 0.5 1\n0 1 0\n\n0 0 1\n"
            "3 0 2 1\n3 0 1 3 255 0 0\n3 0 3 2\n3 1 2 3\n");
  PolyMesh m;
  std::string error, problem;
  ASSERT_TRUE(ReadMesh(dir / "t.off", &m, &error)) << error;
  EXPECT_EQ(m.vertices.size(), 4u);
  EXPECT_EQ(m.vertices[1], (Vec3{1, 0, 0}));
  ASSERT_EQ(m.faces.size(), 4u);
  EXPECT_EQ(m.faces[1], (std::vector<uint32_t>{0, 1, 3}));
  EXPECT_TRUE(ValidateClosedMesh(m, &problem)) << problem;
}

// OBJ: positions only from v/vt/vn, v//vn, v/vt and negative (relative) indices.
TEST(MeshIo, ObjPositionIndicesOnly) {
  TempDir dir;
  WriteText(dir / "t.obj",
            "mtllib x.mtl\no tetra\nv 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1 1.0\nvt 0 0\nvt 1 1\n"
            "vn 0 0 1\nusemtl red\ns off\nf 1/1/1 3/2/1 2/1/1\nf 1//1 2//1 4//1\nf 1/2 4/1 3/2\n"
            "f -3 -2 -1\n");
  PolyMesh m;
  std::string error, problem;
  ASSERT_TRUE(ReadMesh(dir / "t.obj", &m, &error)) << error;
  ASSERT_EQ(m.vertices.size(), 4u);
  ASSERT_EQ(m.faces.size(), 4u);
  EXPECT_EQ(m.faces[0], (std::vector<uint32_t>{0, 2, 1}));
  EXPECT_EQ(m.faces[2], (std::vector<uint32_t>{0, 3, 2}));
  EXPECT_EQ(m.faces[3], (std::vector<uint32_t>{1, 2, 3}));
  EXPECT_TRUE(ValidateClosedMesh(m, &problem)) << problem;
  EXPECT_DOUBLE_EQ(CheckClosedMesh(m).signedVolume, 1.0 / 6.0);
}

TEST(MeshIo, ObjQuadKnot) {
  PolyMesh m;
  std::string error, problem;
  ASSERT_TRUE(ReadMesh(Data("io/quadknot.obj"), &m, &error)) << error;
  EXPECT_EQ(m.vertices.size(), 1440u);
  EXPECT_EQ(m.faces.size(), 1440u);
  for (const auto& f : m.faces) ASSERT_EQ(f.size(), 4u);
  ASSERT_TRUE(ValidateClosedMesh(m, &problem)) << problem;
  EXPECT_NEAR(CheckClosedMesh(m).signedVolume / 1.057e6, 1.0, 1e-3);
}

template <typename T>
void Put(std::string* s, T v, bool bigEndian) {
  auto b = std::bit_cast<std::array<char, sizeof(T)>>(v);
  if (bigEndian) std::reverse(b.begin(), b.end());
  s->append(b.data(), b.size());
}

// Binary PLY of either byte order with float coordinates, extra properties and an extra element.
TEST(MeshIo, PlyBinaryBothEndiansWithExtraProperties) {
  TempDir dir;
  const float pts[4][3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1.5f}};
  const int tris[4][3] = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  for (bool big : {false, true}) {
    SCOPED_TRACE(big ? "big endian" : "little endian");
    std::string s = std::string("ply\nformat ") +
                    (big ? "binary_big_endian" : "binary_little_endian") +
                    " 1.0\ncomment x\nelement vertex 4\nproperty float x\nproperty float y\n"
                    "property float z\nproperty uchar red\nelement face 4\n"
                    "property uchar flags\nproperty list uchar int vertex_indices\n"
                    "element edge 1\nproperty int vertex1\nproperty int vertex2\nend_header\n";
    for (const auto& p : pts) {
      for (float c : p) Put(&s, c, big);
      Put(&s, uint8_t(200), big);
    }
    for (const auto& t : tris) {
      Put(&s, uint8_t(7), big);
      Put(&s, uint8_t(3), big);
      for (int i : t) Put(&s, int32_t(i), big);
    }
    Put(&s, int32_t(0), big);
    Put(&s, int32_t(1), big);
    WriteText(dir / "t.ply", s);
    PolyMesh m;
    std::string error, problem;
    ASSERT_TRUE(ReadMesh(dir / "t.ply", &m, &error)) << error;
    ASSERT_EQ(m.vertices.size(), 4u);
    EXPECT_EQ(m.vertices[3], (Vec3{0, 0, 1.5}));
    ASSERT_EQ(m.faces.size(), 4u);
    EXPECT_EQ(m.faces[3], (std::vector<uint32_t>{1, 2, 3}));
    EXPECT_TRUE(ValidateClosedMesh(m, &problem)) << problem;
    EXPECT_DOUBLE_EQ(CheckClosedMesh(m).signedVolume, 1.5 / 6.0);
  }
}

TEST(MeshIo, RepeatedCornersAreMergedAndSlivers) {
  TempDir dir;
  WriteText(dir / "t.off",
            "OFF\n4 6 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n4 0 2 2 1\n3 0 1 3\n4 0 3 2 0\n3 1 2 3\n"
            "3 1 1 2\n2 3 3\n");
  PolyMesh m;
  std::string error;
  ASSERT_TRUE(ReadMesh(dir / "t.off", &m, &error)) << error;
  ASSERT_EQ(m.faces.size(), 4u);
  EXPECT_EQ(m.faces[0], (std::vector<uint32_t>{0, 2, 1}));
  EXPECT_EQ(m.faces[2], (std::vector<uint32_t>{0, 3, 2}));
}

// --- bad input: one exact line each ------------------------------------------------------------

std::string ReadError(const std::string& path) {
  PolyMesh m;
  std::string error;
  EXPECT_FALSE(ReadMesh(path, &m, &error));
  return error;
}

TEST(MeshIoError, MissingFile) {
  TempDir dir;
  EXPECT_EQ(ReadError(dir / "tray.stl"), dir / "tray.stl: error: cannot open file");
}

TEST(MeshIoError, UnknownExtension) {
  TempDir dir;
  WriteText(dir / "x.foo", "OFF\n");
  EXPECT_EQ(ReadError(dir / "x.foo"),
            dir / "x.foo: error: unknown mesh format '.foo' (expected .stl .off .obj .ply .3mf "
                  ".amf)");
  EXPECT_EQ(ReadError(dir / "noext"),
            dir / "noext: error: unknown mesh format (no extension; expected .stl .off .obj .ply "
                  ".3mf .amf)");
}

TEST(MeshIoError, EmptyFiles) {
  TempDir dir;
  for (const char* name : {"empty.stl", "empty.off", "empty.obj"}) {
    WriteText(dir / name, "");
    EXPECT_EQ(ReadError(dir / name), dir / name + ": error: file contains no triangles");
  }
  WriteText(dir / "solid.stl", "solid empty\nendsolid empty\n");
  EXPECT_EQ(ReadError(dir / "solid.stl"), dir / "solid.stl: error: file contains no triangles");
  WriteText(dir / "zero.off", "OFF\n0 0 0\n");
  EXPECT_EQ(ReadError(dir / "zero.off"), dir / "zero.off: error: file contains no triangles");
}

TEST(MeshIoError, NonFiniteCoordinate) {
  TempDir dir;
  WriteText(dir / "nan.off",
            "OFF\n4 4\n0 0 0\n1 0 0\n0 1 0\n0 0 nan\n3 0 2 1\n3 0 1 3\n"
            "3 0 3 2\n3 1 2 3\n");
  EXPECT_EQ(ReadError(dir / "nan.off"),
            dir / "nan.off: error: non-finite vertex coordinate (vertex 3)");
  WriteText(dir / "inf.obj", "v 0 0 0\nv 1e999 0 0\nv 0 1 0\nf 1 2 3\n");
  EXPECT_EQ(ReadError(dir / "inf.obj"),
            dir / "inf.obj: error: non-finite vertex coordinate (vertex 1)");
  // Binary STL whose triangle 1 has inf as its last corner's z (the writer refuses such
  // coordinates, hostile_io_test.cpp, so the bytes are made here).
  std::string bytes(80, ' ');
  auto put = [&](auto v) { bytes.append(reinterpret_cast<const char*>(&v), sizeof v); };
  put(uint32_t(2));
  for (float z : {1.0f, INFINITY}) {
    for (float c : {0.f, 0.f, 0.f, 0.f, 0.f, 0.f, 1.f, 0.f, 0.f, 0.f, 1.f, z}) put(c);
    put(uint16_t(0));
  }
  WriteText(dir / "inf.stl", bytes);
  EXPECT_EQ(ReadError(dir / "inf.stl"),
            dir / "inf.stl: error: non-finite vertex coordinate (vertex 5)");
}

TEST(MeshIoError, SyntaxErrorsNameTheLine) {
  TempDir dir;
  WriteText(dir / "a.off", "OFF\n3 1\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n");
  EXPECT_EQ(ReadError(dir / "a.off"),
            dir / "a.off:6: error: face index 7 out of range (3 vertices)");
  WriteText(dir / "b.off", "OFF\n3 1\n0 0 0\n1 x 0\n");
  EXPECT_EQ(ReadError(dir / "b.off"), dir / "b.off:4: error: invalid number 'x'");
  WriteText(dir / "c.off", "OFF\n3 2\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
  EXPECT_EQ(ReadError(dir / "c.off"),
            dir / "c.off:6: error: unexpected end of file: expected 2 faces, found 1");
  WriteText(dir / "d.obj", "v 0 0 0\nv 1 0 0\nf 1 2 3\n");
  EXPECT_EQ(ReadError(dir / "d.obj"),
            dir / "d.obj:3: error: face index 3 out of range (2 vertices so far)");
  WriteText(dir / "e.stl", "solid x\nfacet normal 0 0 0\nouter loop\nvertex 0 0\n");
  EXPECT_EQ(ReadError(dir / "e.stl"), dir / "e.stl:4: error: expected 3 vertex coordinates");
  WriteText(dir / "f.ply",
            "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nend_header\n1\n");
  EXPECT_EQ(ReadError(dir / "f.ply"),
            dir / "f.ply: error: PLY vertex element lacks an x, y or z property");
  WriteText(dir / "g.off", "\xEF\xBB\xBFOFF BINARY\n");
  EXPECT_EQ(ReadError(dir / "g.off"), dir / "g.off:1: error: binary OFF files are not supported");
}

TEST(MeshIoError, TruncatedBinaryStl) {
  TempDir dir;
  std::string bytes(84 + 50 * 2 - 7, '\0');
  bytes[80] = 2;
  WriteText(dir / "cut.stl", bytes);
  EXPECT_EQ(ReadError(dir / "cut.stl"),
            dir /
                "cut.stl: error: binary STL size mismatch: header says 2 triangles (184 bytes), "
                "file has 177 bytes");
  WriteText(dir / "tiny.stl", "abc");
  EXPECT_EQ(ReadError(dir / "tiny.stl"),
            dir / "tiny.stl: error: truncated binary STL: 3 bytes, header needs 84");
}

TEST(MeshIoError, WriteUnknownExtensionLeavesNothing) {
  TempDir dir;
  std::string error;
  EXPECT_FALSE(WriteMesh(dir / "out.foo", AwkwardTetra(), &error));
  EXPECT_EQ(error,
            dir / "out.foo: error: unknown mesh format '.foo' (expected .stl .off .obj .ply)");
  EXPECT_TRUE(dir.List().empty());
  EXPECT_FALSE(CheckMeshExtension("a.gltf", &error));
  EXPECT_TRUE(CheckMeshExtension("A.OBJ", &error));
}

TEST(MeshIoError, WriteIntoMissingFolder) {
  TempDir dir;
  std::string error;
  EXPECT_FALSE(WriteMesh(dir / "no/such/out.off", AwkwardTetra(), &error));
  EXPECT_EQ(
      error,
      dir / "no/such/out.off: error: cannot create temporary file: No such file or directory");
}

}  // namespace
}  // namespace bspcsg::io
