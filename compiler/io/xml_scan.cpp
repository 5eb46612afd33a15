// io/xml_scan.cpp — the pull XML scanner (xml_scan.h), moved here from mesh_read_xml.cpp so the
// SVG reader shares it. Every scan is linear; messages quote names from the file printable and
// short (kMaxQuotedXmlName).
#include "xml_scan.h"

#include <string>

namespace bspcsg::io {
namespace {

constexpr size_t kMaxQuotedXmlName = 40;  // of a name from the file, in a message

std::string Shown(std::string_view s) { return Printable(s, kMaxQuotedXmlName); }

}  // namespace

std::pair<size_t, size_t> LineColumn(std::string_view s, size_t at) {
  size_t line = 1, column = 1;
  for (size_t i = 0; i < at && i < s.size(); ++i) {
    if (s[i] == '\n')
      ++line, column = 1;
    else
      ++column;
  }
  return {line, column};
}

void XmlScanner::Fail(std::string message) const {
  throw ParseError{0, std::move(message), pos_ < s_.size() ? pos_ : s_.size()};
}

XmlEvent XmlScanner::Next() {
  XmlEvent e;
  if (pendingEnd_) {
    pendingEnd_ = false;
    e.kind = XmlEvent::kEnd;
    e.name = pendingName_;
    e.at = pendingAt_;
    return e;
  }
  while (pos_ < s_.size()) {
    e.at = pos_;
    if (s_[pos_] != '<') {
      size_t lt = s_.find('<', pos_);
      if (lt == std::string_view::npos) lt = s_.size();
      e.kind = XmlEvent::kText;
      e.text = s_.substr(pos_, lt - pos_);
      pos_ = lt;
      return e;
    }
    if (Skip("<?", "?>") || Skip("<!--", "-->") || Skip("<![CDATA[", "]]>") || Skip("<!", ">"))
      continue;
    bool end = s_.substr(pos_, 2) == "</";
    pos_ += end ? 2 : 1;
    e.kind = end ? XmlEvent::kEnd : XmlEvent::kStart;
    e.name = Local(Name());
    if (e.name.empty()) Fail("malformed XML (line " + std::to_string(Line()) + ")");
    for (;;) {
      Blank();
      if (pos_ >= s_.size()) Fail("malformed XML: unterminated tag <" + Shown(e.name) + ">");
      if (s_[pos_] == '>') {
        ++pos_;
        break;
      }
      if (s_.substr(pos_, 2) == "/>") {
        pos_ += 2;
        e.selfClosing = pendingEnd_ = true;
        pendingName_ = e.name;
        pendingAt_ = e.at;
        break;
      }
      std::string_view an = Local(Name());
      Blank();
      if (an.empty() || pos_ >= s_.size() || s_[pos_] != '=')
        Fail("malformed XML attribute in <" + Shown(e.name) + ">");
      ++pos_;
      Blank();
      if (pos_ >= s_.size() || (s_[pos_] != '"' && s_[pos_] != '\''))
        Fail("malformed XML attribute in <" + Shown(e.name) + ">");
      char q = s_[pos_++];
      size_t close = s_.find(q, pos_);
      if (close == std::string_view::npos) Fail("malformed XML: unterminated attribute value");
      e.attrs.push_back({an, s_.substr(pos_, close - pos_)});
      pos_ = close + 1;
    }
    return e;
  }
  return e;  // kDone
}

bool XmlScanner::Skip(std::string_view open, std::string_view close) {
  if (s_.substr(pos_, open.size()) != open) return false;
  size_t at = s_.find(close, pos_ + open.size());
  if (at == std::string_view::npos) Fail("malformed XML: unterminated '" + std::string(open) + "'");
  pos_ = at + close.size();
  return true;
}

void XmlScanner::Blank() {
  while (pos_ < s_.size() &&
         (s_[pos_] == ' ' || s_[pos_] == '\t' || s_[pos_] == '\n' || s_[pos_] == '\r'))
    ++pos_;
}

std::string_view XmlScanner::Name() {
  size_t start = pos_;
  while (pos_ < s_.size()) {
    char c = s_[pos_];
    if (c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '>' || c == '/' || c == '=') break;
    ++pos_;
  }
  return s_.substr(start, pos_ - start);
}

std::string_view XmlScanner::Local(std::string_view n) {
  size_t colon = n.find(':');
  return colon == std::string_view::npos ? n : n.substr(colon + 1);
}

std::string_view XmlAttr(const XmlEvent& e, std::string_view name) {
  for (const auto& [n, v] : e.attrs)
    if (n == name) return v;
  return {};
}

bool XmlHas(const XmlEvent& e, std::string_view name) {
  for (const auto& a : e.attrs)
    if (a.first == name) return true;
  return false;
}

}  // namespace bspcsg::io
