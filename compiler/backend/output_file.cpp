// output_file.cpp — atomic file replacement (temp file in the same folder + rename).
#include "output_file.h"

#include <cerrno>
#include <cstdio>
#include <cstring>

namespace bspcsg::backend {

bool WriteOutputFile(const std::string& path, std::string_view data, std::string* error) {
  const std::string temp = path + ".tmp";
  auto fail = [&](const char* what) {
    if (error) *error = "cannot write '" + path + "': " + what + ": " + std::strerror(errno);
    std::remove(temp.c_str());
    return false;
  };
  std::FILE* file = std::fopen(temp.c_str(), "wb");
  if (!file) {
    if (error) *error = "cannot write '" + path + "': " + std::strerror(errno);
    return false;
  }
  const bool written = data.empty() || std::fwrite(data.data(), 1, data.size(), file) == data.size();
  const bool flushed = std::fflush(file) == 0;
  const bool closed = std::fclose(file) == 0;
  if (!written || !flushed || !closed) return fail("write failed");
  if (std::rename(temp.c_str(), path.c_str()) != 0) return fail("rename failed");
  return true;
}

}  // namespace bspcsg::backend
