// output_file.h — the one way this library puts bytes on disk: write a temp file next to the
// target, then rename it over the target, so readers never see a half-written output.
// TODO(backend): switch to compiler/io/atomic_file.h when io lands it (one call site: here).
#pragma once
#include <string>
#include <string_view>

namespace bspcsg::backend {

// Writes `data` to `path` atomically. On failure returns false, sets *error to
// "cannot write 'path': reason" and leaves no temp file behind.
bool WriteOutputFile(const std::string& path, std::string_view data, std::string* error);

}  // namespace bspcsg::backend
