// front/symbol.cpp — the process-wide identifier intern table.
#include "front/symbol.h"

#include <mutex>
#include <unordered_set>

namespace bspcsg::front {
namespace {

struct TransparentHash {
  using is_transparent = void;
  size_t operator()(std::string_view s) const { return std::hash<std::string_view>()(s); }
};

struct Table {
  std::mutex mutex;
  // Node-based: element addresses never move, so a Symbol can hold a pointer.
  std::unordered_set<std::string, TransparentHash, std::equal_to<>> strings;
};

Table& GetTable() {
  static Table* table = new Table();  // never destroyed: Symbols may outlive static dtors
  return *table;
}

const std::string* EmptyString() {
  static const std::string* empty = &*GetTable().strings.emplace().first;
  return empty;
}

}  // namespace

Symbol::Symbol() : s_(EmptyString()) {}

Symbol Symbol::Intern(std::string_view text) {
  if (text.empty()) return Symbol();
  Table& t = GetTable();
  std::lock_guard<std::mutex> lock(t.mutex);
  auto it = t.strings.find(text);
  if (it == t.strings.end()) it = t.strings.emplace(text).first;
  return Symbol(&*it);
}

}  // namespace bspcsg::front
