// io/atomic_file.h — atomic output files: every file the program writes goes through here.
// The content is written to a fresh temporary file in the destination's directory, flushed with
// fsync and renamed over the destination only when the writer succeeded. On any failure the
// temporary file is removed and the destination is left untouched (a previous version stays).
#pragma once
#include <functional>
#include <string>
#include <string_view>

namespace bspcsg::io {

// Writes `path` through `writer`, which fills the file at `tmpPath`: a fresh, empty file in the
// same directory that the writer may open, truncate and rewrite freely (e.g. with a library that
// only writes to a file name). `writer` returns false and sets *err on failure. On failure *err
// holds one line without the path (e.g. "cannot create temporary file: Permission denied").
bool WriteFileAtomically(
    const std::string& path,
    const std::function<bool(const std::string& tmpPath, std::string* err)>& writer,
    std::string* err);

// Writes `bytes` to `path` atomically.
bool WriteFileAtomically(const std::string& path, std::string_view bytes, std::string* err);

}  // namespace bspcsg::io
