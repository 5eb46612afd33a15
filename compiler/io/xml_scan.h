// io/xml_scan.h — the small pull XML scanner the 3MF, AMF and SVG readers share: elements,
// attributes (raw values, quotes removed), text; comments, processing instructions, DOCTYPE and
// CDATA skipped; namespace prefixes dropped. Not validating: end tags are reported as written
// (the caller matches them if it cares). Malformed markup throws ParseError with `at` = the
// byte offset where the problem was found (LineColumn turns it into a position).
#pragma once
#include <cstddef>
#include <string_view>
#include <utility>
#include <vector>

#include "mesh_io_internal.h"

namespace bspcsg::io {

struct XmlEvent {
  enum Kind { kStart, kEnd, kText, kDone } kind = kDone;
  std::string_view name;                                             // local name (prefix dropped)
  std::vector<std::pair<std::string_view, std::string_view>> attrs;  // local names, raw values
  std::string_view text;
  bool selfClosing = false;
  size_t at = 0;  // byte offset of the event's first character ('<' of a tag)
};

class XmlScanner {
 public:
  explicit XmlScanner(std::string_view s) : s_(s) {}
  // The next event; a self-closing element gives kStart (selfClosing) and then kEnd.
  XmlEvent Next();
  // 1-based line of the current position (for messages).
  size_t Line() const { return LineColumn(s_, pos_).first; }
  size_t Pos() const { return pos_; }

 private:
  [[noreturn]] void Fail(std::string message) const;
  bool Skip(std::string_view open, std::string_view close);
  void Blank();
  std::string_view Name();
  static std::string_view Local(std::string_view n);
  std::string_view s_;
  size_t pos_ = 0;
  bool pendingEnd_ = false;
  std::string_view pendingName_;
  size_t pendingAt_ = 0;
};

// An attribute's raw value ("" when absent) / whether it is present.
std::string_view XmlAttr(const XmlEvent& e, std::string_view name);
bool XmlHas(const XmlEvent& e, std::string_view name);

}  // namespace bspcsg::io
