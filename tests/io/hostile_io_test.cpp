// tests/io/hostile_io_test.cpp — mesh files and outputs that used to crash, hang, exhaust memory
// or give a silently wrong file: each case asserts the exact error line or the exact output.
#include <gtest/gtest.h>
#include <unistd.h>

#include "io/io_test_util.h"
#include "mesh_io.h"

namespace bspcsg::io {
namespace {

using testing::ReadText;
using testing::TempDir;

TriMesh Tetra(double size) {
  TriMesh m;
  m.vertices = {{0, 0, 0}, {size, 0, 0}, {0, size, 0}, {0, 0, size}};
  m.triangles = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  return m;
}

// Binary STL is float32: 1e300 used to be written as inf (exit 0, a file with no geometry).
TEST(HostileIo, BinaryStlCoordinateBeyondFloat) {
  TempDir dir;
  std::string path = dir / "big.stl", error;
  EXPECT_FALSE(WriteMesh(path, Tetra(1e300), &error));
  EXPECT_EQ(error, path +
                       ": error: coordinate 1e+300 does not fit binary STL's 32-bit floats "
                       "(largest 3.40282e+38); write .off, .obj or .ply, or scale the model");
  EXPECT_TRUE(dir.List().empty());  // nothing written, not even a temporary file
  // The largest float still fits; ASCII STL and the other formats hold any double.
  ASSERT_TRUE(WriteMesh(path, Tetra(3.4e38), &error)) << error;
  EXPECT_EQ(ReadText(path).size(), 84u + 4 * 50u);
  ASSERT_TRUE(WriteMesh(dir / "a.stl", Tetra(1e300), &error, {.asciiStl = true})) << error;
  PolyMesh back;
  ASSERT_TRUE(ReadMesh(dir / "a.stl", &back, &error)) << error;
  EXPECT_EQ(back.vertices[1][0] + back.vertices[2][0] + back.vertices[3][0], 1e300);
}

// A mesh name linked to /dev/zero used to be read up to the 4 GiB limit (8 GB RSS, 18 s).
TEST(HostileIo, DeviceLinkedAsMesh) {
  TempDir dir;
  std::string path = dir / "zero.stl", error;
  ASSERT_EQ(::symlink("/dev/zero", path.c_str()), 0);
  PolyMesh mesh;
  EXPECT_FALSE(ReadMesh(path, &mesh, &error));
  EXPECT_EQ(error, path + ": error: cannot open file: not a regular file (a device)");
}

}  // namespace
}  // namespace bspcsg::io
