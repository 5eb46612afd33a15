// tests/io/io_test_util.h — meshes generated in code and temporary folders for the io and cli
// tests (no test depends on files outside tests/data).
#pragma once
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "bspcsg/mesh.h"

namespace bspcsg::testing {

// Axis-aligned box [lo, lo + size] as 6 outward quads; vertex i = corner (i&1, i&2, i&4).
inline PolyMesh Cube(Vec3 lo = {0, 0, 0}, Vec3 size = {1, 1, 1}) {
  PolyMesh m;
  for (int i = 0; i < 8; ++i)
    m.vertices.push_back({lo[0] + ((i & 1) ? size[0] : 0), lo[1] + ((i & 2) ? size[1] : 0),
                          lo[2] + ((i & 4) ? size[2] : 0)});
  m.faces = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  return m;
}

// Appends b to a (indices shifted), then merges exactly equal vertices.
inline PolyMesh Concat(const PolyMesh& a, const PolyMesh& b) {
  PolyMesh m = a;
  uint32_t base = uint32_t(m.vertices.size());
  m.vertices.insert(m.vertices.end(), b.vertices.begin(), b.vertices.end());
  for (auto f : b.faces) {
    for (auto& i : f) i += base;
    m.faces.push_back(f);
  }
  std::map<Vec3, uint32_t> index;
  std::vector<uint32_t> remap(m.vertices.size());
  PolyMesh w;
  for (size_t i = 0; i < m.vertices.size(); ++i) {
    auto [it, inserted] = index.try_emplace(m.vertices[i], uint32_t(w.vertices.size()));
    if (inserted) w.vertices.push_back(m.vertices[i]);
    remap[i] = it->second;
  }
  for (auto f : m.faces) {
    for (auto& i : f) i = remap[i];
    w.faces.push_back(f);
  }
  return w;
}

// A fresh folder under the system temp dir, removed with its contents at the end of the scope.
class TempDir {
 public:
  TempDir() {
    std::string tmpl = (std::filesystem::temp_directory_path() / "bspcsg-test-XXXXXX").string();
    path_ = ::mkdtemp(tmpl.data());
  }
  ~TempDir() { std::filesystem::remove_all(path_); }
  std::string operator/(const std::string& name) const { return path_ + "/" + name; }
  const std::string& path() const { return path_; }
  // Names of the files in the folder, sorted.
  std::vector<std::string> List() const {
    std::vector<std::string> names;
    for (const auto& e : std::filesystem::directory_iterator(path_))
      names.push_back(e.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
  }

 private:
  std::string path_;
};

inline void WriteText(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

inline std::string ReadText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// OFF text of a polygon mesh, coordinates in shortest round-trip form.
inline std::string OffText(const PolyMesh& m) {
  std::ostringstream s;
  s.precision(17);
  s << "OFF\n" << m.vertices.size() << " " << m.faces.size() << " 0\n";
  for (const auto& v : m.vertices) s << v[0] << " " << v[1] << " " << v[2] << "\n";
  for (const auto& f : m.faces) {
    s << f.size();
    for (auto i : f) s << " " << i;
    s << "\n";
  }
  return s.str();
}

}  // namespace bspcsg::testing
