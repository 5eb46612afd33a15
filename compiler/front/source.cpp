// front/source.cpp — loading source files, include/use path resolution, line lookup.
#include "front/source.h"

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

namespace bspcsg::front {
namespace fs = std::filesystem;

namespace {
// Token offsets and columns are 32-bit; 1 GiB leaves ample headroom and is far beyond any model.
constexpr uint64_t kMaxSourceBytes = 1ull << 30;
}  // namespace

struct SourceManager::File {
  std::string name;
  std::string path;
  std::string dir;
  std::string text;
  std::vector<uint32_t> lineStarts;  // offset of each line's first byte
};

namespace {
// Splits a ':'-separated path variable; empty entries are skipped, relative ones made absolute
// against the working directory now (OpenSCAD does the same with OPENSCADPATH).
void SplitPathVariable(const char* name, std::vector<std::string>& out, bool absolute) {
  const char* env = std::getenv(name);
  if (!env) return;
  std::string s(env);
  size_t start = 0;
  while (start <= s.size()) {
    size_t colon = s.find(':', start);
    if (colon == std::string::npos) colon = s.size();
    if (colon > start) {
      std::string dir = s.substr(start, colon - start);
      std::error_code ec;
      if (absolute) {
        fs::path abs = fs::absolute(dir, ec);
        if (!ec) dir = abs.lexically_normal().string();
      }
      out.push_back(dir);
    }
    start = colon + 1;
  }
}

// OpenSCAD's user library directory on Linux (PlatformUtils::userLibraryPath: the documents
// path, XDG_DATA_HOME or ~/.local/share, + OpenSCAD/libraries); "" when neither is set.
std::string UserLibraryDir() {
  const char* xdg = std::getenv("XDG_DATA_HOME");
  if (xdg && *xdg) return (fs::path(xdg) / "OpenSCAD" / "libraries").string();
  const char* home = std::getenv("HOME");
  if (home && *home)
    return (fs::path(home) / ".local" / "share" / "OpenSCAD" / "libraries").string();
  return "";
}

// The installation library directories that exist: next to the running executable's prefix
// (<prefix>/bin/bspcsg -> <prefix>/share/{bspcsg,openscad}/libraries), then Debian's
// /usr/share/openscad/libraries.
std::vector<std::string> InstallLibraryDirs() {
  std::vector<fs::path> candidates;
  std::error_code ec;
  fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec && !exe.empty()) {
    fs::path prefix = exe.parent_path().parent_path();
    candidates.push_back(prefix / "share" / "bspcsg" / "libraries");
    candidates.push_back(prefix / "share" / "openscad" / "libraries");
  }
  candidates.push_back("/usr/share/openscad/libraries");
  std::vector<std::string> dirs;
  for (const fs::path& c : candidates)
    if (fs::is_directory(c, ec)) dirs.push_back(c.lexically_normal().string());
  return dirs;
}
}  // namespace

SourceManager::SourceManager() {
  SplitPathVariable("BSPCSG_PATH", envDirs_, false);
  SplitPathVariable("OPENSCADPATH", libraryDirs_, true);
  if (std::string user = UserLibraryDir(); !user.empty()) libraryDirs_.push_back(user);
  for (std::string& d : InstallLibraryDirs()) libraryDirs_.push_back(std::move(d));
}

SourceManager::~SourceManager() = default;

void SourceManager::AddIncludeDir(std::string dir) { includeDirs_.push_back(std::move(dir)); }

const std::vector<std::string>& SourceManager::SearchDirs() const {
  searchDirs_.clear();
  for (const auto* list : {&includeDirs_, &envDirs_, &libraryDirs_})
    for (const std::string& d : *list)
      if (std::find(searchDirs_.begin(), searchDirs_.end(), d) == searchDirs_.end())
        searchDirs_.push_back(d);
  return searchDirs_;
}

uint32_t SourceManager::AddFile(std::unique_ptr<File> f) {
  const std::string& t = f->text;
  f->lineStarts.push_back(0);
  for (const char* p = t.data();
       (p = static_cast<const char*>(std::memchr(p, '\n', t.data() + t.size() - p))) != nullptr;
       ++p) {
    f->lineStarts.push_back(static_cast<uint32_t>(p - t.data() + 1));
  }
  files_.push_back(std::move(f));
  return static_cast<uint32_t>(files_.size() - 1);
}

