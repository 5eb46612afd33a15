// zip_writer.h — a minimal, deterministic ZIP archive writer (the container of .3mf): entries
// deflated with zlib (raw deflate, level 9), CRC-32 from zlib, every timestamp 1980-01-01 00:00,
// no extra fields, no ZIP64 (each entry and the archive must stay under 4 GiB).
#pragma once
#include <string>
#include <string_view>
#include <vector>

namespace bspcsg::backend {

struct ZipEntry {
  std::string name;  // path inside the archive, '/'-separated
  std::string data;
};

// The archive's bytes; false with *error set when an entry is too large or zlib fails.
bool BuildZip(const std::vector<ZipEntry>& entries, std::string* out, std::string* error);

}  // namespace bspcsg::backend
