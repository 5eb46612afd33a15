// io/mesh_read_xml.cpp — the 3MF and AMF readers: a ZIP reader (central directory, stored or
// deflated entries through zlib, sizes bounded) and a small pull XML scanner (elements,
// attributes, text; comments, processing instructions, DOCTYPE and CDATA skipped; namespace
// prefixes dropped: xml_scan.h, shared with the SVG reader), enough for the mesh parts of both
// formats. Only the entries read are inflated. Hostile files end in ParseError: truncated ZIP records, zip bombs (inflated size
// beyond kMaxInflatedBytes or the declared size), unterminated markup, bad numbers, indices out
// of range; names from the file are shown printable and short.
#include <zlib.h>

#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <map>
#include <string>
#include <vector>

#include "mesh_io_internal.h"
#include "xml_scan.h"

namespace bspcsg::io {
namespace {

// One ZIP entry is inflated whole into memory: 1 GiB of model XML is millions of triangles,
// more than any build can use, and keeps a zip bomb (a few MiB that inflate to gigabytes) from
// exhausting memory.
constexpr uint64_t kMaxInflatedBytes = uint64_t(1) << 30;
constexpr uint64_t kMaxDeflateRatio = 1032;  // deflate's largest expansion (258 bytes in 2 bits)
constexpr size_t kMaxQuotedName = 40;        // of a name from the file, in a message

[[noreturn]] void Fail(std::string message) { throw ParseError{0, std::move(message)}; }

// A name from the file (a ZIP entry, an XML element) for a message (Printable).
std::string Shown(std::string_view s) { return Printable(s, kMaxQuotedName); }

// ---- ZIP ---------------------------------------------------------------------------------------

uint32_t Le(std::string_view d, size_t at, int bytes) {
  if (at + bytes > d.size()) Fail("corrupt ZIP archive (truncated record)");
  uint32_t v = 0;
  for (int i = bytes - 1; i >= 0; --i) v = (v << 8) | uint8_t(d[at + i]);
  return v;
}

bool IsZip(std::string_view d) { return d.size() >= 4 && d.substr(0, 4) == "PK\x03\x04"; }

uint64_t Le64(std::string_view d, size_t at) {
  return uint64_t(Le(d, at, 4)) | (uint64_t(Le(d, at + 4, 4)) << 32);
}

// A file entry of the central directory; its data is inflated only when asked for (Inflate), so
// entries nobody reads (thumbnails, textures, junk) cost nothing, however large they claim to be.
struct ZipEntry {
  uint32_t method = 0;
  uint64_t packed = 0, size = 0, local = 0;
};

// name -> entry of every file (directories skipped). ZIP64 records and extra fields are read
// where the 32-bit fields say 0xffff / 0xffffffff (lib3mf writes them).
std::map<std::string, ZipEntry> ZipDirectory(std::string_view d) {
  // End of central directory: the last "PK\5\6" within 64 KiB + 22 bytes of the end.
  size_t eocd = std::string_view::npos;
  for (size_t back = 22; back <= d.size() && back <= 22 + 0xffff; ++back)
    if (d.substr(d.size() - back, 4) == "PK\x05\x06") {
      eocd = d.size() - back;
      break;
    }
  if (eocd == std::string_view::npos) Fail("corrupt ZIP archive (no end of central directory)");
  uint64_t count = Le(d, eocd + 10, 2), at = Le(d, eocd + 16, 4);
  if ((count == 0xffff || at == 0xffffffff) && eocd >= 20 && Le(d, eocd - 20, 4) == 0x07064b50) {
    const uint64_t record = Le64(d, eocd - 20 + 8);  // the ZIP64 end of central directory
    if (record > d.size() || Le(d, size_t(record), 4) != 0x06064b50)
      Fail("corrupt ZIP archive (bad ZIP64 end record)");
    count = Le64(d, size_t(record) + 32);
    at = Le64(d, size_t(record) + 48);
  }
  if (at > d.size() || count > d.size() / 46) Fail("corrupt ZIP archive (bad central directory)");
  std::map<std::string, ZipEntry> files;
  for (uint64_t i = 0; i < count; ++i) {
    if (Le(d, at, 4) != 0x02014b50) Fail("corrupt ZIP archive (bad central directory)");
    ZipEntry e;
    e.method = Le(d, at + 10, 2);
    e.packed = Le(d, at + 20, 4), e.size = Le(d, at + 24, 4);
    const uint32_t nameLength = Le(d, at + 28, 2), extra = Le(d, at + 30, 2),
                   comment = Le(d, at + 32, 2);
    e.local = Le(d, at + 42, 4);
    if (at + 46 + nameLength + extra > d.size()) Fail("corrupt ZIP archive (truncated name)");
    std::string name(d.substr(at + 46, nameLength));
    // ZIP64 extended information (id 1): the 64-bit values of the fields that are all ones, in
    // the order size, packed size, local header offset.
    for (size_t x = at + 46 + nameLength, end = x + extra; x + 4 <= end;) {
      const uint32_t id = Le(d, x, 2), length = Le(d, x + 2, 2);
      if (id == 1) {
        size_t y = x + 4;
        if (e.size == 0xffffffff && y + 8 <= x + 4 + length) e.size = Le64(d, y), y += 8;
        if (e.packed == 0xffffffff && y + 8 <= x + 4 + length) e.packed = Le64(d, y), y += 8;
        if (e.local == 0xffffffff && y + 8 <= x + 4 + length) e.local = Le64(d, y), y += 8;
      }
      x += 4 + length;
    }
    at += 46 + nameLength + extra + comment;
    if (!name.empty() && name.back() == '/') continue;
    files[name] = e;
  }
  return files;
}

// The contents of one entry: stored or deflated, sizes bounded before anything is allocated.
std::string Inflate(std::string_view d, const std::string& name, const ZipEntry& e) {
  const std::string shown = "'" + Shown(name) + "'";
  if (e.local > d.size() || Le(d, size_t(e.local), 4) != 0x04034b50)
    Fail("corrupt ZIP archive (bad local header of " + shown + ")");
  const uint64_t data =
      e.local + 30 + Le(d, size_t(e.local) + 26, 2) + Le(d, size_t(e.local) + 28, 2);
  if (data > d.size() || e.packed > d.size() - data)
    Fail("corrupt ZIP archive (truncated " + shown + ")");
  std::string_view in = d.substr(size_t(data), size_t(e.packed));
  if (e.method == 0) return std::string(in);
  if (e.method != 8)
    Fail("ZIP entry " + shown + " uses compression method " + std::to_string(e.method) +
         " (only stored and deflate are supported)");
  // Deflate expands at most ~1032:1, so a larger declared size is a lie: refused before
  // anything is allocated (a 100-byte file must not claim 1 GiB of memory).
  if (e.packed <= 0xffffffffu && e.size > e.packed * kMaxDeflateRatio + 1024)
    Fail("corrupt ZIP entry " + shown);
  if (e.size > kMaxInflatedBytes || e.packed > 0xffffffffu)
    Fail("ZIP entry " + shown + " is larger than 1 GiB (limit kMaxInflatedBytes)");
  std::string out(size_t(e.size), '\0');
  z_stream z{};
  if (inflateInit2(&z, -15) != Z_OK) Fail("zlib inflate failed");
  z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(in.data()));
  z.avail_in = uInt(in.size());
  z.next_out = reinterpret_cast<Bytef*>(out.data());
  z.avail_out = uInt(out.size());
  int rc = inflate(&z, Z_FINISH);  // stops at the declared size: no bomb grows past it
  const size_t got = z.total_out;
  inflateEnd(&z);
  if (rc != Z_STREAM_END || got != e.size) Fail("corrupt ZIP entry " + shown);
  return out;
}

// ---- XML ---------------------------------------------------------------------------------------

std::string_view Trim(std::string_view t) {
  while (!t.empty() && std::strchr(" \t\r\n", t.front())) t.remove_prefix(1);
  while (!t.empty() && std::strchr(" \t\r\n", t.back())) t.remove_suffix(1);
  return t;
}

double Number(std::string_view t, const char* what) {
  t = Trim(t);
  if (!t.empty() && t.front() == '+') t.remove_prefix(1);
  double v = 0;
  auto r = std::from_chars(t.data(), t.data() + t.size(), v);
  if (t.empty() || r.ec != std::errc() || r.ptr != t.data() + t.size())
    Fail(std::string("bad number '") + Shown(t) + "' in " + what);
  if (!std::isfinite(v)) Fail(std::string("non-finite coordinate in ") + what);
  return v;
}

uint32_t Index(std::string_view t, size_t base, size_t count, const char* what) {
  t = Trim(t);
  uint64_t v = 0;
  auto r = std::from_chars(t.data(), t.data() + t.size(), v);
  if (t.empty() || r.ec != std::errc() || r.ptr != t.data() + t.size())
    Fail(std::string("bad vertex index '") + Shown(t) + "' in " + what);
  if (v >= count)
    Fail(std::string(what) + " index " + std::to_string(v) + " out of range (" +
         std::to_string(count) + " vertices)");
  return uint32_t(base + v);
}

std::string_view Attr(const XmlEvent& e, std::string_view name) { return XmlAttr(e, name); }
bool Has(const XmlEvent& e, std::string_view name) { return XmlHas(e, name); }

// 3MF model XML: <object><mesh><vertices><vertex x y z/>...</vertices><triangles><triangle v1
// v2 v3/>...</triangles></mesh></object>; indices are per object.
void ParseModel(std::string_view xml, PolyMesh* mesh) {
  XmlScanner x(xml);
  bool sawModel = false;
  size_t base = 0, count = 0;
  for (XmlEvent e = x.Next(); e.kind != XmlEvent::kDone; e = x.Next()) {
    if (e.kind != XmlEvent::kStart) continue;
    if (e.name == "model")
      sawModel = true;
    else if (e.name == "mesh")
      base = mesh->vertices.size(), count = 0;
    else if (e.name == "vertex") {
      if (!Has(e, "x") || !Has(e, "y") || !Has(e, "z")) Fail("a <vertex> without x, y, z");
      mesh->vertices.push_back({Number(Attr(e, "x"), "a <vertex>"),
                                Number(Attr(e, "y"), "a <vertex>"),
                                Number(Attr(e, "z"), "a <vertex>")});
      ++count;
    } else if (e.name == "triangle") {
      mesh->faces.push_back({Index(Attr(e, "v1"), base, count, "triangle"),
                             Index(Attr(e, "v2"), base, count, "triangle"),
                             Index(Attr(e, "v3"), base, count, "triangle")});
    }
  }
  if (!sawModel) Fail("not a 3MF model (no <model> element)");
}

}  // namespace

