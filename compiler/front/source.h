// front/source.h — source files and locations. The SourceManager owns the text of every file the
// compiler reads (main file, include/use files, strings such as -D expressions), resolves
// include/use paths and maps a SourceLoc back to its line text for diagnostics.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace bspcsg::front {

// Sentinel file id: "no file" (a location that is not in any source).
inline constexpr uint32_t kNoFile = 0xFFFFFFFFu;

// A position in a source: file id (index in the SourceManager), 1-based line and 1-based byte
// column. line == 0 means "no position" (the diagnostic prints without line:col).
struct SourceLoc {
  uint32_t file = kNoFile;
  uint32_t line = 0;
  uint32_t col = 0;

  bool Valid() const { return file != kNoFile && line != 0; }
  friend bool operator==(const SourceLoc&, const SourceLoc&) = default;
};

class SourceManager {
 public:
  // Reads BSPCSG_PATH from the environment (split on ':') as the last search directories.
  SourceManager();
  ~SourceManager();
  SourceManager(const SourceManager&) = delete;
  SourceManager& operator=(const SourceManager&) = delete;

  // Adds a `-I` directory; searched after the including file's directory, in the order added,
  // before the BSPCSG_PATH directories.
  void AddIncludeDir(std::string dir);
  const std::vector<std::string>& SearchDirs() const;  // -I dirs then BSPCSG_PATH dirs

  // Loads a file by path as given (relative to the working directory). A file already loaded
  // (same canonical path) returns its existing id. nullopt if it cannot be read; *error (if not
  // null) then gets the reason (strerror text).
  std::optional<uint32_t> LoadFile(const std::string& path, std::string* error = nullptr);

  // Resolves an include/use path written in file `fromFile` (kNoFile: only the search dirs and
  // the working directory): absolute paths as is; else fromFile's directory, then the -I dirs,
  // then BSPCSG_PATH. Loads the file; nullopt if not found anywhere.
  std::optional<uint32_t> Resolve(std::string_view path, uint32_t fromFile);

  // Adds in-memory text under a display name (tests, -D expressions, stdin). Never deduplicated.
  uint32_t AddString(std::string name, std::string text);

  size_t FileCount() const;
  // The name diagnostics print: the path as given for LoadFile, the resolved path (directory +
  // name) for included/used files, the given name for AddString.
  const std::string& Name(uint32_t file) const;
  // Canonical absolute path ("" for AddString files).
  const std::string& Path(uint32_t file) const;
  // Directory used to resolve paths written inside `file` ("" = working directory).
  const std::string& Dir(uint32_t file) const;
  std::string_view Text(uint32_t file) const;

  // Text of line loc.line of loc.file, without the line terminator ("" if out of range).
  std::string_view LineText(SourceLoc loc) const;

 private:
  struct File;
  uint32_t AddFile(std::unique_ptr<File> f);
  std::vector<std::unique_ptr<File>> files_;
  std::vector<std::string> includeDirs_;
  std::vector<std::string> envDirs_;
  mutable std::vector<std::string> searchDirs_;
};

}  // namespace bspcsg::front