std::optional<uint32_t> SourceManager::LoadFile(const std::string& path, std::string* error) {
  std::error_code ec;
  fs::path canon = fs::weakly_canonical(fs::absolute(path, ec), ec);
  std::string key = ec ? path : canon.string();
  for (uint32_t i = 0; i < files_.size(); ++i) {
    if (!files_[i]->path.empty() && files_[i]->path == key) return i;
  }
  fs::file_status st = fs::status(path, ec);
  if (fs::is_directory(st)) {
    if (error) *error = "is a directory";
    return std::nullopt;
  }
  // A device (a link to /dev/zero) never ends: reading it would exhaust memory. Pipes stay
  // allowed (`bspcsg <(gen.sh) -o out.stl`), bounded by the size limit below.
  if (fs::is_character_file(st) || fs::is_block_file(st)) {
    if (error) *error = "not a regular file (a device)";
    return std::nullopt;
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    if (error) *error = std::strerror(errno);
    return std::nullopt;
  }
  auto f = std::make_unique<File>();
  const char* tooLarge = "file too large (limit kMaxSourceBytes = 1 GiB)";
  if (fs::is_regular_file(st)) {
    uintmax_t size = fs::file_size(path, ec);
    if (!ec && size >= kMaxSourceBytes) {
      if (error) *error = tooLarge;
      return std::nullopt;
    }
    if (!ec) f->text.reserve(size);
  }
  // Read in chunks, checking the limit as it grows (a pipe's size is unknown up front).
  char buf[1 << 16];
  while (in.read(buf, sizeof buf) || in.gcount() > 0) {
    f->text.append(buf, static_cast<size_t>(in.gcount()));
    if (f->text.size() >= kMaxSourceBytes) {
      if (error) *error = tooLarge;
      return std::nullopt;
    }
  }
  if (in.bad()) {
    if (error) *error = "read error";
    return std::nullopt;
  }
  f->name = path;
  f->path = key;
  f->dir = fs::path(path).parent_path().string();
  return AddFile(std::move(f));
}

std::optional<std::string> SourceManager::FindFile(std::string_view pathView,
                                                   uint32_t fromFile) const {
  fs::path path{std::string(pathView)};
  std::error_code ec;
  auto found = [&](const fs::path& p) { return fs::is_regular_file(p, ec); };
  if (path.is_absolute()) {
    if (found(path)) return path.lexically_normal().string();
    return std::nullopt;
  }
  fs::path local = path;
  if (fromFile != kNoFile && fromFile < files_.size() && !files_[fromFile]->dir.empty())
    local = fs::path(files_[fromFile]->dir) / path;
  if (found(local)) return local.lexically_normal().string();
  for (const std::string& d : SearchDirs()) {
    fs::path c = fs::path(d) / path;
    if (found(c)) return c.lexically_normal().string();
  }
  return std::nullopt;
}

std::optional<uint32_t> SourceManager::Resolve(std::string_view path, uint32_t fromFile) {
  std::optional<std::string> found = FindFile(path, fromFile);
  if (!found) return std::nullopt;
  return LoadFile(*found);
}

uint32_t SourceManager::AddString(std::string name, std::string text) {
  auto f = std::make_unique<File>();
  f->name = std::move(name);
  f->text = std::move(text);
  return AddFile(std::move(f));
}

size_t SourceManager::FileCount() const { return files_.size(); }

const std::string& SourceManager::Name(uint32_t file) const { return files_.at(file)->name; }
const std::string& SourceManager::Path(uint32_t file) const { return files_.at(file)->path; }
const std::string& SourceManager::Dir(uint32_t file) const { return files_.at(file)->dir; }
std::string_view SourceManager::Text(uint32_t file) const { return files_.at(file)->text; }

std::string_view SourceManager::LineText(SourceLoc loc) const {
  if (loc.file >= files_.size() || loc.line == 0) return {};
  const File& f = *files_[loc.file];
  if (loc.line > f.lineStarts.size()) return {};
  uint32_t start = f.lineStarts[loc.line - 1];
  uint32_t end = loc.line < f.lineStarts.size() ? f.lineStarts[loc.line] - 1
                                                : static_cast<uint32_t>(f.text.size());
  if (end > start && f.text[end - 1] == '\r') --end;
  return std::string_view(f.text).substr(start, end - start);
}

}  // namespace bspcsg::front