void Parse3mf(std::string_view data, PolyMesh* mesh) {
  if (!IsZip(data)) Fail("not a 3MF file (not a ZIP package)");
  std::map<std::string, ZipEntry> files = ZipDirectory(data);
  // The model part named by the root relationship of type 3dmodel, else the usual name.
  std::string part = "3D/3dmodel.model";
  if (auto rels = files.find("_rels/.rels"); rels != files.end()) {
    const std::string text = Inflate(data, rels->first, rels->second);
    XmlScanner x(text);
    for (XmlEvent e = x.Next(); e.kind != XmlEvent::kDone; e = x.Next())
      if (e.kind == XmlEvent::kStart && e.name == "Relationship" &&
          Attr(e, "Type").find("/3dmodel") != std::string_view::npos) {
        std::string_view t = Attr(e, "Target");
        if (!t.empty() && t.front() == '/') t.remove_prefix(1);
        if (!t.empty()) part = std::string(t);
        break;
      }
  }
  auto model = files.find(part);
  if (model == files.end()) Fail("not a 3MF package (no model part '" + Shown(part) + "')");
  ParseModel(Inflate(data, model->first, model->second), mesh);
}

void ParseAmf(std::string_view data, PolyMesh* mesh) {
  std::string unzipped;
  if (IsZip(data)) {  // a compressed AMF: the archive's one .amf file
    std::map<std::string, ZipEntry> files = ZipDirectory(data);
    if (files.size() != 1) Fail("a zipped AMF must hold exactly one file");
    unzipped = Inflate(data, files.begin()->first, files.begin()->second);
    data = unzipped;
  }
  // <amf><object><mesh><vertices><vertex><coordinates><x/><y/><z/></coordinates></vertex>...
  // <volume><triangle><v1/><v2/><v3/></triangle>...</volume></mesh></object></amf>
  XmlScanner x(data);
  bool sawAmf = false;
  size_t base = 0, count = 0;
  std::string_view field;  // the element whose text is being read: x, y, z, v1, v2, v3
  double c[3] = {0, 0, 0};
  bool got[3] = {false, false, false};
  uint32_t v[3] = {0, 0, 0};
  bool gotV[3] = {false, false, false};
  for (XmlEvent e = x.Next(); e.kind != XmlEvent::kDone; e = x.Next()) {
    if (e.kind == XmlEvent::kStart) {
      if (e.name == "amf")
        sawAmf = true;
      else if (e.name == "mesh")
        base = mesh->vertices.size(), count = 0;
      else if (e.name == "coordinates")
        got[0] = got[1] = got[2] = false;
      else if (e.name == "triangle")
        gotV[0] = gotV[1] = gotV[2] = false;
      field = e.name;
    } else if (e.kind == XmlEvent::kText) {
      int k = field == "x" ? 0 : field == "y" ? 1 : field == "z" ? 2 : -1;
      if (k >= 0) c[k] = Number(e.text, "a <vertex>"), got[k] = true;
      k = field == "v1" ? 0 : field == "v2" ? 1 : field == "v3" ? 2 : -1;
      if (k >= 0) v[k] = Index(e.text, base, count, "triangle"), gotV[k] = true;
    } else if (e.kind == XmlEvent::kEnd) {
      if (e.name == "coordinates") {
        if (!got[0] || !got[1] || !got[2]) Fail("a <vertex> without x, y, z");
        mesh->vertices.push_back({c[0], c[1], c[2]});
        ++count;
      } else if (e.name == "triangle") {
        if (!gotV[0] || !gotV[1] || !gotV[2]) Fail("a <triangle> without v1, v2, v3");
        mesh->faces.push_back({v[0], v[1], v[2]});
      }
      field = {};
    }
  }
  if (!sawAmf) Fail("not an AMF file (no <amf> element)");
}

}  // namespace bspcsg::io
