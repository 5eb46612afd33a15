// tests/hostile4/hostile4_mesh_test.cpp — hostile mesh files built by the test (ZIP packages
// need offsets and compressed data), passed to `bspcsg boolean` and to import(): every run must
// end with exit 0 or 1, the exact first error line, bounded memory, and no output written.
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <zlib.h>

#include <string>
#include <vector>

#include "cli_test_util.h"
#include "io/io_test_util.h"

namespace bspcsg::testing {
namespace {

constexpr char kCubeOff[] =
    "OFF\n8 6 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n0 0 1\n1 0 1\n1 1 1\n0 1 1\n"
    "4 0 3 2 1\n4 4 5 6 7\n4 0 1 5 4\n4 1 2 6 5\n4 2 3 7 6\n4 3 0 4 7\n";

constexpr char kRels[] =
    "<?xml version=\"1.0\"?><Relationships><Relationship Target=\"/3D/3dmodel.model\" "
    "Id=\"rel0\" Type=\"http://schemas.microsoft.com/3dmanufacturing/2013/01/3dmodel\"/>"
    "</Relationships>";

// The unit cube as a 3MF model part (12 triangles).
std::string CubeModel() {
  std::string x = "<?xml version=\"1.0\"?><model><resources><object id=\"1\"><mesh><vertices>";
  for (int i = 0; i < 8; ++i)
    x += "<vertex x=\"" + std::to_string(i & 1) + "\" y=\"" + std::to_string((i >> 1) & 1) +
         "\" z=\"" + std::to_string((i >> 2) & 1) + "\"/>";
  x += "</vertices><triangles>";
  const int t[12][3] = {{0, 2, 3}, {0, 3, 1}, {4, 5, 7}, {4, 7, 6}, {0, 1, 5}, {0, 5, 4},
                        {2, 6, 7}, {2, 7, 3}, {0, 4, 6}, {0, 6, 2}, {1, 3, 7}, {1, 7, 5}};
  for (const auto& v : t)
    x += "<triangle v1=\"" + std::to_string(v[0]) + "\" v2=\"" + std::to_string(v[1]) +
         "\" v3=\"" + std::to_string(v[2]) + "\"/>";
  return x + "</triangles></mesh></object></resources></model>";
}

std::string RawDeflate(const std::string& in) {
  z_stream z{};
  EXPECT_EQ(deflateInit2(&z, 9, Z_DEFLATED, -15, 9, Z_DEFAULT_STRATEGY), Z_OK);
  std::string out(deflateBound(&z, uLong(in.size())), '\0');
  z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(in.data()));
  z.avail_in = uInt(in.size());
  z.next_out = reinterpret_cast<Bytef*>(out.data());
  z.avail_out = uInt(out.size());
  EXPECT_EQ(deflate(&z, Z_FINISH), Z_STREAM_END);
  out.resize(z.total_out);
  deflateEnd(&z);
  return out;
}

void Put(std::string* s, uint32_t v, int bytes) {
  for (int i = 0; i < bytes; ++i) s->push_back(char((v >> (8 * i)) & 0xff));
}

// A ZIP package: one local record per part, then a central directory in which each name of
// `names` points at the local record of part `names[i].second` (several names may share one
// record: overlapping entries). `sizeOverride` (when not 0) replaces the declared size.
struct ZipPart {
  std::string name, data;
  uint16_t method = 8;        // 0 stored, 8 deflate, 12 bzip2 (data written as is)
  uint32_t sizeOverride = 0;  // declared size, when not the data's
  bool packed = false;        // data are the packed bytes already (not deflated here)
};
std::string Zip(const std::vector<ZipPart>& parts,
                const std::vector<std::pair<std::string, size_t>>& names) {
  std::string zip;
  struct Local {
    uint32_t offset, crc, packed, size;
    uint16_t method;
  };
  std::vector<Local> locals;
  for (const ZipPart& p : parts) {
    std::string packed = p.method == 8 && !p.packed ? RawDeflate(p.data) : p.data;
    Local l{uint32_t(zip.size()),
            uint32_t(crc32(0, reinterpret_cast<const Bytef*>(p.data.data()), uInt(p.data.size()))),
            uint32_t(packed.size()), p.sizeOverride ? p.sizeOverride : uint32_t(p.data.size()),
            p.method};
    Put(&zip, 0x04034b50, 4), Put(&zip, 20, 2), Put(&zip, 0, 2), Put(&zip, l.method, 2);
    Put(&zip, 0, 4), Put(&zip, l.crc, 4), Put(&zip, l.packed, 4), Put(&zip, l.size, 4);
    Put(&zip, uint32_t(p.name.size()), 2), Put(&zip, 0, 2);
    zip += p.name + packed;
    locals.push_back(l);
  }
  const uint32_t directory = uint32_t(zip.size());
  for (const auto& [name, part] : names) {
    const Local& l = locals[part];
    Put(&zip, 0x02014b50, 4), Put(&zip, 20, 2), Put(&zip, 20, 2), Put(&zip, 0, 2);
    Put(&zip, l.method, 2), Put(&zip, 0, 4), Put(&zip, l.crc, 4), Put(&zip, l.packed, 4);
    Put(&zip, l.size, 4), Put(&zip, uint32_t(name.size()), 2), Put(&zip, 0, 2), Put(&zip, 0, 2);
    Put(&zip, 0, 2), Put(&zip, 0, 2), Put(&zip, 0, 4), Put(&zip, l.offset, 4);
    zip += name;
  }
  const uint32_t size = uint32_t(zip.size()) - directory;
  Put(&zip, 0x06054b50, 4), Put(&zip, 0, 2), Put(&zip, 0, 2), Put(&zip, uint32_t(names.size()), 2);
  Put(&zip, uint32_t(names.size()), 2), Put(&zip, size, 4), Put(&zip, directory, 4);
  Put(&zip, 0, 2);
  return zip;
}

// Largest resident set of any child waited for so far, in KiB.
long ChildrenMaxRssKb() {
  rusage u{};
  getrusage(RUSAGE_CHILDREN, &u);
  return u.ru_maxrss;
}

std::string FirstLine(const std::string& s) { return s.substr(0, s.find('\n')); }

class Hostile4Mesh : public ::testing::Test {
 protected:
  void SetUp() override { WriteText(dir_ / "cube.off", kCubeOff); }
  // `bspcsg boolean union FILE cube.off -o out.off` over an existing out.off.
  RunResult Boolean(const std::string& file) {
    WriteText(dir_ / "out.off", "a good file from an earlier build\n");
    return RunBspcsg(dir_, {"boolean", "union", dir_ / file, dir_ / "cube.off", "-o",
                            dir_ / "out.off"});
  }
  // A failed run: exit 1, first stderr line `want`, out.off untouched, no file left behind.
  void ExpectFailure(const RunResult& r, const std::string& want) {
    EXPECT_EQ(r.exitCode, 1) << r.err;
    EXPECT_EQ(FirstLine(r.err), want);
    EXPECT_EQ(ReadText(dir_ / "out.off"), "a good file from an earlier build\n");
    for (const std::string& name : dir_.List())
      EXPECT_TRUE(name == "out.off" || name == "cube.off" || name.rfind("in.", 0) == 0 ||
                  name == "model.scad")
          << "left behind: " << name;
  }
  TempDir dir_;
};

// 300 central-directory names share one local record of 8 MiB of zeros (8 KiB deflated): every
// entry was inflated although only the model part is read, 2.4 GiB from a 40 KiB file.
TEST_F(Hostile4Mesh, OverlappingZipEntriesAreNotInflated) {
  std::vector<ZipPart> parts = {{"_rels/.rels", kRels},
                                {"3D/3dmodel.model", CubeModel()},
                                {"junk", std::string(8 << 20, '\0')}};
  std::vector<std::pair<std::string, size_t>> names = {{"_rels/.rels", 0},
                                                       {"3D/3dmodel.model", 1}};
  for (int i = 0; i < 300; ++i) names.push_back({"junk" + std::to_string(i), 2});
  WriteText(dir_ / "in.3mf", Zip(parts, names));
  RunResult r = Boolean("in.3mf");
  EXPECT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(r.err, "");
  EXPECT_LT(ChildrenMaxRssKb(), 1 << 20) << "KiB: the junk entries were inflated";
  // The same package through import().
  WriteText(dir_ / "model.scad", "import(\"in.3mf\");\n");
  r = RunBspcsg(dir_, {dir_ / "model.scad", "-o", dir_ / "out.off"});
  EXPECT_EQ(r.exitCode, 0) << r.err;
  EXPECT_LT(ChildrenMaxRssKb(), 1 << 20);
}

// An entry may claim up to kMaxInflatedBytes (1 GiB); 1.5 GiB (with enough packed bytes for
// deflate's ratio) is refused before anything is allocated.
TEST_F(Hostile4Mesh, ZipEntryBeyondTheInflateLimitIsRefused) {
  // 1.6 MiB of "deflated" bytes (never inflated) that claim 1.5 GiB.
  ZipPart model{"3D/3dmodel.model", std::string(1600 << 10, 'x'), 8, 1536u << 20, true};
  WriteText(dir_ / "in.3mf", Zip({{"_rels/.rels", kRels}, model},
                                 {{"_rels/.rels", 0}, {"3D/3dmodel.model", 1}}));
  ExpectFailure(Boolean("in.3mf"),
                dir_ / "in.3mf" +
                    ": error: ZIP entry '3D/3dmodel.model' is larger than 1 GiB (limit "
                    "kMaxInflatedBytes)");
}

// Names from the file (XML element names, ZIP entry names) are shown printable and short:
// control bytes (a newline split the message, an ESC sequence reached the terminal) and bytes
// that are not UTF-8 became part of the message.
TEST_F(Hostile4Mesh, BinaryNamesInMessagesArePrintable) {
  const std::string model = "<model><ab\x01\xff\x1b[31m\xc3\xa9 x=1/></model>";
  WriteText(dir_ / "in.3mf", Zip({{"_rels/.rels", kRels}, {"3D/3dmodel.model", model}},
                                 {{"_rels/.rels", 0}, {"3D/3dmodel.model", 1}}));
  ExpectFailure(Boolean("in.3mf"),
                dir_ / "in.3mf" + ": error: malformed XML attribute in <ab???[31m\xc3\xa9>");
  WriteText(dir_ / "in.amf",
            Zip({{"a\nb\x1b\xfe.amf", "<amf/>", 12}}, {{"a\nb\x1b\xfe.amf", 0}}));
  ExpectFailure(Boolean("in.amf"), dir_ / "in.amf" +
                                       ": error: ZIP entry 'a?b??.amf' uses compression method "
                                       "12 (only stored and deflate are supported)");
  WriteText(dir_ / "in.off", "\xff\xfe\x01X\n");
  ExpectFailure(Boolean("in.off"),
                dir_ / "in.off" + ":1: error: expected 'OFF' header, found '???X'");
  std::string longName(5000, 'n');
  WriteText(dir_ / "in.3mf", Zip({{"_rels/.rels", kRels}, {"3D/3dmodel.model",
                                                            "<model><" + longName + " x=1/>"}},
                                 {{"_rels/.rels", 0}, {"3D/3dmodel.model", 1}}));
  ExpectFailure(Boolean("in.3mf"), dir_ / "in.3mf" + ": error: malformed XML attribute in <" +
                                       std::string(40, 'n') + "...>");
}

// `bspcsg diff` of a cube of side 1e300 with itself: its volume (1e900) is beyond the double
// range; the comparison printed null volumes, warned about negative volumes and exited 3
// ("different"). A clear error now.
TEST_F(Hostile4Mesh, DiffOfVolumesBeyondTheDoubleRangeIsAnError) {
  std::string huge = "OFF\n8 6 0\n";
  for (int i = 0; i < 8; ++i)
    huge += std::string((i & 1) ? "1e300 " : "0 ") + (((i >> 1) & 1) ? "1e300 " : "0 ") +
            (((i >> 2) & 1) ? "1e300\n" : "0\n");
  huge += "4 0 2 3 1\n4 4 5 7 6\n4 0 1 5 4\n4 2 6 7 3\n4 0 4 6 2\n4 1 3 7 5\n";
  WriteText(dir_ / "in.off", huge);
  RunResult r = RunBspcsg(dir_, {"diff", dir_ / "in.off", dir_ / "in.off"});
  EXPECT_EQ(r.exitCode, 1) << r.err;
  EXPECT_EQ(FirstLine(r.err), dir_ / "in.off" +
                                  ": error: the mesh's volume overflows a double (coordinates "
                                  "too large to compare volumes)");
  EXPECT_EQ(r.out, "");
  r = RunBspcsg(dir_, {"diff", dir_ / "cube.off", dir_ / "in.off"});
  EXPECT_EQ(r.exitCode, 1) << r.err;
  // The same cube scaled 1e30 (volume 1e90) still compares.
  std::string big = huge;
  for (size_t at; (at = big.find("1e300")) != std::string::npos;) big.replace(at, 5, "1e30");
  WriteText(dir_ / "in.off", big);
  r = RunBspcsg(dir_, {"diff", dir_ / "in.off", dir_ / "in.off"});
  EXPECT_EQ(r.exitCode, 0) << r.err;
}

}  // namespace
}  // namespace bspcsg::testing
