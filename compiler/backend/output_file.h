// output_file.h — the one way this library puts bytes on disk: io's atomic writer (temp file in
// the destination's folder, fsync, rename), so readers never see a half-written output.
#pragma once
#include <string>
#include <string_view>

namespace bspcsg::backend {

// Writes `data` to `path` atomically. On failure returns false and sets *error to
// "cannot write 'path': reason"; the destination is left as it was.
bool WriteOutputFile(const std::string& path, std::string_view data, std::string* error);

}  // namespace bspcsg::backend
