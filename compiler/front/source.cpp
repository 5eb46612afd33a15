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

SourceManager::SourceManager() {
  if (const char* env = std::getenv("BSPCSG_PATH")) {
    std::string s(env);
    size_t start = 0;
    while (start <= s.size()) {
      size_t colon = s.find(':', start);
      if (colon == std::string::npos) colon = s.size();
      if (colon > start) envDirs_.push_back(s.substr(start, colon - start));
      start = colon + 1;
    }
  }
}

SourceManager::~SourceManager() = default;

void SourceManager::AddIncludeDir(std::string dir) { includeDirs_.push_back(std::move(dir)); }

const std::vector<std::string>& SourceManager::SearchDirs() const {
  searchDirs_ = includeDirs_;
  searchDirs_.insert(searchDirs_.end(), envDirs_.begin(), envDirs_.end());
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
  if (fs::is_directory(path, ec)) {
    if (error) *error = "is a directory";
    return std::nullopt;
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    if (error) *error = std::strerror(errno);
    return std::nullopt;
  }
  auto f = std::make_unique<File>();
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) {
    if (error) *error = "read error";
    return std::nullopt;
  }
  f->text = std::move(ss).str();
  if (f->text.size() >= kMaxSourceBytes) {
    if (error) *error = "file too large (limit kMaxSourceBytes = 1 GiB)";
    return std::nullopt;
  }
  f->name = path;
  f->path = key;
  f->dir = fs::path(path).parent_path().string();
  return AddFile(std::move(f));
}

std::optional<uint32_t> SourceManager::Resolve(std::string_view pathView, uint32_t fromFile) {
  std::string path(pathView);
  std::error_code ec;
  auto tryPath = [&](const fs::path& p) -> std::optional<uint32_t> {
    if (!fs::is_regular_file(p, ec)) return std::nullopt;
    return LoadFile(p.lexically_normal().string());
  };
  if (fs::path(path).is_absolute()) return tryPath(path);
  std::vector<fs::path> candidates;
  if (fromFile != kNoFile && fromFile < files_.size()) {
    const std::string& dir = files_[fromFile]->dir;
    candidates.push_back(dir.empty() ? fs::path(path) : fs::path(dir) / path);
  } else {
    candidates.push_back(fs::path(path));
  }
  for (const std::string& d : SearchDirs()) candidates.push_back(fs::path(d) / path);
  for (const fs::path& c : candidates) {
    if (auto id = tryPath(c)) return id;
  }
  return std::nullopt;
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
