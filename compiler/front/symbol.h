// front/symbol.h — interned identifiers. Every identifier in the AST is a Symbol: one stable
// string per distinct spelling for the whole process, so equality and hashing are pointer
// operations. Interning is thread-safe.
#pragma once

#include <cstddef>
#include <functional>
#include <string>
#include <string_view>

namespace bspcsg::front {

class Symbol {
 public:
  Symbol();  // the empty symbol ("")
  // Returns the unique Symbol spelled `text` (interning it on first use).
  static Symbol Intern(std::string_view text);

  const std::string& Str() const { return *s_; }
  std::string_view View() const { return *s_; }
  bool Empty() const { return s_->empty(); }
  // True for `$`-prefixed (special, dynamically scoped) names such as `$fn`.
  bool IsSpecial() const { return !s_->empty() && (*s_)[0] == '$'; }
  size_t Hash() const { return std::hash<const void*>()(s_); }

  friend bool operator==(Symbol a, Symbol b) { return a.s_ == b.s_; }
  friend bool operator!=(Symbol a, Symbol b) { return a.s_ != b.s_; }
  // Orders by address: fast, but NOT alphabetical and not stable across runs. Use Str() to sort
  // anything that is printed.
  friend bool operator<(Symbol a, Symbol b) { return a.s_ < b.s_; }

 private:
  explicit Symbol(const std::string* s) : s_(s) {}
  const std::string* s_;
};

struct SymbolHash {
  size_t operator()(Symbol s) const { return s.Hash(); }
};

}  // namespace bspcsg::front

template <>
struct std::hash<bspcsg::front::Symbol> {
  size_t operator()(bspcsg::front::Symbol s) const { return s.Hash(); }
};
