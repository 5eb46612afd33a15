// zip_writer.cpp — see zip_writer.h. Layout (APPNOTE 6.3): per entry a local file header
// (signature 0x04034b50, version 20, method 8, DOS time/date, CRC, sizes, name) and the deflated
// data; then one central directory header per entry (0x02014b50) and the end record (0x06054b50).
#include "zip_writer.h"

#include <zlib.h>

#include <cstdint>
#include <limits>

namespace bspcsg::backend {
namespace {

constexpr uint16_t kDosTime = 0;                        // 00:00:00
constexpr uint16_t kDosDate = (0 << 9) | (1 << 5) | 1;  // 1980-01-01
constexpr uint16_t kMethodDeflate = 8;
constexpr uint16_t kVersionNeeded = 20;  // 2.0: deflate

void Put16(std::string* s, uint16_t v) {
  s->push_back(char(v & 0xff));
  s->push_back(char(v >> 8));
}
void Put32(std::string* s, uint32_t v) {
  for (int i = 0; i < 4; ++i) s->push_back(char((v >> (8 * i)) & 0xff));
}

bool Deflate(std::string_view in, std::string* out) {
  z_stream z{};
  if (deflateInit2(&z, 9, Z_DEFLATED, -15, 9, Z_DEFAULT_STRATEGY) != Z_OK) return false;
  out->resize(deflateBound(&z, uLong(in.size())) + 16);
  z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(in.data()));
  z.avail_in = uInt(in.size());
  z.next_out = reinterpret_cast<Bytef*>(out->data());
  z.avail_out = uInt(out->size());
  int rc = deflate(&z, Z_FINISH);
  out->resize(z.total_out);
  deflateEnd(&z);
  return rc == Z_STREAM_END;
}

}  // namespace

bool BuildZip(const std::vector<ZipEntry>& entries, std::string* out, std::string* error) {
  constexpr uint64_t kMax = std::numeric_limits<uint32_t>::max() / 2;  // and uInt for zlib
  std::string central;
  out->clear();
  for (const ZipEntry& e : entries) {
    if (e.data.size() > kMax || e.name.size() > 0xffff) {
      *error = "a 3MF part is too large for a ZIP without ZIP64 (" + e.name + ")";
      return false;
    }
    std::string packed;
    if (!Deflate(e.data, &packed)) {
      *error = "zlib deflate failed";
      return false;
    }
    const uint32_t crc =
        uint32_t(crc32(0L, reinterpret_cast<const Bytef*>(e.data.data()), uInt(e.data.size())));
    const uint32_t offset = uint32_t(out->size());
    auto common = [&](std::string* s) {
      Put16(s, kVersionNeeded);
      Put16(s, 0);  // flags
      Put16(s, kMethodDeflate);
      Put16(s, kDosTime);
      Put16(s, kDosDate);
      Put32(s, crc);
      Put32(s, uint32_t(packed.size()));
      Put32(s, uint32_t(e.data.size()));
      Put16(s, uint16_t(e.name.size()));
      Put16(s, 0);  // extra field length
    };
    Put32(out, 0x04034b50);
    common(out);
    *out += e.name;
    *out += packed;
    Put32(&central, 0x02014b50);
    Put16(&central, kVersionNeeded);  // version made by (MS-DOS, 2.0)
    common(&central);
    Put16(&central, 0);  // comment length
    Put16(&central, 0);  // disk number
    Put16(&central, 0);  // internal attributes
    Put32(&central, 0);  // external attributes
    Put32(&central, offset);
    central += e.name;
    if (out->size() > kMax) {
      *error = "the 3MF archive is too large for a ZIP without ZIP64";
      return false;
    }
  }
  const uint32_t centralOffset = uint32_t(out->size());
  *out += central;
  Put32(out, 0x06054b50);
  Put16(out, 0);  // this disk
  Put16(out, 0);  // disk of the central directory
  Put16(out, uint16_t(entries.size()));
  Put16(out, uint16_t(entries.size()));
  Put32(out, uint32_t(central.size()));
  Put32(out, centralOffset);
  Put16(out, 0);  // comment length
  return true;
}

}  // namespace bspcsg::backend
